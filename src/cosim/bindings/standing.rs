//! The StandingHuman FMU: the variables of `modelDescription/StandingHuman.xml` mapped onto
//! [`StandingHumanParameters`] and the chain's state space, stepped by the shared linear
//! adapter ([`crate::cosim::linear_fmu`]).

use crate::models::standing::{state_space, StandingHumanParameters};
use crate::cosim::generated::standing_human::vr;
use crate::cosim::linear_fmu::{self, LinearDefinition};
use crate::cosim::{CoSimulation, ModelContext, ModelError, ValueReference, Values};
use crate::numerics::modal::undamped_modes;

const MASS_VRS: [ValueReference; 6] = [vr::HEAD_MASS, vr::VISCERA_MASS, vr::THORAX_MASS, vr::SCAPULAR_GIRDLE_MASS, vr::HAND_MASS, vr::PELVIS_MASS];
const STIFFNESS_VRS: [ValueReference; 6] = [
    vr::HEAD_THORAX_STIFFNESS, vr::VISCERA_THORAX_STIFFNESS, vr::THORAX_GIRDLE_STIFFNESS, vr::GIRDLE_HAND_STIFFNESS,
    vr::PELVIS_THORAX_STIFFNESS, vr::GROUND_PELVIS_STIFFNESS,
];
const DAMPING_VRS: [ValueReference; 6] = [
    vr::HEAD_THORAX_DAMPING, vr::VISCERA_THORAX_DAMPING, vr::THORAX_GIRDLE_DAMPING, vr::GIRDLE_HAND_DAMPING,
    vr::PELVIS_THORAX_DAMPING, vr::GROUND_PELVIS_DAMPING,
];
const FREQUENCY_VRS: [ValueReference; 6] = [
    vr::NATURAL_FREQUENCY_1, vr::NATURAL_FREQUENCY_2, vr::NATURAL_FREQUENCY_3, vr::NATURAL_FREQUENCY_4, vr::NATURAL_FREQUENCY_5,
    vr::NATURAL_FREQUENCY_6,
];
/// Inputs and outputs in the order of [`crate::models::standing::state_space`] / [`crate::models::standing::output_names`].
pub const INPUT_VRS: [ValueReference; 1] = [vr::FLOOR_AZ];
pub const OUTPUT_VRS: [ValueReference; 13] = [
    vr::FLOOR_FZ, vr::HEAD_AZ, vr::VISCERA_AZ, vr::THORAX_AZ, vr::SCAPULAR_GIRDLE_AZ, vr::HAND_AZ, vr::PELVIS_AZ, vr::HEAD_DZ,
    vr::VISCERA_DZ, vr::THORAX_DZ, vr::SCAPULAR_GIRDLE_DZ, vr::HAND_DZ, vr::PELVIS_DZ,
];

pub fn parameters_from(values: &Values) -> StandingHumanParameters {
    StandingHumanParameters {
        masses_kg: MASS_VRS.map(|r| values.real(r)),
        stiffnesses_n_per_m: STIFFNESS_VRS.map(|r| values.real(r)),
        dampings_n_s_per_m: DAMPING_VRS.map(|r| values.real(r)),
    }
}

pub fn definition(values: &Values, _context: &ModelContext) -> Result<LinearDefinition, ModelError> {
    let p = parameters_from(values);
    let state_space = state_space(&p).map_err(|e| ModelError::Failed(e.to_string()))?;
    let reduced = crate::models::standing::assembly(&p).reduce().map_err(|e| ModelError::Failed(e.to_string()))?;
    let modes = undamped_modes(&reduced.kinematics.mass, &reduced.stiffness).map_err(|e| ModelError::Failed(e.to_string()))?;
    let mut calculated = vec![(vr::TOTAL_MASS, p.total_mass_kg())];
    calculated.extend(FREQUENCY_VRS.iter().zip(&modes.natural_frequencies_hz).map(|(r, f)| (*r, *f)));
    Ok(LinearDefinition { state_space, input_vrs: &INPUT_VRS, output_vrs: &OUTPUT_VRS, calculated, feedback: None, parameters_in_force: Vec::new(), modes: None, kinematics: None })
}

pub fn create(values: &Values, context: &ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    linear_fmu::create(|values, context, _| definition(values, context), values, context)
}
