//! `fmi2GetDirectionalDerivative` through the C API: for every FMU whose modelDescription.xml
//! says `providesDirectionalDerivative="true"`, the derivative of every output with respect
//! to every input equals a central difference taken through the C API (input u ± δ,
//! fmi2GetReal, no step), also with SeatedHuman's nonlinear pelvis tissue in force and in
//! initialization mode; the other FMUs refuse the call. Every refused call returns
//! `fmi2Error`, logs the value reference at fault and leaves dvUnknown as it was.

mod common;

use common::{initialized_fmu, instantiate_fmu, Log};
use seated_human::cosim::ValueReference;
use seated_human::cosim::generated::seated_human::{vr, DESCRIPTION, GUID};
use seated_human::cosim::linear_derivatives::feedthrough;
use seated_human::cosim::registry;
use seated_human::cosim::{Causality, ModelContext, ModelDescription, ValueType, Values};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::ptr::{null, null_mut};

use fmi2Status::*;

/// |J − FD| ≤ TOLERANCE · max(1, |FD|) per entry: the outputs are linear in the inputs at a
/// fixed state, so the central difference is exact but for rounding (at most 1e-16 · |y| / δ,
/// 1e-10 for forces of kN and δ = 1e-3; measured: 3e-12). A relative error of 1e-6 in D
/// fails it.
const TOLERANCE: f64 = 1e-9;
/// Written into dvUnknown before a call that must be refused: still there after it.
const UNTOUCHED: f64 = -12345.0;

fn declares_directional_derivatives(identifier: &str) -> bool {
    let path = format!("{}/modelDescription/{identifier}.xml", env!("CARGO_MANIFEST_DIR"));
    let xml = std::fs::read_to_string(&path).unwrap();
    match (xml.contains("providesDirectionalDerivative=\"true\""), xml.contains("providesDirectionalDerivative=\"false\"")) {
        (true, false) => true,
        (false, true) => false,
        other => panic!("{identifier}: providesDirectionalDerivative is not declared once: {other:?}"),
    }
}

fn signals(description: &ModelDescription, causality: Causality) -> Vec<ValueReference> {
    description.variables.iter().filter(|v| v.causality == causality && v.value_type == ValueType::Real).map(|v| v.value_reference).collect()
}

fn derivative(c: fmi2Component, unknowns: &[ValueReference], knowns: &[ValueReference], dv_known: &[f64]) -> Vec<f64> {
    let mut out = vec![f64::NAN; unknowns.len()];
    let status = fmi2GetDirectionalDerivative(c, unknowns.as_ptr().cast(), unknowns.len(), knowns.as_ptr().cast(), knowns.len(), dv_known.as_ptr(), out.as_mut_ptr());
    assert_eq!(status, fmi2OK);
    out
}

/// ∂outputs/∂input by a central difference through fmi2SetReal/fmi2GetReal; the input is
/// restored afterwards.
fn central_difference(c: fmi2Component, outputs: &[ValueReference], input: ValueReference) -> Vec<f64> {
    let u = common::get_real(c, input);
    let delta = 1e-3 * u.abs().max(1.0);
    assert_eq!(common::set_real(c, input, u + delta), fmi2OK);
    let plus = common::get_reals(c, outputs);
    assert_eq!(common::set_real(c, input, u - delta), fmi2OK);
    let minus = common::get_reals(c, outputs);
    assert_eq!(common::set_real(c, input, u), fmi2OK);
    plus.iter().zip(&minus).map(|(p, m)| (p - m) / (2.0 * delta)).collect()
}

/// Drives the inputs with distinct non-zero values for `steps` steps of 1 ms, so that the
/// state (and a nonlinear element's deflection) is away from rest.
fn drive(c: fmi2Component, inputs: &[ValueReference], amplitude: f64, steps: usize) {
    for k in 0..steps {
        let t = k as f64 * 1e-3;
        for (i, &r) in inputs.iter().enumerate() {
            let value = amplitude * (1.0 + 0.3 * i as f64) * (2.0 * std::f64::consts::PI * (3.0 + i as f64) * t).sin();
            assert_eq!(common::set_real(c, r, value), fmi2OK);
        }
        assert_eq!(fmi2DoStep(c, t, 1e-3, fmi2True), fmi2OK);
    }
}

/// The Jacobian by fmi2GetDirectionalDerivative (one call per input, all outputs) checked
/// against central differences entry by entry, and one call with all inputs at once against
/// the same combination of the differences; every significant entry is a dependency the
/// ModelStructure declares. Returns the number of significant entries.
fn check_against_differences(c: fmi2Component, description: &ModelDescription, what: &str) -> usize {
    let (outputs, inputs) = (signals(description, Causality::Output), signals(description, Causality::Input));
    let (mut nonzero, mut largest_error) = (0, 0.0_f64);
    let mut combined = vec![0.0; outputs.len()];
    let weights: Vec<f64> = (0..inputs.len()).map(|j| 0.5 - 0.7 * j as f64).collect();
    for (j, &u) in inputs.iter().enumerate() {
        let exact = derivative(c, &outputs, &[u], &[1.0]);
        let difference = central_difference(c, &outputs, u);
        let column_scale = difference.iter().fold(1.0_f64, |m, d| m.max(d.abs()));
        for (i, &y) in outputs.iter().enumerate() {
            let scale = difference[i].abs().max(1.0);
            largest_error = largest_error.max((exact[i] - difference[i]).abs() / scale);
            assert!(
                (exact[i] - difference[i]).abs() <= TOLERANCE * scale,
                "{what}: ∂(vr {y})/∂(vr {u}) = {} by fmi2GetDirectionalDerivative, {} by central difference",
                exact[i],
                difference[i]
            );
            // D's rounding residue (1e-31 where an output does not depend on an input) is no dependency.
            if exact[i].abs() > 1e-9 * column_scale {
                nonzero += 1;
                let declared = description.outputs.iter().find(|o| o.output == y).and_then(|o| o.depends_on);
                assert!(declared.is_none_or(|d| d.contains(&u)), "{what}: vr {y} depends on vr {u} (∂ = {}), the ModelStructure does not declare it", exact[i]);
            }
            combined[i] += weights[j] * exact[i];
        }
    }
    eprintln!("{what}: {nonzero} significant entries, largest |J - FD| / max(1, |FD|) = {largest_error:.1e}");
    let all = derivative(c, &outputs, &inputs, &weights);
    for (i, (a, b)) in all.iter().zip(&combined).enumerate() {
        assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{what}: vr {}: J·dv = {a}, the sum of the columns {b}", outputs[i]);
    }
    nonzero
}

/// The linear adapter's entries are D's at the signals' positions; value references outside
/// the state space (a parameter, an input as output, an unknown number) give none.
#[test]
fn linear_entries_are_those_of_d_by_value_reference() {
    let values = Values::new(&DESCRIPTION);
    let definition = seated_human::cosim::bindings::seated_human::definition(&values, &ModelContext::default()).unwrap();
    let d = &definition.state_space.d;
    for (row, &y) in definition.output_vrs.iter().enumerate() {
        for (column, &u) in definition.input_vrs.iter().enumerate() {
            assert_eq!(feedthrough(&definition, d, y, u), Some(d[(row, column)]));
        }
    }
    assert_eq!(feedthrough(&definition, d, vr::L5S1_FC, vr::BODY_MASS), None);
    assert_eq!(feedthrough(&definition, d, vr::SEAT_AZ, vr::SEAT_AZ), None);
    assert_eq!(feedthrough(&definition, d, ValueReference::new(99_999), vr::SEAT_AZ), None);
}

#[test]
fn derivatives_equal_central_differences_for_every_fmu_that_declares_them() {
    let mut checked = Vec::new();
    for model in registry::models() {
        let description = model.description;
        let identifier = description.model_identifier;
        let log = Log::default();
        let c = initialized_fmu(&log, description.guid, &[]);
        let inputs = signals(description, Causality::Input);
        drive(c, &inputs, 2.0, 50);
        if declares_directional_derivatives(identifier) {
            let significant = check_against_differences(c, description, identifier);
            // SemiSupineHuman's and StandingHuman's outputs depend on the states only (D = 0).
            let declared = description.outputs.iter().any(|o| o.depends_on.is_none_or(|d| !d.is_empty()));
            assert!(significant > 0 || !declared, "{identifier}: the ModelStructure declares direct feedthrough, every derivative is zero");
            checked.push((identifier, significant));
        } else {
            let outputs = signals(description, Causality::Output);
            let mut out = [UNTOUCHED];
            let status = fmi2GetDirectionalDerivative(c, &outputs[0].get(), 1, &inputs[0].get(), 1, &1.0, out.as_mut_ptr());
            assert_eq!(status, fmi2Error, "{identifier} declares no directional derivatives but gave one");
            assert!(log.has(fmi2Error, "providesDirectionalDerivative=\"false\""), "{identifier}");
            assert_eq!(out, [UNTOUCHED]);
        }
        fmi2FreeInstance(c);
    }
    let names: Vec<&str> = checked.iter().map(|(name, _)| *name).collect();
    assert_eq!(names, ["SeatedHuman", "SemiSupineHuman", "StandingHuman", "SuspendedDriver"]);
    assert!(checked[0].1 > 0 && checked[3].1 > 0, "SeatedHuman and SuspendedDriver have direct feedthrough: {checked:?}");
}

/// With the amplitude-dependent pelvis tissue (a nonlinear element closing the linear
/// model) the outputs still depend on the inputs through D alone: the element's force is a
/// function of the state. The drive is large enough that the outputs differ from the
/// linear model's.
#[test]
fn derivatives_hold_with_the_nonlinear_pelvis_tissue() {
    let description = registry::find_by_guid(GUID).unwrap().description;
    let outputs = signals(description, Causality::Output);
    let inputs = signals(description, Causality::Input);
    let log = Log::default();
    let nonlinear = initialized_fmu(&log, GUID, &[(vr::PELVIS_TISSUE_SOFTENING, 2000.0)]);
    let linear = initialized_fmu(&log, GUID, &[]);
    for c in [nonlinear, linear] {
        drive(c, &inputs, 6.0, 120);
    }
    let (a, b) = (common::get_reals(nonlinear, &[vr::SEAT_FZ]), common::get_reals(linear, &[vr::SEAT_FZ]));
    assert!((a[0] - b[0]).abs() > 1.0, "seat_Fz {} (nonlinear) vs {} (linear): the tissue law is not in force", a[0], b[0]);
    let nonzero = check_against_differences(nonlinear, description, "SeatedHuman, pelvis_tissue_softening = 2000");
    assert!(nonzero > 0);
    assert_eq!(derivative(nonlinear, &outputs, &inputs, &[1.0, -2.0, 0.5, 3.0]), derivative(linear, &outputs, &inputs, &[1.0, -2.0, 0.5, 3.0]), "D is that of the linear model");
    fmi2FreeInstance(nonlinear);
    fmi2FreeInstance(linear);
}

/// In initialization mode the model is built on demand, as for fmi2GetReal of an output.
#[test]
fn derivatives_in_initialization_mode_are_those_after_it() {
    let log = Log::default();
    let c = instantiate_fmu(&log, GUID);
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    let before = derivative(c, &[vr::FEET_FZ, vr::PELVIS_AZ], &[vr::FLOOR_AZ, vr::SEAT_AZ], &[1.0, 1.0]);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    let after = derivative(c, &[vr::FEET_FZ, vr::PELVIS_AZ], &[vr::FLOOR_AZ, vr::SEAT_AZ], &[1.0, 1.0]);
    assert_eq!(before, after);
    assert!(after.iter().all(|d| *d != 0.0), "{after:?}");
    fmi2FreeInstance(c);
}

/// One refused call on a fresh, initialized SeatedHuman: `fmi2Error`, a logged message
/// containing `expected`, dvUnknown untouched.
fn assert_refused(unknowns: *const u32, n_unknown: usize, knowns: *const u32, n_known: usize, dv_known: *const f64, expected: &str) {
    let log = Log::default();
    let c = initialized_fmu(&log, GUID, &[]);
    let mut out = [UNTOUCHED; 4];
    let status = fmi2GetDirectionalDerivative(c, unknowns, n_unknown, knowns, n_known, dv_known, out.as_mut_ptr());
    assert_eq!(status, fmi2Error, "expected a refusal: {expected}");
    assert!(log.has(fmi2Error, expected), "{expected}");
    assert_eq!(out, [UNTOUCHED; 4], "dvUnknown written by a refused call ({expected})");
    fmi2FreeInstance(c);
}

#[test]
fn wrong_arguments_are_refused_and_nothing_is_written() {
    let dv = [1.0, 2.0];
    let known = [vr::SEAT_AZ, vr::FLOOR_AZ];
    let outputs = [vr::FEET_FZ, vr::PELVIS_AZ];
    // The first entry is fine, the second is not: the first slot stays untouched too.
    let cases: [(&[ValueReference], &[ValueReference], String); 7] = [
        (&[vr::FEET_FZ, vr::BODY_MASS], &known, format!("value reference {} (body_mass) is not an output", vr::BODY_MASS)),
        (&[vr::FEET_FZ, vr::SEAT_AZ], &known, format!("value reference {} (seat_az) is not an output", vr::SEAT_AZ)),
        (&[vr::TOTAL_MASS], &known, format!("value reference {} (total_mass) is not an output", vr::TOTAL_MASS)),
        (&[vr::FEET_FZ, ValueReference::new(99_999)], &known, "unknown value reference 99999 in vUnknown_ref".into()),
        (&outputs, &[vr::SEAT_AZ, vr::L5S1_FC], format!("value reference {} (L5S1_Fc) is not a Real input", vr::L5S1_FC)),
        (&outputs, &[vr::BODY_MASS], format!("value reference {} (body_mass) is not a Real input", vr::BODY_MASS)),
        (&outputs, &[vr::SEAT_AZ, ValueReference::new(4242)], "unknown value reference 4242 in vKnown_ref".into()),
    ];
    for (unknowns, knowns, expected) in &cases {
        assert_refused(unknowns.as_ptr().cast(), unknowns.len(), knowns.as_ptr().cast(), knowns.len(), dv.as_ptr(), expected);
    }

    assert_refused(null(), 2, known.as_ptr().cast(), 2, dv.as_ptr(), "vUnknown_ref is NULL");
    assert_refused(outputs.as_ptr().cast(), 2, null(), 2, dv.as_ptr(), "vKnown_ref is NULL");
    assert_refused(outputs.as_ptr().cast(), 2, known.as_ptr().cast(), 2, null(), "dvKnown is NULL");

    let log = Log::default();
    let c = initialized_fmu(&log, GUID, &[]);
    let status = fmi2GetDirectionalDerivative(c, outputs.as_ptr().cast(), 2, known.as_ptr().cast(), 2, dv.as_ptr(), null_mut());
    assert_eq!(status, fmi2Error);
    assert!(log.has(fmi2Error, "dvUnknown is NULL"));
    fmi2FreeInstance(c);

    // Nothing asked, nothing given: legal with NULL arrays.
    let c = initialized_fmu(&log, GUID, &[]);
    assert_eq!(fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()), fmi2OK);
    fmi2FreeInstance(c);
}

#[test]
fn a_call_before_initialization_is_refused() {
    let log = Log::default();
    let c = instantiate_fmu(&log, GUID);
    let mut out = [UNTOUCHED];
    let status = fmi2GetDirectionalDerivative(c, &vr::FEET_FZ.get(), 1, &vr::FLOOR_AZ.get(), 1, &1.0, out.as_mut_ptr());
    assert_eq!(status, fmi2Error);
    assert!(log.has(fmi2Error, "not allowed in state instantiated"));
    assert_eq!(out, [UNTOUCHED]);
    fmi2FreeInstance(c);
}
