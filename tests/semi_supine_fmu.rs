//! The SemiSupineHuman FMU through its C API (the exported fmi2 functions of this library):
//! static equilibrium, the steady sine response against the pure-Rust model's apparent mass,
//! calculated parameters, retuning, and bit-equal stepping with the pure-Rust simulator.

mod common;

use common::Log;
use seated_human::cosim::ValueReference;
use seated_human::analysis::frf;
use seated_human::cosim::generated::semi_supine_human::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
use seated_human::cosim::bindings::semi_supine::OUTPUT_VRS;
use seated_human::models::semi_supine::{SemiSupineHuman, SemiSupineParameters, OUTPUTS};
use seated_human::numerics::modal_stepping::ExactStepper;
use std::f64::consts::PI;

fn initialized(log: &Log, set: &[(ValueReference, f64)]) -> fmi2Component {
    common::initialized_fmu(log, GUID, set)
}

fn get(c: fmi2Component, r: ValueReference) -> f64 {
    common::get_real(c, r)
}

fn outputs(c: fmi2Component) -> Vec<f64> {
    common::get_reals(c, &OUTPUT_VRS)
}

/// Support acceleration a(t) = A sin(2π f t) with its first two derivatives.
fn sine(amplitude: f64, frequency_hz: f64, t: f64) -> [f64; 3] {
    let w = 2.0 * PI * frequency_hz;
    [amplitude * (w * t).sin(), amplitude * w * (w * t).cos(), -amplitude * w * w * (w * t).sin()]
}

/// One step of the FMU with the sine on support_az (value and derivatives at t).
fn step(c: fmi2Component, t: f64, h: f64, a: [f64; 3]) {
    let r = vr::SUPPORT_AZ;
    assert_eq!(fmi2SetReal(c, &r.get(), 1, &a[0]), fmi2Status::fmi2OK);
    let orders = [1, 2];
    let refs = [r, r];
    let values = [a[1], a[2]];
    assert_eq!(fmi2SetRealInputDerivatives(c, refs.as_ptr().cast(), 2, orders.as_ptr(), values.as_ptr()), fmi2Status::fmi2OK);
    assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2Status::fmi2OK);
}

#[test]
fn at_rest_the_support_carries_the_weight_and_calculated_parameters_are_the_models() {
    let log = Log::default();
    let c = initialized(&log, &[]);
    let model = SemiSupineHuman::new(&SemiSupineParameters::default()).unwrap();
    let y0 = outputs(c);
    let weight = get(c, vr::TOTAL_MASS) * GRAVITY_M_PER_S2;
    assert!((y0[1] / weight - 1.0).abs() < 1e-9, "support_Fz {} vs weight {weight}", y0[1]);
    let mut t = 0.0;
    for _ in 0..500 {
        assert_eq!(fmi2DoStep(c, t, 1e-3, fmi2True), fmi2Status::fmi2OK);
        t += 1e-3;
    }
    assert_eq!(outputs(c), y0, "nothing moves without input");
    assert!((get(c, vr::APPARENT_MASS_PEAK_FREQUENCY) - model.vertical_apparent_mass_peak().unwrap().frequency_hz).abs() < 1e-9);
    assert!((get(c, vr::APPARENT_MASS_PEAK_FREQUENCY) - 7.85).abs() < 0.08);
    assert!((get(c, vr::MODE4_F) - model.modes[3].frequency_hz).abs() < 1e-9);
    fmi2FreeInstance(c);
}

/// A 1 m/s² sine at the apparent-mass peak: after 8 s the amplitude of support_Fz −
/// weight is |M_V(f)| · 1 m/s² of the pure-Rust model's frequency response (0.5 %), and the
/// FMU's outputs equal those of the pure-Rust simulator stepped alike, bit for bit.
#[test]
fn sine_response_equals_the_pure_rust_model() {
    let log = Log::default();
    let c = initialized(&log, &[]);
    let model = SemiSupineHuman::new(&SemiSupineParameters::default()).unwrap();
    let mut simulator = ExactStepper::new(model.state_space.clone()).unwrap();
    let f = 7.85;
    let h = 1e-3;
    let weight = model.total_mass_kg() * GRAVITY_M_PER_S2;
    let mut amplitude: f64 = 0.0;
    for k in 0..10_000 {
        let t = k as f64 * h;
        let a = sine(1.0, f, t);
        step(c, t, h, a);
        simulator.step(&[0.0, a[0]], &[0.0, a[1]], &[0.0, a[2]], h).unwrap();
        if k >= 8_000 {
            let y = outputs(c);
            amplitude = amplitude.max((y[1] - weight).abs());
            if k % 500 == 0 {
                let u_end = sine(1.0, f, t + h)[0];
                let reference: Vec<f64> = (0..OUTPUTS.len()).map(|i| simulator.output_row(i, &[0.0, u_end])).collect();
                for (i, name) in OUTPUTS.iter().enumerate() {
                    assert_eq!(y[i].to_bits(), reference[i].to_bits(), "{name} at {t} s: {} vs {}", y[i], reference[i]);
                }
            }
        }
    }
    let expected = frf::frequency_response(&model.state_space, &SemiSupineHuman::vertical_apparent_mass_spec(), &[f]).unwrap().values[0].norm();
    println!("support_Fz amplitude {amplitude:.4} N vs |M_V({f} Hz)| · 1 m/s² = {expected:.4} N");
    assert!((amplitude / expected - 1.0).abs() < 5e-3, "{amplitude} vs {expected}");
    fmi2FreeInstance(c);
}

/// A tunable parameter changed in event mode moves the apparent-mass peak (kv2 up 10 %: the
/// section 4 sensitivity gives +3.9 % on R2), and an invalid one is refused.
#[test]
fn retuning_the_torso_stiffness_moves_the_peak() {
    let log = Log::default();
    let c = initialized(&log, &[]);
    let before = get(c, vr::APPARENT_MASS_PEAK_FREQUENCY);
    let kv2 = vr::CONTACT_VERTICAL_STIFFNESS_TORSO;
    let stiffer = get(c, kv2) * 1.1;
    assert_eq!(fmi2SetReal(c, &kv2.get(), 1, &stiffer), fmi2Status::fmi2OK);
    let after = get(c, vr::APPARENT_MASS_PEAK_FREQUENCY);
    println!("peak {before:.4} Hz -> {after:.4} Hz with kv2 × 1.1");
    assert!(after / before - 1.0 > 0.02 && after / before - 1.0 < 0.06, "{before} -> {after}");
    let zero = 0.0;
    assert_ne!(fmi2SetReal(c, &vr::MASS_TORSO.get(), 1, &zero), fmi2Status::fmi2OK);
    fmi2FreeInstance(c);
}

/// `geometry_reading` selects the sign reading of Table 1: 2 (all positive, as printed) gives
/// the modes of the pure-Rust all-positive model; a value outside the enumeration is refused
/// naming the parameter.
#[test]
fn geometry_reading_selects_the_table_1_signs() {
    use seated_human::models::semi_supine::{Geometry, GeometryReading};
    let log = Log::default();
    let c = common::instantiate_fmu(&log, GUID);
    assert_eq!(common::set_integer(c, vr::GEOMETRY_READING, 2), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    let all_positive = SemiSupineParameters { geometry: Geometry::of_reading(GeometryReading::AllPositive), ..SemiSupineParameters::default() };
    let model = SemiSupineHuman::new(&all_positive).unwrap();
    assert!((get(c, vr::MODE1_F) - model.modes[0].frequency_hz).abs() < 1e-9);
    let posture = SemiSupineHuman::new(&SemiSupineParameters::default()).unwrap();
    assert!((get(c, vr::MODE1_F) - posture.modes[0].frequency_hz).abs() > 0.1);
    fmi2FreeInstance(c);

    let log = Log::default();
    let c = common::instantiate_fmu(&log, GUID);
    // refused when set (outside the enumeration) or, at the latest, when the model is built
    let mut status = common::set_integer(c, vr::GEOMETRY_READING, 3);
    if status == fmi2Status::fmi2OK {
        assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
        status = fmi2EnterInitializationMode(c);
        if status == fmi2Status::fmi2OK {
            status = fmi2ExitInitializationMode(c);
        }
    }
    assert_ne!(status, fmi2Status::fmi2OK);
    let messages = format!("{:?}", log.take());
    assert!(messages.contains("geometry_reading"), "{messages}");
    fmi2FreeInstance(c);
}
