//! The calibration loop on synthetic shaker data with several undeclared effects at once,
//! and with effects of the measurement chain on either sensor (docs/calibration.md,
//! "Several effects" and "Ambiguity"): every injected effect is found, in its channel, with
//! the error at least halved; where two explanations fit alike the run says `ambiguous` and
//! never names the wrong one with certainty.

mod calibration_support;

use calibration_support::run;
use seated_human::calibration::model::{Applied, Effect, SensorChannel};
use seated_human::calibration::{synth, Summary};
use std::f64::consts::PI;

fn on(effect: Effect, channel: Option<SensorChannel>, values: &[f64]) -> (Applied, Vec<f64>) {
    (Applied::new(effect, channel), values.to_vec())
}

/// The accepted effects as (class, channel) labels.
fn found(s: &Summary) -> Vec<String> {
    s.effects.iter().map(|e| e.channel.map_or(e.class.clone(), |c| format!("{}@{}", e.class, c.name()))).collect()
}

/// Every injected effect found (any order; the channel too for chain effects), nothing
/// else, each parameter within 10 % of its injected value (the 95 % intervals are printed),
/// and the error at least halved.
fn check_all_found(name: &str, seed: u64, injected: Vec<(Applied, Vec<f64>)>) {
    let s = run(name, seed, synth::Injected::Several(injected.clone()));
    let mut want: Vec<String> = injected.iter().map(|(a, _)| a.label()).collect();
    let mut got = found(&s);
    want.sort();
    got.sort();
    assert_eq!(got, want, "{}", s.reason);
    assert!(s.decision == "accepted" || s.decision == "ambiguous", "{}", s.reason);
    assert!(s.error_after <= 0.5 * s.error_before, "before {} after {}", s.error_before, s.error_after);
    assert_eq!(s.effect_class, s.effects[0].class);
    for e in &s.effects {
        let injected_values = &injected.iter().find(|(a, _)| a.effect.name() == e.class).unwrap().1;
        for (interval, truth) in e.intervals.iter().zip(injected_values) {
            eprintln!("  {} = {:.4} (injected {truth}), 95 %: {:?}–{:?}", interval.name, interval.value, interval.lower, interval.upper);
            assert!((interval.value - truth).abs() <= 0.1 * truth.abs(), "{} = {} against {truth} injected", interval.name, interval.value);
            assert!(!interval.null_in_interval, "{}", interval.name);
        }
    }
}

#[test]
fn cushion_with_mass_and_fixture_mass() {
    check_all_found("cushion-mass-fixture", 21, vec![on(Effect::SeatContactCompliance, None, &[1.2e5, 600.0, 3.0]), on(Effect::MeasurementMass, None, &[6.0])]);
}

#[test]
fn accelerometer_lowpass_and_amplitude_law() {
    check_all_found("acc-lowpass-softening", 22, vec![on(Effect::SensorFilter, Some(SensorChannel::Acceleration), &[15.0]), on(Effect::AmplitudeNonlinearity, None, &[150.0])]);
}

#[test]
fn force_delay_and_gain_error() {
    check_all_found("delay-gain", 23, vec![on(Effect::MeasurementDelay, Some(SensorChannel::Force), &[0.006]), on(Effect::MeasurementGain, Some(SensorChannel::Force), &[1.06])]);
}

#[test]
fn chain_effects_on_the_accelerometer() {
    for (seed, (effect, value)) in [(Effect::MeasurementDelay, 0.006), (Effect::MeasurementGain, 0.94)].into_iter().enumerate() {
        check_all_found(&format!("acc-{}", effect.name()), 30 + seed as u64, vec![on(effect, Some(SensorChannel::Acceleration), &[value])]);
    }
}

#[test]
fn force_gain_error() {
    check_all_found("force-gain", 33, vec![on(Effect::MeasurementGain, Some(SensorChannel::Force), &[1.05])]);
}

/// Phase of the 2nd-order Butterworth low-pass at `f` [Hz], cut-off `fc` [rad].
fn butterworth_phase(f: f64, fc: f64) -> f64 {
    let x = f / fc;
    -f64::atan2(2f64.sqrt() * x, 1.0 - x * x)
}

/// A delay alone and a low-pass alone with the same phase at 10 Hz: each is either
/// diagnosed right or reported `ambiguous` with the other as the alternative; never the
/// wrong one with certainty.
#[test]
fn delay_and_lowpass_of_equal_in_band_phase() {
    let fc = 40.0;
    let tau = -butterworth_phase(10.0, fc) / (2.0 * PI * 10.0);
    for (seed, (effect, value)) in [(Effect::MeasurementDelay, tau), (Effect::SensorFilter, fc)].into_iter().enumerate() {
        let s = run(&format!("equal-phase-{}", effect.name()), 40 + seed as u64, synth::Injected::Library(effect, vec![value]));
        let truth = Applied::new(effect, Some(SensorChannel::Force)).label();
        let got = found(&s);
        match s.decision.as_str() {
            "accepted" => assert_eq!(got.first(), Some(&truth), "{}", s.reason),
            "ambiguous" => {
                let a = &s.alternatives[0];
                assert!(a.chosen == truth || a.alternative == truth, "{}", s.reason);
                assert!(!a.tell_apart.is_empty());
            }
            other => panic!("{effect:?} (τ {tau:.5} s / f_c {fc} Hz): decision {other}: {}", s.reason),
        }
    }
}
