//! The SeatedHuman FMU: maps the variables of `modelDescription/SeatedHuman.xml` onto the
//! model parameters; the shared linear-FMU adapter (`cosim::linear_fmu`) steps the model by
//! exact discretisation (first- or second-order hold when the master gives input
//! derivatives, zero-order hold otherwise); with an amplitude-dependent pelvis tissue
//! (`pelvis_tissue_softening` ≠ 0) in sub-steps of at most 1 ms with the tissue law
//! integrated by a predictor–corrector.

use crate::models::seated_human::outputs::{Output, DISC_OUTPUTS, OUTPUT_COUNT};
use crate::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters, INPUTS, PELVIS_TISSUE_SUBSTEP_S};
use crate::cosim::generated::seated_human::{vr, OUTPUT_VRS};
use crate::cosim::linear_fmu::{self, LinearDefinition};
use crate::cosim::{Causality, CoSimulation, ModelContext, ModelError, Value, ValueReference, Values, VariableSpec};

/// Value references of the inputs, in the state-space order. Those of the outputs are
/// generated from the XML ([`OUTPUT_VRS`]), whose output variables build.rs checks against
/// the model's output table: row i of the state space is the i-th output variable.
const INPUT_VRS: [ValueReference; INPUTS.len()] = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ];
const _: () = assert!(OUTPUT_VRS.len() == OUTPUT_COUNT, "modelDescription/SeatedHuman.xml and the output table differ in length");

/// The value reference of the output variable that carries `output`.
pub fn output_value_reference(output: Output) -> ValueReference {
    OUTPUT_VRS[output.row()]
}

/// The calculated parameters holding the static disc forces, per disc output.
const DISC_STATIC_VRS: [(ValueReference, ValueReference); 3] =
    [(vr::L3L4_FC_STATIC, vr::L3L4_FS_STATIC), (vr::L4L5_FC_STATIC, vr::L4L5_FS_STATIC), (vr::L5S1_FC_STATIC, vr::L5S1_FS_STATIC)];
const MODE_VRS: [ValueReference; 8] = [vr::MODE1_F, vr::MODE2_F, vr::MODE3_F, vr::MODE4_F, vr::MODE5_F, vr::MODE6_F, vr::MODE7_F, vr::MODE8_F];
const DAMPING_VRS: [ValueReference; 8] = [
    vr::DAMPING_RATIO_MODE1, vr::DAMPING_RATIO_MODE2, vr::DAMPING_RATIO_MODE3, vr::DAMPING_RATIO_MODE4,
    vr::DAMPING_RATIO_MODE5, vr::DAMPING_RATIO_MODE6, vr::DAMPING_RATIO_MODE7, vr::DAMPING_RATIO_MODE8,
];

/// The model parameters the variable values describe.
///
/// A `parameter_file` (a relative name is resolved against the FMU's resources folder) sets
/// every parameter; the FMI layer then reads back the file's values ([`definition`] hands
/// them over as parameters in force). A parameter the importer set to a value that is
/// neither the file's nor its start value conflicts with the file: refused, naming both
/// values. (Importers pass the start value when the user chose nothing: it does not count.)
pub fn parameters_from(values: &Values, context: &ModelContext) -> Result<SeatedHumanParameters, ModelError> {
    let file = values.string(vr::PARAMETER_FILE);
    if file.is_empty() {
        return parameters_of_variables(values);
    }
    let path = std::path::Path::new(file);
    let path = if path.is_absolute() {
        path.to_path_buf()
    } else {
        match context.resource_dir {
            Some(resources) => resources.join(path),
            None => {
                return Err(ModelError::InvalidValue {
                    variable: "parameter_file".into(),
                    message: format!("'{file}' is relative, but the importer gave no resources folder"),
                })
            }
        }
    };
    let parameters = SeatedHumanParameters::from_file(&path)?;
    refuse_conflicts(values, context, file, &parameters)?;
    Ok(parameters)
}

/// Refuses parameters the importer set to a value other than the file's and the start value.
fn refuse_conflicts(values: &Values, context: &ModelContext, file: &str, parameters: &SeatedHumanParameters) -> Result<(), ModelError> {
    let described = Values::new(&crate::cosim::generated::seated_human::DESCRIPTION);
    let start = context.start_values.unwrap_or(&described);
    for (spec, in_file) in parameter_values(parameters) {
        let set = values.get(spec.value_reference);
        if set != Some(&in_file) && set != start.get(spec.value_reference) {
            let unit = spec.unit.map(|u| format!(" {u}")).unwrap_or_default();
            let show = |v: Option<&Value>| match v {
                Some(Value::Real(x)) => format!("{x}{unit}"),
                Some(Value::Integer(i)) => i.to_string(),
                Some(Value::Boolean(b)) => b.to_string(),
                Some(Value::String(s)) => format!("'{s}'"),
                None => "nothing".into(),
            };
            return Err(ModelError::InvalidValue {
                variable: spec.name.into(),
                message: format!(
                    "the importer set {} = {}, but parameter_file '{file}' sets {} = {}: set it to the file's value or its start value {}, or leave parameter_file empty",
                    spec.name,
                    show(set),
                    spec.name,
                    show(Some(&in_file)),
                    show(start.get(spec.value_reference))
                ),
            });
        }
    }
    Ok(())
}

/// Every parameter of the FMU except `parameter_file`, with its value for `parameters`
/// (names and order as in the model description): what a parameter file puts in force,
/// what `seated-human bake` writes as start values and a calibration's `.ssv` lists.
pub fn parameter_values(parameters: &SeatedHumanParameters) -> Vec<(&'static VariableSpec, Value)> {
    let values = values_from(parameters);
    values
        .iter()
        .filter(|(spec, _)| spec.causality == Causality::Parameter && spec.value_reference != vr::PARAMETER_FILE)
        .map(|(spec, value)| (spec, value.clone()))
        .collect()
}

/// The parameters of the variables alone (no parameter file).
fn parameters_of_variables(values: &Values) -> Result<SeatedHumanParameters, ModelError> {
    let posture_index = values.integer(vr::POSTURE);
    let posture = Posture::from_index(posture_index).ok_or_else(|| ModelError::InvalidValue {
        variable: "posture".into(),
        message: format!("{posture_index} is not a posture (1 standard, 2 bent_forward, 3 relaxed)"),
    })?;
    let mut p = SeatedHumanParameters { posture, feet_on_seat: values.boolean(vr::FEET_ON_SEAT), ..Default::default() };
    for (r, field) in real_parameters(&mut p) {
        *field = values.real(r);
    }
    Ok(p)
}

/// The variable values that describe `parameters` (the inverse of [`parameters_from`]
/// without a parameter file): how in-process couplings instantiate this FMU with a
/// subject's full parameter set.
pub fn values_from(parameters: &SeatedHumanParameters) -> Values {
    let mut values = Values::new(&crate::cosim::generated::seated_human::DESCRIPTION);
    values.set_integer(vr::POSTURE, parameters.posture as i32);
    values.set_boolean(vr::FEET_ON_SEAT, parameters.feet_on_seat);
    let mut p = parameters.clone();
    for (r, field) in real_parameters(&mut p) {
        values.set_real(r, *field);
    }
    values
}

/// Every real parameter of the FMU with the model field it sets: one table for both
/// directions ([`parameters_from`], [`values_from`]).
fn real_parameters(p: &mut SeatedHumanParameters) -> Vec<(ValueReference, &mut f64)> {
    let SeatedHumanParameters { body_height_m, body_mass_kg, stiffness: k, damping, static_loads: l, extensions: e, .. } = p;
    let mut fields: Vec<(ValueReference, &mut f64)> = vec![
        (vr::BODY_HEIGHT, body_height_m),
        (vr::BODY_MASS, body_mass_kg),
        (vr::HEAD_NECK_AXIAL_STIFFNESS, &mut k.head_neck_axial_n_per_m),
        (vr::HEAD_NECK_TORSIONAL_STIFFNESS, &mut k.head_neck_torsional_nm_per_rad),
        (vr::NECK_TORSO_AXIAL_STIFFNESS, &mut k.neck_torso_axial_n_per_m),
        (vr::NECK_TORSO_TORSIONAL_STIFFNESS, &mut k.neck_torso_torsional_nm_per_rad),
        (vr::TORSO_UPPER_ARM_AXIAL_STIFFNESS, &mut k.torso_upper_arm_axial_n_per_m),
        (vr::TORSO_UPPER_ARM_PERPENDICULAR_STIFFNESS, &mut k.torso_upper_arm_perpendicular_n_per_m),
        (vr::TORSO_FOREARM_CONTACT_STIFFNESS, &mut k.torso_forearm_contact_n_per_m),
        (vr::TORSO_L3_DISC_AXIAL_STIFFNESS, &mut k.torso_l3_disc_axial_n_per_m),
        (vr::TORSO_L3_DISC_PERPENDICULAR_STIFFNESS, &mut k.torso_l3_disc_perpendicular_n_per_m),
        (vr::TORSO_L3_POSTERIOR_STIFFNESS, &mut k.torso_l3_posterior_n_per_m),
        (vr::LUMBAR_DISC_AXIAL_STIFFNESS, &mut k.lumbar_disc_axial_n_per_m),
        (vr::LUMBAR_DISC_PERPENDICULAR_STIFFNESS, &mut k.lumbar_disc_perpendicular_n_per_m),
        (vr::LUMBAR_POSTERIOR_STIFFNESS, &mut k.lumbar_posterior_n_per_m),
        (vr::BACK_MUSCLE_STIFFNESS, &mut k.back_muscle_n_per_m),
        (vr::VISCERA_TORSO_AXIAL_STIFFNESS, &mut k.viscera_torso_axial_n_per_m),
        (vr::VISCERA_TORSO_PERPENDICULAR_STIFFNESS, &mut k.viscera_torso_perpendicular_n_per_m),
        (vr::VISCERA_INTERNAL_AXIAL_STIFFNESS, &mut k.viscera_internal_axial_n_per_m),
        (vr::VISCERA_INTERNAL_PERPENDICULAR_STIFFNESS, &mut k.viscera_internal_perpendicular_n_per_m),
        (vr::VISCERA_SPINE_AXIAL_STIFFNESS, &mut k.viscera_spine_axial_n_per_m),
        (vr::VISCERA_SPINE_PERPENDICULAR_STIFFNESS, &mut k.viscera_spine_perpendicular_n_per_m),
        (vr::VISCERA_PELVIS_AXIAL_STIFFNESS, &mut k.viscera_pelvis_axial_n_per_m),
        (vr::VISCERA_PELVIS_PERPENDICULAR_STIFFNESS, &mut k.viscera_pelvis_perpendicular_n_per_m),
        (vr::PELVIS_SEAT_AXIAL_STIFFNESS, &mut k.pelvis_seat_axial_n_per_m),
        (vr::PELVIS_SEAT_PERPENDICULAR_STIFFNESS, &mut k.pelvis_seat_perpendicular_n_per_m),
        (vr::PELVIS_SEAT_TORSIONAL_STIFFNESS, &mut k.pelvis_seat_torsional_nm_per_rad),
        (vr::DAMPING_RATIO_HIGHER_MODES, &mut damping.higher_modes),
        (vr::DISC_DAMPING, &mut e.disc_damping_ns_per_m),
        (vr::SUPPORT_CONTACT_STIFFNESS, &mut e.support_contact_n_per_m),
        (vr::CUSHION_STIFFNESS, &mut e.cushion_stiffness_n_per_m),
        (vr::CUSHION_DAMPING, &mut e.cushion_damping_ns_per_m),
        (vr::CUSHION_MASS, &mut e.cushion_mass_kg),
        (vr::PELVIS_TISSUE_SOFTENING, &mut e.pelvis_tissue_softening_per_m),
        (vr::STATIC_FORCE_STANDARD, &mut l.force_standard_n),
        (vr::STATIC_MOMENT_STANDARD, &mut l.moment_standard_nm),
        (vr::STATIC_FORCE_BENT_FORWARD, &mut l.force_bent_forward_n),
        (vr::STATIC_MOMENT_BENT_FORWARD, &mut l.moment_bent_forward_nm),
        (vr::STATIC_FORCE_RELAXED, &mut l.force_relaxed_n),
        (vr::STATIC_MOMENT_RELAXED, &mut l.moment_relaxed_nm),
    ];
    for (r, z) in DAMPING_VRS.iter().zip(damping.table3.iter_mut()) {
        fields.push((*r, z));
    }
    fields
}

/// Total mass, static disc forces and the Table 3 mode frequencies of a model.
fn calculated_parameters(model: &SeatedHuman) -> Vec<(ValueReference, f64)> {
    let mut calculated = vec![(vr::TOTAL_MASS, model.linear.total_mass_kg)];
    for ((compression, shear), (compression_vr, shear_vr)) in DISC_OUTPUTS.into_iter().zip(DISC_STATIC_VRS) {
        calculated.push((compression_vr, model.static_value(compression)));
        calculated.push((shear_vr, model.static_value(shear)));
    }
    for (t, r) in MODE_VRS.iter().enumerate() {
        calculated.push((*r, model.diagnostics.table3_match[t].map_or(f64::NAN, |i| model.linear.modes[i].frequency_hz)));
    }
    calculated
}

/// The linear model the variable values describe, for the shared linear-FMU adapter.
pub fn definition(values: &Values, context: &ModelContext) -> Result<LinearDefinition, ModelError> {
    definition_after(values, context, None)
}

/// [`definition`] on a retune: the kinematics of the definition in force are reused where
/// the geometry is unchanged.
fn definition_after(values: &Values, context: &ModelContext, previous: Option<&LinearDefinition>) -> Result<LinearDefinition, ModelError> {
    let parameters = parameters_from(values, context)?;
    let parameters_in_force = if values.string(vr::PARAMETER_FILE).is_empty() {
        Vec::new()
    } else {
        parameter_values(&parameters).into_iter().map(|(spec, value)| (spec.value_reference, value)).collect()
    };
    // The FMU shows no mode descriptions: the model without them, fresh or retuned alike.
    let model = SeatedHuman::for_simulation(&parameters, previous.and_then(|p| p.kinematics.as_ref()))?;
    let calculated = calculated_parameters(&model);
    let feedback = model.pelvis_tissue.feedback(PELVIS_TISSUE_SUBSTEP_S);
    let (state_space, modes, kinematics) = (model.linear.state_space, model.second_order_modes, Some(model.kinematics));
    Ok(LinearDefinition { state_space, input_vrs: &INPUT_VRS, output_vrs: &OUTPUT_VRS, calculated, feedback, parameters_in_force, modes, kinematics })
}

/// The registry's factory for SeatedHuman.
pub fn create(values: &Values, context: &ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    linear_fmu::create(definition_after, values, context)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each row of the output table goes to the variable of its name and unit.
    #[test]
    fn output_rows_go_to_the_variables_of_their_name() {
        use crate::models::seated_human::outputs::OUTPUT_TABLE;
        let described = &crate::cosim::generated::seated_human::DESCRIPTION;
        for spec in OUTPUT_TABLE {
            let vr = output_value_reference(spec.output);
            let variable = described.variables.iter().find(|v| v.value_reference == vr).unwrap();
            assert_eq!((variable.name, variable.unit), (spec.name, Some(spec.unit)), "{:?}", spec.output);
            assert_eq!(variable.causality, Causality::Output);
        }
        assert_eq!(output_value_reference(Output::SeatForceZ), vr::SEAT_FZ);
    }

    /// Every field of the parameters goes through the variables and back unchanged.
    #[test]
    fn values_and_parameters_round_trip() {
        let mut p = SeatedHumanParameters { posture: Posture::BentForward, feet_on_seat: false, ..Default::default() };
        let mut n = 0;
        for (_, field) in real_parameters(&mut p) {
            n += 1;
            *field = if *field == 0.0 { 0.5 + n as f64 } else { *field * (1.0 + 0.01 * n as f64) };
        }
        let values = values_from(&p);
        let back = parameters_from(&values, &ModelContext::default()).unwrap();
        assert_eq!(back, p);
        // The table covers every real parameter of the model description.
        let declared = crate::cosim::generated::seated_human::DESCRIPTION
            .variables
            .iter()
            .filter(|v| v.causality == crate::cosim::variable_kinds::Causality::Parameter && v.value_type == crate::cosim::variable_kinds::ValueType::Real)
            .count();
        assert_eq!(n, declared);
    }
}
