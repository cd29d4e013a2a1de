//! The StandingHuman FMU through its C API against the pure-Rust model: the same state
//! space stepped by the simulator gives the same outputs; start values are the Rust
//! defaults; declared output dependencies match the model's direct feedthrough.

mod common;

use common::Log;
use seated_human::cosim::generated::standing_human::{vr, DESCRIPTION, GUID};
use seated_human::cosim::{Causality, Values};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use seated_human::cosim::bindings::standing as fmu;
use seated_human::models::standing::{self, StandingHumanParameters};
use seated_human::numerics::discretisation::Simulator;

#[test]
fn xml_start_values_are_the_rust_defaults() {
    let p = fmu::parameters_from(&Values::new(&DESCRIPTION));
    assert_eq!(p, StandingHumanParameters::default());
}

#[test]
fn declared_dependencies_match_the_direct_feedthrough() {
    let ss = standing::state_space(&StandingHumanParameters::default()).unwrap();
    for (o, r) in fmu::OUTPUT_VRS.iter().enumerate() {
        let spec = DESCRIPTION.variable(*r).unwrap();
        assert_eq!(spec.causality, Causality::Output);
        assert_eq!(spec.name, standing::output_names()[o]);
        let feedthrough = ss.d[(o, 0)].abs() > 1e-9;
        let declared = DESCRIPTION.outputs.iter().find(|u| u.output == *r).map(|u| u.depends_on.is_none_or(|d| !d.is_empty())).unwrap();
        assert_eq!(feedthrough, declared, "{}: D = {}", spec.name, ss.d[(o, 0)]);
    }
}

#[test]
fn fmu_steps_the_pure_rust_model_and_reports_its_modes() {
    let log = Log::default();
    let head_mass = 5.5;
    let c = common::initialized_fmu(&log, GUID, &[(vr::HEAD_MASS, head_mass)]);
    let mut p = StandingHumanParameters::default();
    p.masses_kg[0] = head_mass;
    let reduced = standing::assembly(&p).reduce().unwrap();
    let modes = seated_human::numerics::modal::undamped_modes(&reduced.kinematics.mass, &reduced.stiffness).unwrap();
    let mut f1 = 0.0;
    assert_eq!(fmi2GetReal(c, &vr::NATURAL_FREQUENCY_1.get(), 1, &mut f1), fmi2Status::fmi2OK);
    assert_eq!(f1, modes.natural_frequencies_hz[0]);
    let mut total = 0.0;
    assert_eq!(fmi2GetReal(c, &vr::TOTAL_MASS.get(), 1, &mut total), fmi2Status::fmi2OK);
    assert!((total - p.total_mass_kg()).abs() < 1e-12);

    let mut sim = Simulator::new(standing::state_space(&p).unwrap()).unwrap();
    let h = 1e-3;
    let mut worst = 0.0f64;
    for n in 0..3000 {
        let t = n as f64 * h;
        let a = 2.0 * (2.0 * std::f64::consts::PI * 5.0 * t).sin() + if n > 1500 { 0.7 } else { 0.0 };
        assert_eq!(fmi2SetReal(c, &vr::FLOOR_AZ.get(), 1, &a), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2Status::fmi2OK);
        sim.step_zero_order_hold(&[a], h).unwrap();
        let mut y = vec![0.0; fmu::OUTPUT_VRS.len()];
        assert_eq!(fmi2GetReal(c, fmu::OUTPUT_VRS.as_ptr().cast(), y.len(), y.as_mut_ptr()), fmi2Status::fmi2OK);
        let expected = sim.output(&[a]).unwrap();
        for (o, (got, want)) in y.iter().zip(expected.iter()).enumerate() {
            worst = worst.max((got - want).abs() / (1.0 + want.abs()));
            assert!((got - want).abs() <= 1e-12 * (1.0 + want.abs()), "{} at step {n}: {got} vs {want}", standing::output_names()[o]);
        }
    }
    fmi2FreeInstance(c);
    println!("largest FMU vs pure-Rust deviation {worst:e}");
}
