//! The calibration loop on synthetic shaker data with undeclared effects (virtual lab of
//! `seated_human::calibration::synth`): each library effect is diagnosed and at least halves
//! the error; clean data gives `none`; an effect outside the library gives `unexplained`.

mod calibration_support;

use calibration_support::run;
use seated_human::calibration::{model::Effect, synth};

fn check_effect(effect: Effect, values: Vec<f64>, seed: u64) {
    let s = run(effect.name(), seed, synth::Injected::Library(effect, values));
    assert_eq!(s.effect_class, effect.name(), "{}", s.reason);
    assert!(s.error_after <= 0.5 * s.error_before, "before {} after {}", s.error_before, s.error_after);
}

#[test]
fn no_effect_gives_none() {
    let s = run("none", 11, synth::Injected::None);
    assert_eq!(s.effect_class, "none", "{}", s.reason);
    assert!(s.effect_parameters.is_empty());
}

#[test]
fn notch_outside_library_is_unexplained() {
    let s = run("notch", 12, synth::Injected::Notch { frequency_hz: 9.0, zeta_zero: 0.02, zeta_pole: 0.15 });
    assert_eq!(s.effect_class, "unexplained", "{}", s.reason);
}

#[test]
fn measurement_mass() {
    check_effect(Effect::MeasurementMass, vec![6.0], 13);
}

#[test]
fn measurement_delay() {
    check_effect(Effect::MeasurementDelay, vec![0.006], 14);
}

#[test]
fn sensor_filter() {
    check_effect(Effect::SensorFilter, vec![12.0], 15);
}

#[test]
fn seat_contact_compliance() {
    check_effect(Effect::SeatContactCompliance, vec![1.2e5, 600.0, 0.0], 16);
}

#[test]
fn support_contact() {
    check_effect(Effect::SupportContact, vec![2.0e4], 17);
}

#[test]
fn amplitude_nonlinearity() {
    check_effect(Effect::AmplitudeNonlinearity, vec![150.0], 18);
}

#[test]
fn tissue_viscoelasticity() {
    check_effect(Effect::TissueViscoelasticity, vec![6000.0], 19);
}

/// The smallest disc damping the loop resolves at 3 % noise (docs/calibration.md,
/// "Discrete damping"): 1200 N·s/m with these records (at 900 N·s/m the base fit is within
/// the random error and nothing is tried). Its excess over the modal damping shows as the
/// base fit's residual above 8 Hz; the damper is found, its interval excludes the null and
/// the final model is within the noise.
#[test]
fn tissue_viscoelasticity_at_the_smallest_resolvable_strength() {
    let s = run("tissue-viscoelasticity-small", 19, synth::Injected::Library(Effect::TissueViscoelasticity, vec![1200.0]));
    assert_eq!(s.effect_class, Effect::TissueViscoelasticity.name(), "{}", s.reason);
    let damping = &s.effects[0].intervals[0];
    assert!(!damping.null_in_interval && (damping.value - 1200.0).abs() <= 0.15 * 1200.0, "{damping:?}");
    assert!(s.error_after <= 1.2 * s.noise_error, "after {} noise {}", s.error_after, s.noise_error);
}
