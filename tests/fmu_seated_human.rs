//! The SeatedHuman FMU through its C API (the exported fmi2 functions of this library):
//! equilibrium, state round trips, independent instances, declared dependencies.

mod common;

use common::{callbacks, Log};
use seated_human::cosim::ValueReference;
use seated_human::cosim::generated::seated_human::{vr, DESCRIPTION, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
use seated_human::models::seated_human::{SeatedHuman, SeatedHumanParameters, INPUTS, OUTPUTS};
use std::ffi::CString;

fn instantiate(log: &Log) -> fmi2Component {
    common::instantiate_fmu(log, GUID)
}

fn initialized(log: &Log, mass_kg: f64) -> fmi2Component {
    common::initialized_fmu(log, GUID, &[(vr::BODY_MASS, mass_kg)])
}

fn get(c: fmi2Component, r: ValueReference) -> f64 {
    common::get_real(c, r)
}

const OUT: [ValueReference; 14] = [
    vr::L3L4_FC, vr::L3L4_FS, vr::L4L5_FC, vr::L4L5_FS, vr::L5S1_FC, vr::L5S1_FS, vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX,
    vr::FEET_FZ, vr::HEAD_AX, vr::HEAD_AZ, vr::PELVIS_AZ, vr::TORSO_AZ,
];

fn outputs(c: fmi2Component) -> Vec<f64> {
    common::get_reals(c, &OUT)
}

#[test]
fn with_zero_input_the_outputs_stay_at_static_equilibrium() {
    let log = Log::default();
    let c = initialized(&log, 82.0);
    let start = outputs(c);
    let weight = get(c, vr::TOTAL_MASS) * GRAVITY_M_PER_S2;
    assert!(((start[7] + start[9]) / weight - 1.0).abs() < 1e-3, "seat_Fz + feet_Fz = {} vs weight {weight}", start[7] + start[9]);
    assert_eq!(get(c, vr::L5S1_FC_STATIC), start[4]);
    let mut t = 0.0;
    for _ in 0..2000 {
        assert_eq!(fmi2DoStep(c, t, 1e-3, fmi2True), fmi2Status::fmi2OK);
        t += 1e-3;
    }
    let end = outputs(c);
    for (i, (a, b)) in start.iter().zip(&end).enumerate() {
        assert!((a - b).abs() <= 1e-9 * (1.0 + a.abs()), "{} drifted: {a} → {b}", OUTPUTS[i]);
    }
    fmi2FreeInstance(c);
}

#[test]
fn state_snapshots_and_serialization_round_trip_bit_exactly() {
    let log = Log::default();
    let c = initialized(&log, 82.0);
    let mut t = 0.0;
    let step = |c, t: &mut f64, n: usize| {
        for k in 0..n {
            let a = (2.0 * std::f64::consts::PI * 4.0 * *t).sin() + 0.1 * k as f64 % 0.3;
            assert_eq!(fmi2SetReal(c, &vr::SEAT_AZ.get(), 1, &a), fmi2Status::fmi2OK);
            assert_eq!(fmi2DoStep(c, *t, 1e-3, fmi2True), fmi2Status::fmi2OK);
            *t += 1e-3;
        }
    };
    step(c, &mut t, 300);
    let mut snapshot: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut snapshot), fmi2Status::fmi2OK);
    let mut size = 0usize;
    assert_eq!(fmi2SerializedFMUstateSize(c, snapshot, &mut size), fmi2Status::fmi2OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(fmi2SerializeFMUstate(c, snapshot, bytes.as_mut_ptr() as *mut _, size), fmi2Status::fmi2OK);
    let t_snap = t;
    step(c, &mut t, 200);
    let reference = outputs(c);

    assert_eq!(fmi2SetFMUstate(c, snapshot), fmi2Status::fmi2OK);
    let mut t2 = t_snap;
    step(c, &mut t2, 200);
    assert_eq!(outputs(c).iter().map(|v| v.to_bits()).collect::<Vec<_>>(), reference.iter().map(|v| v.to_bits()).collect::<Vec<_>>());

    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const _, size, &mut restored), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetFMUstate(c, restored), fmi2Status::fmi2OK);
    let mut t3 = t_snap;
    step(c, &mut t3, 200);
    assert_eq!(outputs(c).iter().map(|v| v.to_bits()).collect::<Vec<_>>(), reference.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    let mut s1 = snapshot;
    let mut s2 = restored;
    fmi2FreeFMUstate(c, &mut s1);
    fmi2FreeFMUstate(c, &mut s2);
    fmi2FreeInstance(c);
}

#[test]
fn two_instances_with_different_parameters_do_not_interfere() {
    let log = Log::default();
    let light = initialized(&log, 55.0);
    let heavy = initialized(&log, 100.0);
    let alone = initialized(&log, 55.0);
    let mut t = 0.0;
    for _ in 0..500 {
        let a = (2.0 * std::f64::consts::PI * 3.0 * t).sin();
        for c in [light, heavy, alone] {
            assert_eq!(fmi2SetReal(c, &vr::SEAT_AZ.get(), 1, &a), fmi2Status::fmi2OK);
        }
        assert_eq!(fmi2DoStep(light, t, 1e-3, fmi2True), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(heavy, t, 1e-3, fmi2True), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(alone, t, 1e-3, fmi2True), fmi2Status::fmi2OK);
        t += 1e-3;
    }
    assert_eq!(outputs(light), outputs(alone));
    assert!((get(heavy, vr::TOTAL_MASS) - 100.0).abs() < 1e-9 && (get(light, vr::TOTAL_MASS) - 55.0).abs() < 1e-9);
    assert_ne!(outputs(light)[7], outputs(heavy)[7]);
    for c in [light, heavy, alone] {
        fmi2FreeInstance(c);
    }
}

#[test]
fn absurd_parameters_and_illegal_calls_are_refused_with_a_message() {
    let log = Log::default();
    let c = instantiate(&log);
    assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), fmi2Status::fmi2Error);
    assert!(log.take().iter().any(|m| m.status == fmi2Status::fmi2Error && !m.text.is_empty()));
    fmi2FreeInstance(c);

    let c = instantiate(&log);
    let height = 2.5;
    assert_eq!(fmi2SetReal(c, &vr::BODY_HEIGHT.get(), 1, &height), fmi2Status::fmi2Error);
    assert!(log.take().iter().any(|m| m.text.contains("body_height")));
    fmi2FreeInstance(c);

    let c = instantiate(&log);
    let mass = -5.0;
    assert_ne!(fmi2SetReal(c, &vr::BODY_MASS.get(), 1, &mass), fmi2Status::fmi2OK);
    assert!(log.take().iter().any(|m| m.text.contains("body_mass")));
    fmi2FreeInstance(c);

    let c = initialized(&log, 82.0);
    let nan = f64::NAN;
    assert_eq!(fmi2SetReal(c, &vr::SEAT_AZ.get(), 1, &nan), fmi2Status::fmi2Error);
    assert!(log.take().iter().any(|m| m.status == fmi2Status::fmi2Error));
    fmi2FreeInstance(c);
}

/// The ModelStructure dependencies of the XML are the truth about direct feedthrough:
/// an output declared without dependencies has a zero row in D, and every non-zero entry
/// of D is declared.
#[test]
fn declared_output_dependencies_match_the_feedthrough_of_the_model() {
    let input_vrs = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ];
    // Every declared dependency is real in at least one configuration (not over-declared).
    let models: Vec<SeatedHuman> = [true, false].iter().map(|&f| SeatedHuman::new(&SeatedHumanParameters { feet_on_seat: f, ..Default::default() }).unwrap()).collect();
    for (row, &out_vr) in OUT.iter().enumerate() {
        let declared = DESCRIPTION.outputs.iter().find(|o| o.output == out_vr).expect("output in ModelStructure");
        for dep in declared.depends_on.expect("dependencies declared for every output") {
            let col = input_vrs.iter().position(|v| v == dep).expect("outputs depend on inputs only");
            let used = models.iter().any(|m| m.linear.state_space.d[(row, col)].abs() > 1e-9 * m.linear.state_space.d.row(row).amax().max(1.0));
            assert!(used, "{} declares a dependency on {} that the model does not have", OUTPUTS[row], INPUTS[col]);
        }
    }
    for feet_on_seat in [true, false] {
        let m = SeatedHuman::new(&SeatedHumanParameters { feet_on_seat, ..Default::default() }).unwrap();
        let d = &m.linear.state_space.d;
        for (row, &out_vr) in OUT.iter().enumerate() {
            let declared = DESCRIPTION.outputs.iter().find(|o| o.output == out_vr).expect("output in ModelStructure");
            let deps: Vec<ValueReference> = declared.depends_on.map(|d| d.to_vec()).unwrap_or_else(|| input_vrs.to_vec());
            let scale = d.row(row).amax().max(1.0);
            for (col, in_vr) in input_vrs.iter().enumerate() {
                if d[(row, col)].abs() > 1e-9 * scale {
                    assert!(deps.contains(in_vr), "{} depends on {} (D = {}) but does not declare it", OUTPUTS[row], INPUTS[col], d[(row, col)]);
                }
            }
        }
    }
}

fn instantiate_at(log: &Log, resources: &std::path::Path) -> fmi2Component {
    let cb = callbacks(log);
    let name = CString::new("occupant").unwrap();
    let guid = CString::new(GUID).unwrap();
    let location = CString::new(format!("file://{}", resources.display())).unwrap();
    let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), location.as_ptr(), &cb, fmi2False, fmi2False);
    assert!(!c.is_null(), "{:?}", log.take());
    c
}

#[test]
fn a_parameter_file_in_the_resources_replaces_the_parameters() {
    let dir = std::env::temp_dir().join(format!("seated-human-parameter-file-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A calibration result: its "parameters" object is what counts.
    std::fs::write(
        dir.join("calibrated.json"),
        r#"{"parameters": {"body_mass_kg": 90.0, "body_height_m": 1.80, "stiffness": {"pelvis_seat_axial_n_per_m": 80000.0}}, "measurement_model": {}}"#,
    )
    .unwrap();
    std::fs::write(dir.join("broken.json"), "{\"parameters\": {\"body_mass_kg\": }").unwrap();
    let log = Log::default();

    let c = instantiate_at(&log, &dir);
    let file = CString::new("calibrated.json").unwrap();
    let files = [file.as_ptr()];
    assert_eq!(fmi2SetString(c, &vr::PARAMETER_FILE.get(), 1, files.as_ptr()), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK, "{:?}", log.take());
    let mut expected_parameters = SeatedHumanParameters { body_mass_kg: 90.0, body_height_m: 1.80, ..Default::default() };
    expected_parameters.stiffness.pelvis_seat_axial_n_per_m = 80_000.0;
    let expected = SeatedHuman::new(&expected_parameters).unwrap();
    assert!((get(c, vr::TOTAL_MASS) - 90.0).abs() < 1e-9);
    let i = expected.diagnostics.table3_match[2].unwrap();
    assert_eq!(get(c, vr::MODE3_F), expected.linear.modes[i].frequency_hz);
    // With a parameter file, single tunable parameters are refused, not silently ignored.
    let k = 70_000.0;
    assert_eq!(fmi2SetReal(c, &vr::PELVIS_SEAT_AXIAL_STIFFNESS.get(), 1, &k), fmi2Status::fmi2Error);
    assert!(log.take().iter().any(|m| m.text.contains("parameter_file")));
    fmi2FreeInstance(c);

    let c = instantiate_at(&log, &dir);
    let file = CString::new("broken.json").unwrap();
    let files = [file.as_ptr()];
    assert_eq!(fmi2SetString(c, &vr::PARAMETER_FILE.get(), 1, files.as_ptr()), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2Error);
    let messages = log.take();
    assert!(messages.iter().any(|m| m.text.contains("broken.json") && m.text.contains("line 1")), "{messages:?}");
    fmi2FreeInstance(c);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_seat_cushion_parameters_reach_the_model() {
    use seated_human::numerics::discretisation::Simulator;
    let log = Log::default();
    let c = instantiate(&log);
    let (kc, cc) = (1.2e5, 600.0);
    assert_eq!(fmi2SetReal(c, &vr::CUSHION_STIFFNESS.get(), 1, &kc), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetReal(c, &vr::CUSHION_DAMPING.get(), 1, &cc), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK, "{:?}", log.take());
    let mut p = SeatedHumanParameters::default();
    p.extensions.cushion_stiffness_n_per_m = kc;
    p.extensions.cushion_damping_ns_per_m = cc;
    let cushion = SeatedHuman::new(&p).unwrap();
    let rigid = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
    let mut with = Simulator::new(cushion.linear.state_space.clone()).unwrap();
    let mut without = Simulator::new(rigid.linear.state_space.clone()).unwrap();
    let h = 1e-3;
    let mut a = 0.0;
    let (mut max_difference, mut max_rigid) = (0.0f64, 0.0f64);
    for i in 0..3000 {
        let t = i as f64 * h;
        a = (2.0 * std::f64::consts::PI * 4.5 * t).sin();
        assert_eq!(fmi2SetReal(c, &vr::SEAT_AZ.get(), 1, &a), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2Status::fmi2OK);
        with.step_zero_order_hold(&[0.0, a, 0.0, 0.0], h).unwrap();
        without.step_zero_order_hold(&[0.0, a, 0.0, 0.0], h).unwrap();
        let fz = OUTPUTS.iter().position(|n| *n == "seat_Fz").unwrap();
        let (y_with, y_without) = (with.output(&[0.0, a, 0.0, 0.0]).unwrap()[fz], without.output(&[0.0, a, 0.0, 0.0]).unwrap()[fz]);
        max_difference = f64::max(max_difference, (y_with - y_without).abs());
        max_rigid = f64::max(max_rigid, (y_without - rigid.static_output("seat_Fz").unwrap()).abs());
    }
    let fmu = outputs(c);
    let expected = with.output(&[0.0, a, 0.0, 0.0]).unwrap();
    for o in 0..OUTPUTS.len() {
        assert!((fmu[o] - expected[o]).abs() <= 1e-9 * expected[o].abs().max(1.0), "{}: {} vs {}", OUTPUTS[o], fmu[o], expected[o]);
    }
    // The cushion changes the seat force noticeably (at 4.5 Hz, near the main resonance).
    assert!(max_difference > 0.05 * max_rigid, "{max_difference} vs {max_rigid}");
    fmi2FreeInstance(c);
}

/// `cushion_mass` reaches the model: the FMU steps like the model with the cushion's top
/// mass, the mass changes the seat force, its static part includes the top's weight; a
/// negative mass, or a mass without the cushion, is refused naming `cushion_mass`.
#[test]
fn the_seat_cushion_mass_reaches_the_model() {
    use seated_human::numerics::discretisation::Simulator;
    let log = Log::default();
    let (kc, cc, mc) = (1.2e5, 600.0, 3.0);
    let c = common::initialized_fmu(&log, GUID, &[(vr::CUSHION_STIFFNESS, kc), (vr::CUSHION_DAMPING, cc), (vr::CUSHION_MASS, mc)]);
    let mut p = SeatedHumanParameters::default();
    p.extensions.cushion_stiffness_n_per_m = kc;
    p.extensions.cushion_damping_ns_per_m = cc;
    let massless = SeatedHuman::new(&p).unwrap();
    p.extensions.cushion_mass_kg = mc;
    let with_mass = SeatedHuman::new(&p).unwrap();
    let fz = OUTPUTS.iter().position(|n| *n == "seat_Fz").unwrap();
    let start = outputs(c);
    assert_eq!(start[fz], with_mass.static_output("seat_Fz").unwrap());
    assert!((start[fz] - massless.static_output("seat_Fz").unwrap() - mc * GRAVITY_M_PER_S2).abs() < 1e-9 * start[fz]);
    let mut with = Simulator::new(with_mass.linear.state_space.clone()).unwrap();
    let mut without = Simulator::new(massless.linear.state_space.clone()).unwrap();
    let h = 1e-3;
    let mut u = [0.0; 4];
    let (mut max_difference, mut max_massless) = (0.0f64, 0.0f64);
    for i in 0..3000 {
        let t = i as f64 * h;
        u[1] = (2.0 * std::f64::consts::PI * 9.0 * t).sin();
        assert_eq!(fmi2SetReal(c, &vr::SEAT_AZ.get(), 1, &u[1]), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2Status::fmi2OK);
        with.step_zero_order_hold(&u, h).unwrap();
        without.step_zero_order_hold(&u, h).unwrap();
        let (y_with, y_without) = (with.output(&u).unwrap()[fz], without.output(&u).unwrap()[fz]);
        max_difference = max_difference.max((y_with - mc * GRAVITY_M_PER_S2 - y_without).abs());
        max_massless = max_massless.max((y_without - massless.static_output("seat_Fz").unwrap()).abs());
    }
    let fmu = outputs(c);
    let expected = with.output(&u).unwrap();
    for o in 0..OUTPUTS.len() {
        assert!((fmu[o] - expected[o]).abs() <= 1e-9 * expected[o].abs().max(1.0), "{}: {} vs {}", OUTPUTS[o], fmu[o], expected[o]);
    }
    eprintln!("seat_Fz at 9 Hz: top mass changes it by {max_difference:.2} N of {max_massless:.2} N dynamic");
    assert!(max_difference > 0.03 * max_massless, "{max_difference} vs {max_massless}");
    fmi2FreeInstance(c);

    let c = instantiate(&log);
    let negative = -1.0;
    assert_ne!(fmi2SetReal(c, &vr::CUSHION_MASS.get(), 1, &negative), fmi2Status::fmi2OK);
    let messages = log.take();
    assert!(messages.iter().any(|m| m.text.contains("cushion_mass")), "{messages:?}");
    fmi2FreeInstance(c);
    // A mass without the cushion it rides on: refused when the model is built.
    let c = instantiate(&log);
    assert_eq!(fmi2SetReal(c, &vr::CUSHION_MASS.get(), 1, &mc), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2Error);
    let messages = log.take();
    assert!(messages.iter().any(|m| m.status == fmi2Status::fmi2Error && m.text.contains("cushion_mass")), "{messages:?}");
    fmi2FreeInstance(c);
}

/// `pelvis_tissue_softening` reaches the model: the FMU through the C API steps like the
/// pure-Rust model with the tissue law (same sub-steps), differs from the linear model at
/// 2 m/s², keeps its static outputs, and an absurd value is refused by name.
#[test]
fn the_pelvis_tissue_parameter_reaches_the_model() {
    use seated_human::models::seated_human::PELVIS_TISSUE_SUBSTEP_S;
    use seated_human::numerics::feedback::FeedbackSimulator;
    let log = Log::default();
    let beta = 150.0;
    let c = common::initialized_fmu(&log, GUID, &[(vr::PELVIS_TISSUE_SOFTENING, beta)]);
    let mut p = SeatedHumanParameters::default();
    p.extensions.pelvis_tissue_softening_per_m = beta;
    let soft = SeatedHuman::new(&p).unwrap();
    let linear = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
    let start = outputs(c);
    for o in 0..OUTPUTS.len() {
        assert_eq!(start[o], linear.linear.state_space.output_offset[o], "{}: statics unchanged", OUTPUTS[o]);
    }
    let mut with = FeedbackSimulator::new(soft.linear.state_space.clone(), soft.pelvis_tissue.feedback(PELVIS_TISSUE_SUBSTEP_S)).unwrap();
    let mut without = FeedbackSimulator::new(linear.linear.state_space.clone(), None).unwrap();
    let h = 5e-3; // five 1 ms sub-steps per communication step
    let fz = OUTPUTS.iter().position(|n| *n == "seat_Fz").unwrap();
    let (mut max_difference, mut max_linear) = (0.0f64, 0.0f64);
    let mut u = [0.0; 4];
    let mut y = [0.0; 14];
    let mut y_lin = [0.0; 14];
    for i in 0..600 {
        let t = i as f64 * h;
        u[1] = 2.0 * std::f64::consts::SQRT_2 * (2.0 * std::f64::consts::PI * 4.0 * t).sin();
        assert_eq!(fmi2SetReal(c, &vr::SEAT_AZ.get(), 1, &u[1]), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2Status::fmi2OK);
        with.step(&u, &[0.0; 4], &[0.0; 4], h).unwrap();
        without.step(&u, &[0.0; 4], &[0.0; 4], h).unwrap();
        with.output_into(&u, &mut y).unwrap();
        without.output_into(&u, &mut y_lin).unwrap();
        max_difference = max_difference.max((y[fz] - y_lin[fz]).abs());
        max_linear = max_linear.max((y_lin[fz] - linear.linear.state_space.output_offset[fz]).abs());
    }
    let fmu = outputs(c);
    for o in 0..OUTPUTS.len() {
        assert!((fmu[o] - y[o]).abs() <= 1e-9 * y[o].abs().max(1.0), "{}: {} vs {}", OUTPUTS[o], fmu[o], y[o]);
    }
    eprintln!("seat_Fz: largest difference to the linear tissue {max_difference:.1} N of {max_linear:.1} N dynamic");
    assert!(max_difference > 0.05 * max_linear, "{max_difference} vs {max_linear}");
    fmi2FreeInstance(c);

    let log = Log::default();
    let c = instantiate(&log);
    let absurd = 1.0e6;
    assert_ne!(fmi2SetReal(c, &vr::PELVIS_TISSUE_SOFTENING.get(), 1, &absurd), fmi2Status::fmi2OK);
    let messages = log.take();
    assert!(messages.iter().any(|m| m.text.contains("pelvis_tissue_softening")), "{messages:?}");
    fmi2FreeInstance(c);
}

/// Tunable parameters set in step mode retune the model to the one a fresh instance builds
/// from them (the retune reuses the geometry's reduction): the same calculated parameters and,
/// at rest, the same outputs, bit for bit.
#[test]
fn a_retune_in_step_mode_gives_the_model_of_a_fresh_instance() {
    let log = Log::default();
    let retuned = initialized(&log, 82.0);
    let stiffness = get(retuned, vr::PELVIS_SEAT_AXIAL_STIFFNESS) * 1.2;
    let force = get(retuned, vr::STATIC_FORCE_STANDARD) * 0.8;
    let changes = [(vr::PELVIS_SEAT_AXIAL_STIFFNESS, stiffness), (vr::STATIC_FORCE_STANDARD, force), (vr::DAMPING_RATIO_MODE3, 0.4)];
    let fresh = common::initialized_fmu(&log, GUID, &[(vr::BODY_MASS, 82.0), changes[0], changes[1], changes[2]]);
    let calculated = [vr::L3L4_FC_STATIC, vr::L4L5_FS_STATIC, vr::L5S1_FC_STATIC, vr::MODE1_F, vr::MODE3_F, vr::MODE8_F];
    let before = common::get_reals(retuned, &calculated);
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(fmi2DoStep(retuned, t, 1e-3, fmi2True), fmi2Status::fmi2OK);
        t += 1e-3;
    }
    for (r, value) in changes {
        assert_eq!(fmi2SetReal(retuned, &r.get(), 1, &value), fmi2Status::fmi2OK, "{:?}", log.take());
    }
    let after = common::get_reals(retuned, &calculated);
    assert_ne!(after, before, "the retune changed nothing");
    assert_eq!(after, common::get_reals(fresh, &calculated));
    assert_eq!(fmi2DoStep(retuned, t, 1e-3, fmi2True), fmi2Status::fmi2OK);
    assert_eq!(fmi2DoStep(fresh, 0.0, 1e-3, fmi2True), fmi2Status::fmi2OK);
    assert_eq!(outputs(retuned), outputs(fresh));
    fmi2FreeInstance(retuned);
    fmi2FreeInstance(fresh);
}
