//! The SemiSupineHuman FMU: maps the variables of `modelDescription/SemiSupineHuman.xml`
//! onto [`SemiSupineParameters`] and hands the state-space model to the generic linear
//! adapter ([`crate::cosim::linear_fmu`]).

use crate::models::semi_supine::parameters::{all_parameters, Geometry, GeometryReading, LeverArmUnit, SemiSupineParameters};
use crate::models::semi_supine::SemiSupineHuman;
use crate::cosim::generated::semi_supine_human::{vr, DESCRIPTION};
use crate::cosim::linear_fmu::{self, LinearDefinition};
use crate::cosim::{CoSimulation, ModelContext, ModelError, ValueReference, Values};

/// Value references of the state-space inputs, in the order of [`crate::models::semi_supine::INPUTS`].
pub const INPUT_VRS: [ValueReference; 2] = [vr::SUPPORT_AX, vr::SUPPORT_AZ];

/// Value references of the state-space outputs, in the order of [`crate::models::semi_supine::OUTPUTS`].
pub const OUTPUT_VRS: [ValueReference; 17] = [
    vr::SUPPORT_FX,
    vr::SUPPORT_FZ,
    vr::HEAD_CONTACT_FZ,
    vr::TORSO_CONTACT_FZ,
    vr::PELVIS_CONTACT_FZ,
    vr::THIGHS_CONTACT_FZ,
    vr::LEGS_CONTACT_FZ,
    vr::HEAD_AX,
    vr::HEAD_AZ,
    vr::TORSO_AX,
    vr::TORSO_AZ,
    vr::PELVIS_AX,
    vr::PELVIS_AZ,
    vr::THIGHS_AX,
    vr::THIGHS_AZ,
    vr::LEGS_AX,
    vr::LEGS_AZ,
];

/// Calculated parameters mode1_f … mode10_f.
const MODE_VRS: [ValueReference; 10] = [
    vr::MODE1_F,
    vr::MODE2_F,
    vr::MODE3_F,
    vr::MODE4_F,
    vr::MODE5_F,
    vr::MODE6_F,
    vr::MODE7_F,
    vr::MODE8_F,
    vr::MODE9_F,
    vr::MODE10_F,
];

/// The model parameters from the variable values: every identified parameter of Γ is the
/// FMU parameter named [`crate::models::semi_supine::ParameterId::variable_name`].
pub fn parameters_from(values: &Values) -> Result<SemiSupineParameters, ModelError> {
    let index = values.integer(vr::LEVER_ARM_UNIT);
    let lever_arm_unit = LeverArmUnit::from_index(index).ok_or_else(|| ModelError::InvalidValue {
        variable: "lever_arm_unit".into(),
        message: format!("{index} is not a lever-arm unit (1 millimetre, 2 metre)"),
    })?;
    let index = values.integer(vr::GEOMETRY_READING);
    let reading = GeometryReading::from_index(index).ok_or_else(|| ModelError::InvalidValue {
        variable: "geometry_reading".into(),
        message: format!("{index} is not a geometry reading (1 posture, 2 all positive)"),
    })?;
    let mut parameters = SemiSupineParameters { lever_arm_unit, geometry: Geometry::of_reading(reading), ..SemiSupineParameters::default() };
    for id in all_parameters() {
        let name = id.variable_name();
        let variable = DESCRIPTION
            .variable_by_name(&name)
            .ok_or_else(|| ModelError::Failed(format!("the model description has no parameter {name}")))?;
        let value = values.try_real(variable.value_reference).map_err(|e| ModelError::Failed(e.to_string()))?;
        parameters.set(id, value);
    }
    Ok(parameters)
}

/// The linear definition: state-space model, signal value references, calculated parameters.
pub fn definition(values: &Values, _context: &ModelContext) -> Result<LinearDefinition, ModelError> {
    let model = SemiSupineHuman::new(&parameters_from(values)?)?;
    let peak = model.vertical_apparent_mass_peak()?;
    let mut calculated = vec![
        (vr::TOTAL_MASS, model.total_mass_kg()),
        (vr::APPARENT_MASS_PEAK_FREQUENCY, peak.frequency_hz),
        (vr::APPARENT_MASS_PEAK_NORMALISED, peak.modulus / model.total_mass_kg()),
    ];
    calculated.extend(MODE_VRS.iter().zip(&model.modes).map(|(r, m)| (*r, m.frequency_hz)));
    Ok(LinearDefinition { state_space: model.state_space, input_vrs: &INPUT_VRS, output_vrs: &OUTPUT_VRS, calculated, feedback: None, parameters_in_force: Vec::new(), modes: None, kinematics: None })
}

/// Registry factory.
pub fn create(values: &Values, context: &ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    linear_fmu::create(|values, context, _| definition(values, context), values, context)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The description's start values are the published parameters, and every parameter of
    /// Γ has its variable.
    #[test]
    fn start_values_are_the_published_parameters() {
        let values = Values::new(&DESCRIPTION);
        assert_eq!(parameters_from(&values).unwrap(), SemiSupineParameters::default());
    }
}
