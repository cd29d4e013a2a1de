//! The directional derivatives of a linear FMU: ∂y/∂u for `fmi2GetDirectionalDerivative`.
//!
//! The outputs are y = y₀ + C x + D u + d φ with φ = f(cᵀx) (see
//! [`crate::numerics::feedback`]). The state x is fixed at a communication point, and the
//! nonlinear element's force φ depends on the state only, so ∂y/∂u = D exactly, with or
//! without the element, at every state and input. Looking an entry up allocates nothing.

use super::linear_fmu::LinearDefinition;
use super::ValueReference;
use nalgebra::DMatrix;

/// D's entry (`feedthrough`, the model's D, whose first columns are the definition's inputs)
/// for the output and input of these value references; `None` when either is not a signal of
/// the state space.
pub fn feedthrough(definition: &LinearDefinition, feedthrough: &DMatrix<f64>, output_vr: ValueReference, input_vr: ValueReference) -> Option<f64> {
    let row = definition.output_vrs.iter().position(|&r| r == output_vr)?;
    let column = definition.input_vrs.iter().position(|&r| r == input_vr)?;
    Some(feedthrough[(row, column)])
}

