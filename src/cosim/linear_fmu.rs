//! A co-simulation model for any linear time-invariant model: the adapter that linear FMUs
//! share, so that such an FMU is a builder (variables → state-space model) and nothing else.
//!
//! Stepping is exact for inputs that are polynomials of order ≤ 2 within the step
//! ([`Simulator::step`]: first- or second-order hold from `fmi2SetRealInputDerivatives`,
//! zero-order hold otherwise). A model closed by one nonlinear element
//! ([`LinearDefinition::feedback`]) is stepped in sub-steps with the element's force
//! integrated by a predictor–corrector ([`FeedbackSimulator`]). The linear part is stepped
//! in modal coordinates where its basis is well conditioned (dense otherwise), and an
//! output is computed only when it is read ([`CoSimulation::write_requested_outputs`]: one
//! row each).
//! Reading and writing variables allocates nothing.

use super::values::RealSlot;
use super::{CoSimulation, InputDerivatives, ModelContext, ModelError, Value, ValueReference, Values};
use crate::mechanics::kinematics::Kinematics;
use crate::numerics::discretisation::DiscretisationError;
use std::sync::Arc;
use crate::numerics::feedback::{Feedback, FeedbackSimulator};
use crate::numerics::second_order_form::SecondOrderModes;
use crate::numerics::state_space::StateSpace;

/// Most inputs and outputs a linear FMU may have (per-call buffers live on the stack).
pub const MAX_INPUTS: usize = 16;
pub const MAX_OUTPUTS: usize = 64;

/// What a linear FMU's builder returns: the model and where its signals live.
#[derive(Debug, Clone)]
pub struct LinearDefinition {
    pub state_space: StateSpace,
    /// Value references of the state-space inputs, in the model's input order.
    pub input_vrs: &'static [ValueReference],
    /// Value references of the state-space outputs, in the model's output order.
    pub output_vrs: &'static [ValueReference],
    /// Calculated parameters (value reference, value), fixed until the next retune.
    pub calculated: Vec<(ValueReference, f64)>,
    /// A nonlinear element closing the linear model (`None`: purely linear, exact steps).
    pub feedback: Option<Feedback>,
    /// Parameters whose values came from elsewhere than the variables (a parameter file),
    /// (value reference, value in force): written into the variables with the outputs.
    pub parameters_in_force: Vec<(ValueReference, Value)>,
    /// The undamped modes of a classically damped model: its modal form without a Schur
    /// decomposition, so that a retune costs the modes (`None`: the general modal form).
    pub modes: Option<SecondOrderModes>,
    /// What the model's geometry fixes (its reduction), handed back to the builder on a
    /// retune so that a change of coefficients does not eliminate the joints again.
    pub kinematics: Option<Arc<Kinematics>>,
}

/// Builds the linear model from the variable values (parameters and start inputs); on a
/// retune it is given the definition in force, whose [`LinearDefinition::kinematics`] it may
/// reuse.
pub type LinearBuilder = fn(&Values, &ModelContext, Option<&LinearDefinition>) -> Result<LinearDefinition, ModelError>;

/// One instance of a linear FMU.
pub struct LinearFmu {
    builder: LinearBuilder,
    /// The definition in force, its state space moved into the simulator (not copied: read
    /// it as [`FeedbackSimulator::model`]).
    definition: LinearDefinition,
    simulator: FeedbackSimulator,
    /// Where the inputs and outputs are held in the values (looked up once).
    input_slots: Vec<RealSlot>,
    output_slots: Vec<RealSlot>,
    /// The output row of each variable of the description (by index), `None` for a
    /// variable that is not an output of the state space.
    output_rows: Vec<Option<usize>>,
}

/// The slots of Real variables `references` in `values`.
fn real_slots(values: &Values, references: &[ValueReference]) -> Result<Vec<RealSlot>, ModelError> {
    references
        .iter()
        .map(|&r| values.real_slot(r).ok_or_else(|| ModelError::Failed(format!("value reference {r} is not a Real variable of this model"))))
        .collect()
}

fn check(definition: &LinearDefinition) -> Result<(), ModelError> {
    let ss = &definition.state_space;
    let (nu, ny) = (ss.input_count(), ss.output_count());
    if nu != definition.input_vrs.len() || ny != definition.output_vrs.len() {
        return Err(ModelError::Failed(format!(
            "the model has {nu} inputs and {ny} outputs, the definition maps {} and {}",
            definition.input_vrs.len(),
            definition.output_vrs.len()
        )));
    }
    if nu > MAX_INPUTS || ny > MAX_OUTPUTS {
        return Err(ModelError::Failed(format!("{nu} inputs / {ny} outputs exceed {MAX_INPUTS} / {MAX_OUTPUTS}")));
    }
    Ok(())
}

/// The registry factory of a linear FMU: `create(build, values, context)`.
pub fn create(builder: LinearBuilder, values: &Values, context: &ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    let mut definition = builder(values, context, None)?;
    check(&definition)?;
    let state_space = std::mem::take(&mut definition.state_space);
    let simulator = FeedbackSimulator::with_modes(state_space, definition.feedback.clone(), definition.modes.as_ref())
        .map_err(|e| ModelError::Failed(e.to_string()))?;
    let (input_slots, output_slots) = (real_slots(values, definition.input_vrs)?, real_slots(values, definition.output_vrs)?);
    let mut output_rows = vec![None; values.description().variables.len()];
    for (row, slot) in output_slots.iter().enumerate() {
        output_rows[slot.index()] = Some(row);
    }
    Ok(Box::new(LinearFmu { builder, definition, simulator, input_slots, output_slots, output_rows }))
}

impl LinearFmu {
    fn input_count(&self) -> usize {
        self.definition.input_vrs.len()
    }

    /// The input values into `u` by slot (the first `input_count()` entries; the caller's
    /// buffer, so that no array is copied out).
    #[inline]
    fn read_inputs(&self, values: &Values, u: &mut [f64; MAX_INPUTS]) {
        for (value, &slot) in u.iter_mut().zip(&self.input_slots) {
            *value = values.real_in_slot(slot);
        }
    }
}

impl CoSimulation for LinearFmu {
    fn retune(&mut self, values: &Values, context: &ModelContext) -> Result<(), ModelError> {
        let mut definition = (self.builder)(values, &ModelContext { retuning: true, ..*context }, Some(&self.definition))?;
        check(&definition)?;
        if definition.state_space.state_count() != self.simulator.model().state_count() {
            return Err(ModelError::Failed("retuning changed the number of states".into()));
        }
        let state_space = std::mem::take(&mut definition.state_space);
        self.simulator
            .set_model(state_space, definition.feedback.clone(), definition.modes.as_ref())
            .map_err(|e| ModelError::Failed(e.to_string()))?;
        self.definition = definition;
        Ok(())
    }

    fn write_requested_outputs(&self, values: &mut Values, indices: &[usize]) -> bool {
        let nu = self.input_count();
        let mut u = [0.0; MAX_INPUTS];
        self.read_inputs(values, &mut u);
        self.simulator.with_output_rows(&u[..nu], |output_row| {
            for &index in indices {
                if let Some(&Some(row)) = self.output_rows.get(index) {
                    values.set_real_in_slot(self.output_slots[row], output_row(row));
                }
            }
        });
        true
    }

    fn write_outputs(&self, values: &mut Values) {
        let nu = self.input_count();
        let ny = self.definition.output_vrs.len();
        let mut u = [0.0; MAX_INPUTS];
        self.read_inputs(values, &mut u);
        let mut y = [0.0; MAX_OUTPUTS];
        if self.simulator.output_into(&u[..nu], &mut y[..ny]).is_ok() {
            for (i, &slot) in self.output_slots.iter().enumerate() {
                values.set_real_in_slot(slot, y[i]);
            }
        }
        for &(r, value) in &self.definition.calculated {
            values.set_real(r, value);
        }
        for (r, value) in &self.definition.parameters_in_force {
            // Real, Integer or Boolean (no allocation); the definition holds only such values.
            let _ = values.set(*r, value.clone());
        }
    }

    fn do_step(&mut self, _current_time: f64, step_size: f64, values: &Values, derivatives: &InputDerivatives) -> Result<(), ModelError> {
        const NO_RATES: [f64; MAX_INPUTS] = [0.0; MAX_INPUTS];
        let nu = self.input_count();
        let mut u = [0.0; MAX_INPUTS];
        self.read_inputs(values, &mut u);
        let result = if derivatives.is_empty() {
            self.simulator.step_zero_order_hold(&u[..nu], step_size)
        } else {
            let mut rates = [NO_RATES; 2];
            for (i, &r) in self.definition.input_vrs.iter().enumerate() {
                rates[0][i] = derivatives.get(r, 1);
                rates[1][i] = derivatives.get(r, 2);
            }
            self.simulator.step(&u[..nu], &rates[0][..nu], &rates[1][..nu], step_size)
        };
        // The simulator checks the inputs (a non-finite one is named here by its variable).
        result.map_err(|e| match e {
            DiscretisationError::NonFiniteInput { index, .. } if index < nu => ModelError::InvalidValue {
                variable: self.simulator.model().inputs[index].name.clone(),
                message: "input or its derivative is not finite".into(),
            },
            // The state left the range the model can be integrated in (a nonlinear element's
            // force or the state became non-finite): not the step size's fault.
            DiscretisationError::InvalidState(message) => ModelError::Failed(message),
            e => ModelError::InvalidValue { variable: "step size".into(), message: e.to_string() },
        })
    }

    fn state(&self) -> Vec<f64> {
        self.simulator.state()
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), ModelError> {
        self.simulator.set_state(state).map_err(|e| ModelError::Failed(e.to_string()))
    }

    fn output_input_derivative(&self, output_vr: ValueReference, input_vr: ValueReference) -> Option<f64> {
        super::linear_derivatives::feedthrough(&self.definition, &self.simulator.model().d, output_vr, input_vr)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::generated::seated_human::{vr, DESCRIPTION};
    use crate::numerics::modal_stepping::ExactStepper;
    use crate::models::seated_human::{SeatedHuman, SeatedHumanParameters, OUTPUTS};

    /// The adapter (here serving SeatedHuman) reads inputs and derivatives by value reference,
    /// steps and writes outputs exactly as the simulator driven directly with the same
    /// signals; a state round trip is exact; a non-finite input is refused by name; a retune
    /// keeps the state and changes the model.
    #[test]
    fn adapter_steps_like_the_simulator_it_wraps() {
        let mut values = Values::new(&DESCRIPTION);
        let context = ModelContext::default();
        let mut adapter = crate::cosim::bindings::seated_human::create(&values, &context).unwrap();
        let model = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
        let mut direct = ExactStepper::with_modes(model.linear.state_space.clone(), model.second_order_modes.as_ref()).unwrap();
        assert!(direct.is_modal());
        let mut derivatives = InputDerivatives::default();
        let w = 2.0 * std::f64::consts::PI * 4.0;
        let (mut u, mut du) = ([0.0; 4], [0.0; 4]);
        for k in 0..200 {
            let t = k as f64 * 1e-3;
            u[1] = (w * t).sin();
            du[1] = w * (w * t).cos();
            u[0] = 0.3 * (0.5 * w * t).cos();
            values.set_real(vr::SEAT_AZ, u[1]);
            values.set_real(vr::SEAT_AX, u[0]);
            derivatives.set(vr::SEAT_AZ, 1, du[1]);
            adapter.do_step(t, 1e-3, &values, &derivatives).unwrap();
            direct.step(&u, &du, &[0.0; 4], 1e-3).unwrap();
        }
        adapter.write_outputs(&mut values);
        let mut y = vec![0.0; OUTPUTS.len()];
        direct.output_into(&u, &mut y).unwrap();
        for (i, name) in OUTPUTS.iter().enumerate() {
            let r = DESCRIPTION.variables.iter().find(|v| v.name == *name).unwrap().value_reference;
            assert_eq!(values.real(r).to_bits(), y[i].to_bits(), "{name}: {} vs {}", values.real(r), y[i]);
        }
        assert_eq!(values.real(vr::TOTAL_MASS), model.linear.total_mass_kg);
        assert!(values.real(vr::L5S1_FC) > 100.0);

        let state = adapter.state();
        adapter.do_step(0.2, 1e-3, &values, &derivatives).unwrap();
        adapter.set_state(&state).unwrap();
        assert_eq!(adapter.state(), state);

        values.set_real(vr::PELVIS_SEAT_AXIAL_STIFFNESS, 2.0 * values.real(vr::PELVIS_SEAT_AXIAL_STIFFNESS));
        adapter.retune(&values, &context).unwrap();
        // Retuning keeps the physical state (the first n entries; the modal ones are of the
        // new basis).
        let n = model.linear.state_space.state_count();
        let kept = adapter.state();
        let scale = state[..n].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let moved = kept[..n].iter().zip(&state[..n]).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(moved <= 1e-11 * scale, "retuning keeps the state: moved by {moved:e} of {scale:e}");

        values.set_real(vr::SEAT_AZ, f64::NAN);
        match adapter.do_step(0.2, 1e-3, &values, &derivatives) {
            Err(ModelError::InvalidValue { variable, .. }) => assert_eq!(variable, "seat_az"),
            other => panic!("{:?}", other.err()),
        }
    }
}
