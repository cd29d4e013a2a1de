//! The SuspendedDriver FMU through its C API against the pure-Rust model.

mod common;

use common::Log;
use seated_human::cosim::generated::suspended_driver::{vr, DESCRIPTION, GUID};
use seated_human::cosim::Values;
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use seated_human::cosim::bindings::suspended_driver as fmu;
use seated_human::models::suspended_driver::{self as driver, SuspendedDriverParameters};
use seated_human::numerics::modal_stepping::ExactStepper;

#[test]
fn xml_start_values_are_the_rust_defaults() {
    assert_eq!(fmu::parameters_from(&Values::new(&DESCRIPTION)), SuspendedDriverParameters::default());
}

#[test]
fn declared_dependencies_match_the_direct_feedthrough() {
    let ss = driver::state_space(&SuspendedDriverParameters::default()).unwrap();
    for (o, r) in fmu::OUTPUT_VRS.iter().enumerate() {
        let spec = DESCRIPTION.variable(*r).unwrap();
        assert_eq!(spec.name, driver::OUTPUTS[o]);
        let declared = DESCRIPTION.outputs.iter().find(|u| u.output == *r).map(|u| u.depends_on.is_none_or(|d| !d.is_empty())).unwrap();
        assert_eq!(ss.d[(o, 0)].abs() > 1e-9, declared, "{}: D = {}", spec.name, ss.d[(o, 0)]);
    }
}

#[test]
fn fmu_steps_the_pure_rust_model() {
    let log = Log::default();
    let k = 9000.0;
    let c = common::initialized_fmu(&log, GUID, &[(vr::SEAT_STIFFNESS, k)]);
    let p = SuspendedDriverParameters { seat_stiffness_n_per_m: k, ..Default::default() };
    let mut total = 0.0;
    assert_eq!(fmi2GetReal(c, &vr::TOTAL_MASS.get(), 1, &mut total), fmi2Status::fmi2OK);
    assert_eq!(total, driver::driver_mass_kg());
    let mut sim = ExactStepper::new(driver::state_space(&p).unwrap()).unwrap();
    let h = 1e-3;
    for n in 0..3000 {
        let t = n as f64 * h;
        let a = 1.5 * (2.0 * std::f64::consts::PI * 1.7 * t).sin() + 0.4 * (2.0 * std::f64::consts::PI * 6.0 * t).sin();
        assert_eq!(fmi2SetReal(c, &vr::FLOOR_AZ.get(), 1, &a), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2Status::fmi2OK);
        sim.step(&[a], &[0.0], &[0.0], h).unwrap();
        let mut y = vec![0.0; fmu::OUTPUT_VRS.len()];
        assert_eq!(fmi2GetReal(c, fmu::OUTPUT_VRS.as_ptr().cast(), y.len(), y.as_mut_ptr()), fmi2Status::fmi2OK);
        let expected: Vec<f64> = (0..y.len()).map(|o| sim.output_row(o, &[a])).collect();
        for (o, (got, want)) in y.iter().zip(expected.iter()).enumerate() {
            assert!((got - want).abs() <= 1e-12 * (1.0 + want.abs()), "{} at step {n}: {got} vs {want}", driver::OUTPUTS[o]);
        }
    }
    // a negative cushion damping is outside the declared range and refused
    assert_ne!(fmi2SetReal(c, &vr::CUSHION_DAMPING.get(), 1, &-1.0), fmi2Status::fmi2OK);
    fmi2FreeInstance(c);
}
