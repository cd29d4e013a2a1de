//! The amplitude-dependent pelvis–seat tissue (Extensions::pelvis_tissue_softening_per_m):
//! small-amplitude limit = the linear model, statics unchanged, sub-step convergence, and
//! the physics it is for — a softening tissue lowers the seat apparent-mass resonance as
//! the vibration magnitude rises (hardening raises it), measured with the H1 estimator on
//! time responses.

use seated_human::calibration::synth::{self, Rng};
use seated_human::calibration::welch;
use seated_human::models::seated_human::{SeatedHuman, SeatedHumanParameters, OUTPUTS, PELVIS_TISSUE_SUBSTEP_S};

const FS: f64 = 128.0;

fn model(beta: f64) -> SeatedHuman {
    let mut p = SeatedHumanParameters::default();
    p.extensions.pelvis_tissue_softening_per_m = beta;
    SeatedHuman::new(&p).unwrap()
}

/// Band-limited random seat acceleration (0.5–20 Hz, FFT-shaped) at [`FS`], scaled to `rms`.
fn drive(seed: u64, seconds: f64, rms: f64) -> Vec<f64> {
    drive_sampled(FS, seed, seconds, rms)
}

fn drive_sampled(fs: f64, seed: u64, seconds: f64, rms: f64) -> Vec<f64> {
    synth::band_limited_noise((seconds * fs) as usize, fs, (0.5, 20.0), rms, &mut Rng::new(seed))
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|a| a * a).sum::<f64>() / v.len() as f64).sqrt()
}

fn seat_fz() -> usize {
    OUTPUTS.iter().position(|n| *n == "seat_Fz").unwrap()
}

/// Peak frequency of |H1| of seat_Fz over seat_az in 2–10 Hz (parabolic refinement).
fn apparent_mass_peak_hz(m: &SeatedHuman, x: &[f64]) -> f64 {
    let y = m.vertical_seat_response(x, FS, &[seat_fz()], PELVIS_TISSUE_SUBSTEP_S).unwrap().remove(0);
    let est = welch::h1(x, &y, FS, 1024).unwrap();
    let band: Vec<usize> = (0..est.frequencies_hz.len()).filter(|&k| (2.0..=10.0).contains(&est.frequencies_hz[k])).collect();
    // Smooth over 5 bins (0.6 Hz) before locating the peak.
    let mag = |k: usize| (k - 2..=k + 2).map(|j| est.h[j].norm()).sum::<f64>() / 5.0;
    let k = *band.iter().max_by(|&&a, &&b| mag(a).total_cmp(&mag(b))).unwrap();
    let (a, b, c) = (mag(k - 1), mag(k), mag(k + 1));
    let df = est.frequencies_hz[1] - est.frequencies_hz[0];
    est.frequencies_hz[k] + 0.5 * df * (a - c) / (a - 2.0 * b + c)
}

#[test]
fn small_amplitude_is_the_linear_model_and_statics_are_unchanged() {
    let linear = model(0.0);
    let soft = model(400.0);
    assert!(linear.pelvis_tissue.feedback(1e-3).is_none(), "β = 0 is the linear model, stepped exactly");
    for (i, name) in OUTPUTS.iter().enumerate() {
        assert_eq!(linear.linear.state_space.output_offset[i], soft.linear.state_space.output_offset[i], "{name}: statics unchanged");
    }
    // At rest the law carries no force: the state stays exactly at the static equilibrium.
    let y = soft.vertical_seat_response(&vec![0.0; 512], FS, &[seat_fz()], 1e-3).unwrap();
    assert!(y[0].iter().all(|v| *v == 0.0));

    let outputs: Vec<usize> = (0..OUTPUTS.len()).collect();
    let x_small = drive(3, 16.0, 0.01);
    let x_large = drive(3, 16.0, 1.5);
    let relative = |a: &[Vec<f64>], b: &[Vec<f64>]| {
        a.iter().zip(b).map(|(p, q)| rms(&p.iter().zip(q).map(|(u, v)| u - v).collect::<Vec<_>>()) / rms(q)).fold(0.0, f64::max)
    };
    let lin_small = linear.vertical_seat_response(&x_small, FS, &outputs, 1e-3).unwrap();
    let soft_small = soft.vertical_seat_response(&x_small, FS, &outputs, 1e-3).unwrap();
    let lin_large = linear.vertical_seat_response(&x_large, FS, &outputs, 1e-3).unwrap();
    let soft_large = soft.vertical_seat_response(&x_large, FS, &outputs, 1e-3).unwrap();
    let d_small = relative(&soft_small, &lin_small);
    let d_large = relative(&soft_large, &lin_large);
    // The deviation grows with amplitude (first order in it for this law).
    eprintln!("largest relative rms difference to the linear model: {d_small:.2e} at 0.01 m/s², {d_large:.3} at 1.5 m/s²");
    assert!(d_small < 1e-2, "{d_small}");
    assert!(d_large > 0.05, "{d_large}");
    assert!(d_large / d_small > 50.0, "the deviation scales with the amplitude (×150 here)");
}

#[test]
fn substep_convergence() {
    let soft = model(400.0);
    let x = drive(4, 16.0, 2.0);
    let fz = seat_fz();
    let run = |h: f64| soft.vertical_seat_response(&x, FS, &[fz], h).unwrap().remove(0);
    let (coarse, mid, fine) = (run(4e-3), run(1e-3), run(2.5e-4));
    let err = |a: &[f64]| rms(&a.iter().zip(&fine).map(|(u, v)| u - v).collect::<Vec<_>>()) / rms(&fine);
    let (e_coarse, e_mid) = (err(&coarse), err(&mid));
    eprintln!("seat_Fz relative rms error vs 0.25 ms sub-steps: 4 ms {e_coarse:.2e}, 1 ms {e_mid:.2e}");
    assert!(e_mid < 1e-4, "{e_mid}");
    assert!(e_coarse / e_mid > 8.0, "second order: {e_coarse} {e_mid}");
}

#[test]
fn softening_lowers_and_hardening_raises_the_resonance_with_level() {
    let x_low = drive(5, 64.0, 0.25);
    let x_high = drive(5, 64.0, 2.0);
    let linear = model(0.0);
    let f_linear = apparent_mass_peak_hz(&linear, &x_high);
    // Pelvis deflection at 1 m/s²: the scale of the law.
    let e = linear.pelvis_tissue_deflection_m(&drive(5, 32.0, 1.0), FS, PELVIS_TISSUE_SUBSTEP_S).unwrap();
    eprintln!("pelvis-seat axial deflection rms at 1 m/s² (0.5–20 Hz random): {:.3} mm", rms(&e) * 1e3);
    // β = 150 1/m: about the softening reported for seated people (the resonance falls by
    // about 1 Hz over a tenfold rise of magnitude; tests/data/README.md).
    let soft = model(150.0);
    let hard = model(-150.0);
    let (s_low, s_high) = (apparent_mass_peak_hz(&soft, &x_low), apparent_mass_peak_hz(&soft, &x_high));
    let (h_low, h_high) = (apparent_mass_peak_hz(&hard, &x_low), apparent_mass_peak_hz(&hard, &x_high));
    eprintln!("apparent-mass peak: linear {f_linear:.3} Hz; softening 0.25 → 2 m/s²: {s_low:.3} → {s_high:.3} Hz; hardening {h_low:.3} → {h_high:.3} Hz");
    assert!((s_low - f_linear).abs() < 0.03 * f_linear, "small level ≈ linear: {s_low} vs {f_linear}");
    assert!(s_high < 0.95 * s_low, "softening: {s_low} → {s_high}");
    assert!(h_high > 1.03 * h_low, "hardening: {h_low} → {h_high}");
}


/// The calibration's time-domain prediction does not depend on the sampling of the record:
/// a 1024 Hz record decimated to 128 Hz for the simulations (TimeSeriesDrive::new) gives
/// the same FRF change by the tissue law as the record simulated at 1024 Hz.
#[test]
fn time_domain_prediction_is_independent_of_the_sampling_rate() {
    use seated_human::calibration::model::{tissue_law_change, TimeSeriesDrive};
    use rustfft::num_complex::Complex;
    let fs = 1024.0;
    let drive = drive_sampled(fs, 21, 32.0, 1.5);
    // Segments of 8 s (0.125 Hz bins); bands of 1 Hz from 1 to 20 Hz.
    let nperseg = 8192;
    let bands: Vec<Vec<usize>> = (1..20).map(|b| (8 * b..8 * b + 8).collect()).collect();
    let bins = vec![("apparent_mass".to_string(), bands.clone()), ("sth".to_string(), bands)];
    let full = TimeSeriesDrive { record_period_s: 1.0 / fs, timing: seated_human::calibration::model::DriveTiming::Continuous, sample_rate_hz: fs, seat_az: drive.clone(), nperseg, band_bins: bins.clone() };
    let decimated = TimeSeriesDrive::new(&drive, fs, nperseg, bins, 20.0);
    assert_eq!(decimated.sample_rate_hz, 128.0);
    assert_eq!(decimated.nperseg, 1024);
    let mut p = SeatedHumanParameters::default();
    p.extensions.pelvis_tissue_softening_per_m = 150.0;
    let a = tissue_law_change(&p, &full).unwrap();
    let b = tissue_law_change(&p, &decimated).unwrap();
    let norm = |v: &[(Complex<f64>, Complex<f64>)]| v.iter().map(|(m, _)| m.norm_sqr()).sum::<f64>().sqrt();
    let difference: Vec<_> = a.iter().zip(&b).map(|(p, q)| (p.0 - q.0, p.1 - q.1)).collect();
    let relative = norm(&difference) / norm(&a);
    let apparent_mass = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap().linear.total_mass_kg;
    eprintln!("apparent-mass change by the law: {:.2} kg rms over the bands (body {apparent_mass:.1} kg); 128 Hz vs 1024 Hz simulation differ by {relative:.2e} of it", norm(&a) / (a.len() as f64).sqrt());
    assert!(norm(&a) / (a.len() as f64).sqrt() > 1.0, "the law changes the apparent mass noticeably at 1.5 m/s²");
    assert!(relative < 0.03, "{relative}");
}
