//! `fmi2GetDirectionalDerivative` in plain Rust: dvUnknown = J · dvKnown, J = ∂(outputs)/∂(inputs)
//! at the current state and inputs (the co-simulation case of the standard, section 2.1.9).
//!
//! Unknowns must be outputs and knowns Real inputs: derivatives of calculated parameters
//! with respect to parameters (initialization mode) are not provided. Every argument is
//! checked, and the model asked for every entry, before anything is written, so a refused
//! call leaves `dvUnknown` as it was. A call on a built model allocates nothing (messages
//! are formatted only for a refusal).

use super::instance::{error, FmiResult, Instance};
use super::types::fmi2Status;
use crate::cosim::{Causality, ValueReference, ValueType};

impl Instance {
    /// `dv_unknown[i] = Σⱼ ∂unknowns[i]/∂knowns[j] · dv_known[j]`.
    pub fn directional_derivative(&mut self, unknowns: &[ValueReference], knowns: &[ValueReference], dv_known: &[f64], dv_unknown: &mut [f64]) -> FmiResult {
        let identifier = self.model.description.model_identifier;
        for &r in unknowns {
            let spec = self.model.description.variable(r).ok_or_else(|| error(format!("unknown value reference {r} in vUnknown_ref (model {identifier})")))?;
            if spec.causality != Causality::Output {
                return Err(error(format!("vUnknown_ref: value reference {r} ({}) is not an output: only derivatives of outputs are provided", spec.name)));
            }
        }
        for &r in knowns {
            let spec = self.model.description.variable(r).ok_or_else(|| error(format!("unknown value reference {r} in vKnown_ref (model {identifier})")))?;
            if spec.causality != Causality::Input || spec.value_type != ValueType::Real {
                return Err(error(format!("vKnown_ref: value reference {r} ({}) is not a Real input: derivatives are taken with respect to inputs only", spec.name)));
            }
        }
        // Built on demand (initialization mode, or terminated before initialization ended),
        // as a read of an output would be.
        self.ensure_simulation()?;
        let Some(simulation) = &self.simulation else {
            return Err(error("no model is built from the current values"));
        };
        for &y in unknowns {
            for &u in knowns {
                if simulation.output_input_derivative(y, u).is_none() {
                    return Err(error(format!(
                        "not supported by {identifier} (providesDirectionalDerivative=\"false\"): no derivative of value reference {y} with respect to {u}"
                    )));
                }
            }
        }
        for (slot, &y) in dv_unknown.iter_mut().zip(unknowns) {
            *slot = knowns.iter().zip(dv_known).map(|(&u, dv)| simulation.output_input_derivative(y, u).unwrap_or(0.0) * dv).sum();
        }
        Ok(fmi2Status::fmi2OK)
    }
}
