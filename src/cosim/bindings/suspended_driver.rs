//! The SuspendedDriver FMU: the variables of `modelDescription/SuspendedDriver.xml` mapped
//! onto [`SuspendedDriverParameters`] and the driver's state space, stepped by the shared
//! linear adapter ([`crate::cosim::linear_fmu`]).

use crate::models::suspended_driver::{requirement, state_space, SuspendedDriverError, SuspendedDriverParameters};
use crate::cosim::generated::suspended_driver::vr;
use crate::cosim::linear_fmu::{self, LinearDefinition};
use crate::cosim::{CoSimulation, ModelContext, ModelError, ValueReference, Values};
use crate::mechanics::multibody::GRAVITY_M_PER_S2;
use crate::numerics::modal::undamped_modes;

/// Inputs and outputs in the order of [`crate::models::suspended_driver::state_space`] / [`crate::models::suspended_driver::OUTPUTS`].
pub const INPUT_VRS: [ValueReference; 1] = [vr::FLOOR_AZ];
pub const OUTPUT_VRS: [ValueReference; 9] =
    [vr::FLOOR_FZ, vr::CUSHION_FZ, vr::SEAT_DEFLECTION, vr::SEAT_AZ, vr::PELVIS_AZ, vr::L5_AZ, vr::L4_AZ, vr::L3_AZ, vr::HEAD_AZ];
const FREQUENCY_VRS: [ValueReference; 6] = [
    vr::NATURAL_FREQUENCY_1, vr::NATURAL_FREQUENCY_2, vr::NATURAL_FREQUENCY_3, vr::NATURAL_FREQUENCY_4, vr::NATURAL_FREQUENCY_5,
    vr::NATURAL_FREQUENCY_6,
];

pub fn parameters_from(values: &Values) -> SuspendedDriverParameters {
    SuspendedDriverParameters {
        seat_stiffness_n_per_m: values.real(vr::SEAT_STIFFNESS),
        seat_damping_n_s_per_m: values.real(vr::SEAT_DAMPING),
        seat_mass_kg: values.real(vr::SEAT_MASS),
        cushion_stiffness_n_per_m: values.real(vr::CUSHION_STIFFNESS),
        cushion_damping_n_s_per_m: values.real(vr::CUSHION_DAMPING),
    }
}

pub fn definition(values: &Values, _context: &ModelContext) -> Result<LinearDefinition, ModelError> {
    let p = parameters_from(values);
    p.validate().map_err(|e| match e {
        // The model's parameter names are the FMU's variable names.
        SuspendedDriverError::Parameter { name, value, positive } => ModelError::InvalidValue { variable: name.into(), message: requirement(value, positive) },
        e => ModelError::InvalidValue { variable: "seat or cushion parameter".into(), message: e.to_string() },
    })?;
    let state_space = state_space(&p).map_err(|e| ModelError::Failed(e.to_string()))?;
    let reduced = crate::models::suspended_driver::assembly(&p).reduce().map_err(|e| ModelError::Failed(e.to_string()))?;
    let modes = undamped_modes(&reduced.kinematics.mass, &reduced.stiffness).map_err(|e| ModelError::Failed(e.to_string()))?;
    let mut calculated = vec![
        (vr::TOTAL_MASS, crate::models::suspended_driver::driver_mass_kg()),
        (vr::SEAT_STATIC_LOAD, crate::models::suspended_driver::seated_mass_kg() * GRAVITY_M_PER_S2),
    ];
    calculated.extend(FREQUENCY_VRS.iter().zip(&modes.natural_frequencies_hz).map(|(r, f)| (*r, *f)));
    Ok(LinearDefinition { state_space, input_vrs: &INPUT_VRS, output_vrs: &OUTPUT_VRS, calculated, feedback: None, parameters_in_force: Vec::new(), modes: None, kinematics: None })
}

pub fn create(values: &Values, context: &ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    linear_fmu::create(|values, context, _| definition(values, context), values, context)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::generated::suspended_driver::DESCRIPTION;

    /// A refused seat parameter is named by its FMU variable, with the value and the bound.
    #[test]
    fn a_negative_seat_stiffness_is_refused_by_its_variable_name() {
        let mut values = Values::new(&DESCRIPTION);
        values.set_real(vr::SEAT_STIFFNESS, -1.0);
        let error = definition(&values, &ModelContext::default()).err().expect("refused");
        assert_eq!(error.to_string(), "seat_stiffness: -1 must be positive");
    }
}
