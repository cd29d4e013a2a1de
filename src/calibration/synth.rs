//! Virtual lab (`seated-human synth`): runs the model as a shaker test and writes a dataset.
//!
//! Per record: a seat acceleration (band-limited random 0.5–20 Hz, or a logarithmic sine
//! sweep) at a given rms; the body's response is the model's exact linear response,
//! computed per FFT bin as Y(f) = H(f)·X(f) of the periodic excitation (H from the model's
//! state space, with the optional injected effect); every channel passes the same 4-pole
//! Butterworth anti-alias filter (f_c = 0.4·f_s), then gets white sensor noise; the force
//! carries the static preload (weight on the plate). A nonlinear effect (the
//! amplitude-dependent pelvis tissue) is simulated in the time domain instead: the drive
//! interpolated to 8·f_s, two periods integrated with the tissue law, the second kept, then
//! the same anti-alias filter and decimation to f_s.

use super::model::{self, Applied, Effect, Measured, MeasurementChain};
use super::CalibrationError;
use nalgebra::Complex;
use rustfft::FftPlanner;
use std::f64::consts::PI;
use std::path::Path;

type C64 = Complex<f64>;

/// Small deterministic generator (SplitMix64) with Box–Muller normals.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed ^ 0x9E37_79B9_7F4A_7C15)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
    }
}

/// An effect injected into the synthetic data, outside the library included.
#[derive(Debug, Clone, PartialEq)]
pub enum Injected {
    None,
    /// A library effect with its parameter values (as in `Applied::params`), a chain
    /// effect on the force channel.
    Library(Effect, Vec<f64>),
    /// Several library effects at once, each on its channel, with their parameter values.
    Several(Vec<(Applied, Vec<f64>)>),
    /// An unmodelled resonance/anti-resonance pair in the force path (a notch at f Hz,
    /// depth ratio ζ_zero/ζ_pole).
    Notch { frequency_hz: f64, zeta_zero: f64, zeta_pole: f64 },
}

#[derive(Debug, Clone)]
pub struct SynthConfig {
    pub seed: u64,
    pub mass_kg: f64,
    pub height_m: f64,
    pub posture: String,
    /// Base parameter values (model::base_params order).
    pub base_values: Vec<f64>,
    pub injected: Injected,
    /// Seat rms accelerations [m/s²], one random record each (plus one sweep at the first).
    pub levels: Vec<f64>,
    pub sweep: bool,
    pub duration_s: f64,
    pub sample_rate_hz: f64,
    /// Sensor noise rms as a fraction of each channel's dynamic rms.
    pub noise_fraction: f64,
    pub head_channel: bool,
}

impl SynthConfig {
    /// A subject drawn within anthropometric ranges (mass 55–100 kg, height 1.60–1.90 m,
    /// BMI-consistent) with base parameters varied within ±25 % (damping ±30 %).
    pub fn random(seed: u64, injected: Injected) -> Self {
        let mut rng = Rng::new(seed);
        let height_m = rng.range(1.60, 1.90);
        let mass_kg = (rng.range(20.0, 29.0) * height_m * height_m).clamp(50.0, 110.0);
        let base_values = vec![rng.range(0.75, 1.3), rng.range(0.75, 1.3), 0.26 * rng.range(0.7, 1.3), 0.15 * rng.range(0.7, 1.3)];
        SynthConfig {
            seed,
            mass_kg,
            height_m,
            posture: "standard".into(),
            base_values,
            injected,
            levels: vec![0.25, 0.5, 1.0, 2.0],
            sweep: true,
            duration_s: 64.0,
            sample_rate_hz: 128.0,
            noise_fraction: 0.03,
            head_channel: true,
        }
    }
}

impl Injected {
    /// The injected library effects with their values.
    pub fn effects(&self) -> Vec<(Applied, Vec<f64>)> {
        match self {
            Injected::Library(e, v) => vec![(Applied::body_or_force(*e), v.clone())],
            Injected::Several(list) => list.clone(),
            _ => Vec::new(),
        }
    }
}

fn butterworth4_lowpass(f: f64, fc: f64) -> C64 {
    // Two biquads with Q = 0.5412 and 1.3066.
    let s = C64::new(0.0, f / fc);
    let q1 = 1.0 / (s * s + s / 0.5412 + 1.0);
    let q2 = 1.0 / (s * s + s / 1.3066 + 1.0);
    q1 * q2
}

/// Generate the records and write `dataset.json` and CSV files into `dir`.
pub fn write_dataset(cfg: &SynthConfig, dir: &Path) -> Result<Vec<String>, CalibrationError> {
    std::fs::create_dir_all(dir).map_err(|e| CalibrationError::io(dir, e))?;
    let subject = model::subject_model(cfg.mass_kg, cfg.height_m, &cfg.posture, true)?;
    let n = (cfg.duration_s * cfg.sample_rate_hz).round() as usize;
    let fs = cfg.sample_rate_hz;
    let df = fs / n as f64;
    let bins = n / 2 + 1;
    let freqs: Vec<f64> = (0..bins).map(|k| k as f64 * df).collect();
    let active: Vec<usize> = (1..bins).filter(|&k| freqs[k] >= 0.3 && freqs[k] <= 25.0).collect();
    let active_f: Vec<f64> = active.iter().map(|&k| freqs[k]).collect();
    let injected = cfg.injected.effects();
    let effects: Vec<Applied> = injected.iter().map(|(a, _)| *a).collect();
    let all: Vec<f64> = cfg.base_values.iter().copied().chain(injected.iter().flat_map(|(_, v)| v.iter().copied())).collect();
    if all.len() != model::all_params(&effects).len() {
        return Err(CalibrationError::EffectValues { expected: model::all_params(&effects).len() - cfg.base_values.len(), given: all.len() - cfg.base_values.len() });
    }
    // The body (with the body effects) first; the measurement chain acts on the signals.
    let body: Vec<Applied> = effects.iter().copied().filter(|a| !a.effect.is_measurement()).collect();
    let body_values: Vec<f64> = cfg.base_values.iter().copied().chain(injected.iter().filter(|(a, _)| !a.effect.is_measurement()).flat_map(|(_, v)| v.iter().copied())).collect();
    let chain = MeasurementChain::new(&effects, &all);
    let time_domain = body.iter().any(|a| a.effect.is_time_domain());
    // Record list: random at each level, a sweep at the first level.
    let mut kinds: Vec<(f64, bool)> = cfg.levels.iter().map(|l| (*l, false)).collect();
    if cfg.sweep {
        kinds.push((cfg.levels[0], true));
    }
    let dummy: Vec<Measured> = kinds.iter().map(|(l, _)| Measured { name: String::new(), excitation_rms: Some(*l), time_series: None, frequencies_hz: active_f.clone(), channels: vec![], estimator_bias: vec![] }).collect();
    let pred = model::predict(&subject, &body, &body_values, &dummy).ok_or_else(|| CalibrationError::Model("model evaluation failed".into()))?;
    let static_body = crate::models::seated_human::SeatedHuman::new(&model::core_parameters(&subject, &body, &body_values))
        .ok()
        .and_then(|m| m.static_output("seat_Fz"))
        .unwrap_or(0.0);
    let static_seat = (static_body + chain.fixture_mass_kg * crate::mechanics::multibody::GRAVITY_M_PER_S2) * chain.force_gain();
    let mut rng = Rng::new(cfg.seed.wrapping_mul(7919).wrapping_add(17));
    let mut planner = FftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(n);
    let inv = planner.plan_fft_inverse(n);
    let mut entries = Vec::new();
    let mut files = Vec::new();
    for (r, ((level, sweep), p)) in kinds.iter().zip(&pred).enumerate() {
        // Excitation spectrum.
        let mut x: Vec<C64> = if *sweep {
            let (f0, f1, t) = (0.5f64, 20.0f64, cfg.duration_s);
            let k = (f1 / f0).ln();
            (0..n).map(|i| {
                let ti = i as f64 / fs;
                let taper = (ti / 1.0).min(1.0).min((t - ti) / 1.0).max(0.0);
                C64::new(taper * (2.0 * PI * f0 * t / k * ((ti / t * k).exp() - 1.0)).sin(), 0.0)
            }).collect()
        } else {
            (0..n).map(|_| C64::new(rng.normal(), 0.0)).collect()
        };
        fwd.process(&mut x);
        for k in 0..n {
            let f = freqs[k.min(n - k)];
            if !(0.5..=20.0).contains(&f) && !*sweep {
                x[k] = C64::new(0.0, 0.0);
            }
        }
        if time_domain {
            let mut series = time_domain_record(&subject, &body, &body_values, &x, &active, *level, fs)?;
            apply_chain(&mut series, fs, &chain, None);
            write_record(cfg, dir, r, *level, *sweep, series, static_seat, &mut rng, &mut entries, &mut files)?;
            continue;
        }
        let mut outputs = vec![vec![C64::new(0.0, 0.0); n]; 3];
        for (j, &k) in active.iter().enumerate() {
            let f = freqs[k];
            let mut am = p[j].apparent_mass;
            if let Injected::Notch { frequency_hz, zeta_zero, zeta_pole } = cfg.injected {
                let s = C64::new(0.0, f / frequency_hz);
                am *= (s * s + s * 2.0 * zeta_zero + 1.0) / (s * s + s * 2.0 * zeta_pole + 1.0);
            }
            let aa = butterworth4_lowpass(f, 0.4 * fs);
            for (c, h) in [(0, C64::new(1.0, 0.0)), (1, am), (2, p[j].sth)] {
                outputs[c][k] = x[k] * h * aa;
                outputs[c][n - k] = outputs[c][k].conj();
            }
        }
        let mut series = Vec::new();
        for mut o in outputs {
            inv.process(&mut o);
            series.push(o.iter().map(|v| v.re / n as f64).collect::<Vec<f64>>());
        }
        apply_chain(&mut series, fs, &chain, Some(*level));
        write_record(cfg, dir, r, *level, *sweep, series, static_seat, &mut rng, &mut entries, &mut files)?;
    }
    let ds = serde_json::json!({
        "subject": {"mass_kg": cfg.mass_kg, "height_m": cfg.height_m, "posture": cfg.posture, "feet_on_seat": true},
        "records": entries,
    });
    std::fs::write(dir.join("dataset.json"), serde_json::to_string_pretty(&ds).unwrap()).map_err(|e| CalibrationError::io(&dir.join("dataset.json"), e))?;
    Ok(files)
}

/// Gaussian random acceleration band-limited to `band_hz` (white noise from `rng`, the FFT
/// bins outside the band zeroed), `n` samples at `sample_rate_hz`, scaled to r.m.s. `rms_value`.
pub fn band_limited_noise(n: usize, sample_rate_hz: f64, band_hz: (f64, f64), rms_value: f64, rng: &mut Rng) -> Vec<f64> {
    let mut x: Vec<C64> = (0..n).map(|_| C64::new(rng.normal(), 0.0)).collect();
    let mut planner = FftPlanner::<f64>::new();
    planner.plan_fft_forward(n).process(&mut x);
    for k in 0..n {
        let f = k.min(n - k) as f64 * sample_rate_hz / n as f64;
        if !(band_hz.0..=band_hz.1).contains(&f) {
            x[k] = C64::new(0.0, 0.0);
        }
    }
    planner.plan_fft_inverse(n).process(&mut x);
    let v: Vec<f64> = x.iter().map(|c| c.re).collect();
    let scale = rms_value / rms(&v);
    v.iter().map(|a| a * scale).collect()
}

/// Oversampling of the time-domain virtual lab: the drive is interpolated (FFT, band
/// limited) to 8·f_s so that the first-order hold of the integration is exact within 0.2 %
/// up to 20 Hz; the outputs are anti-alias filtered and decimated back to f_s.
const OVERSAMPLING: usize = 8;

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|a| a * a).sum::<f64>() / v.len() as f64).sqrt()
}

/// A record with a nonlinear effect: the model with the effect integrated in the time
/// domain, driven by the periodic seat acceleration of spectrum `x` (scaled so that the
/// anti-alias-filtered seat channel has rms `level`) over two periods, the second kept
/// (steady state); returns (seat_az, seat_Fz dynamic, head_az) at f_s, without noise.
fn time_domain_record(subject: &crate::models::seated_human::SeatedHumanParameters, effects: &[Applied], values: &[f64], x: &[C64], active: &[usize], level: f64, fs: f64) -> Result<Vec<Vec<f64>>, CalibrationError> {
    use crate::models::seated_human::{SeatedHuman, OUTPUTS, PELVIS_TISSUE_SUBSTEP_S};
    let n = x.len();
    let fine = n * OVERSAMPLING;
    let mut planner = FftPlanner::<f64>::new();
    let inv = planner.plan_fft_inverse(n);
    let inv_fine = planner.plan_fft_inverse(fine);
    let fwd_fine = planner.plan_fft_forward(fine);
    let zero = C64::new(0.0, 0.0);
    let df = fs / n as f64;
    let aa = |k: usize| butterworth4_lowpass(k as f64 * df, 0.4 * fs);
    // Scale: the measured (filtered) seat channel at `level`.
    let mut filtered = vec![zero; n];
    for &k in active {
        filtered[k] = x[k] * aa(k);
        filtered[n - k] = filtered[k].conj();
    }
    inv.process(&mut filtered);
    let seat: Vec<f64> = filtered.iter().map(|v| v.re / n as f64).collect();
    let scale = level / rms(&seat).max(1e-300);
    // The true drive, band limited to below f_s/2, at 8·f_s.
    let mut drive = vec![zero; fine];
    for k in 1..n / 2 {
        drive[k] = x[k] * scale;
        drive[fine - k] = drive[k].conj();
    }
    inv_fine.process(&mut drive);
    let one: Vec<f64> = drive.iter().map(|v| v.re / n as f64).collect();
    let two: Vec<f64> = one.iter().chain(one.iter()).copied().collect();
    let model = SeatedHuman::new(&model::core_parameters(subject, effects, values)).map_err(|e| CalibrationError::Model(e.to_string()))?;
    let outputs = [OUTPUTS.iter().position(|n| *n == "seat_Fz").unwrap(), OUTPUTS.iter().position(|n| *n == "head_az").unwrap()];
    let response = model.vertical_seat_response(&two, fs * OVERSAMPLING as f64, &outputs, PELVIS_TISSUE_SUBSTEP_S).map_err(|e| CalibrationError::Model(e.to_string()))?;
    let mut series = vec![seat.iter().map(|v| v * scale).collect::<Vec<f64>>()];
    for y in response {
        let mut spectrum: Vec<C64> = y[fine..].iter().map(|v| C64::new(*v, 0.0)).collect();
        fwd_fine.process(&mut spectrum);
        // Anti-alias filter and decimation to f_s (bins below f_s/2 only).
        let mut coarse = vec![zero; n];
        for k in 1..n / 2 {
            coarse[k] = spectrum[k] * aa(k) / OVERSAMPLING as f64;
            coarse[n - k] = coarse[k].conj();
        }
        inv.process(&mut coarse);
        series.push(coarse.iter().map(|v| v.re / n as f64).collect());
    }
    Ok(series)
}

/// The measurement chain on a record's true signals (seat_az, dynamic seat_Fz, head_az):
/// the fixture mass loads the plate with m·a, the load cell's chain acts on the force, the
/// seat accelerometer's on seat_az (the head accelerometer is another sensor); then all is
/// scaled so that the **measured** seat_az has r.m.s. `level` when given (linear records:
/// a nonlinear body's response does not scale, its drive was set to the level before).
fn apply_chain(series: &mut [Vec<f64>], fs: f64, chain: &MeasurementChain, level: Option<f64>) {
    let n = series[0].len();
    let mut planner = FftPlanner::<f64>::new();
    let (fwd, inv) = (planner.plan_fft_forward(n), planner.plan_fft_inverse(n));
    let spectrum = |v: &[f64]| -> Vec<C64> {
        let mut x: Vec<C64> = v.iter().map(|a| C64::new(*a, 0.0)).collect();
        fwd.process(&mut x);
        x
    };
    let (a, f) = (spectrum(&series[0]), spectrum(&series[1]));
    let (mut a_meas, mut f_meas) = (vec![C64::default(); n], vec![C64::default(); n]);
    for k in 1..n.div_ceil(2) {
        let freq = k as f64 * fs / n as f64;
        a_meas[k] = a[k] * chain.acceleration_factor(freq);
        f_meas[k] = (f[k] + a[k] * chain.fixture_mass_kg) * chain.force_factor(freq);
        a_meas[n - k] = a_meas[k].conj();
        f_meas[n - k] = f_meas[k].conj();
    }
    for (target, mut x) in [(0, a_meas), (1, f_meas)] {
        inv.process(&mut x);
        series[target] = x.iter().map(|v| v.re / n as f64).collect();
    }
    if let Some(level) = level {
        let scale = level / rms(&series[0]).max(1e-300);
        series.iter_mut().flat_map(|s| s.iter_mut()).for_each(|v| *v *= scale);
    }
}

/// Add sensor noise to a record's channels and write its CSV and its dataset entry.
#[allow(clippy::too_many_arguments)]
fn write_record(cfg: &SynthConfig, dir: &Path, r: usize, level: f64, sweep: bool, mut series: Vec<Vec<f64>>, static_seat: f64, rng: &mut Rng, entries: &mut Vec<serde_json::Value>, files: &mut Vec<String>) -> Result<(), CalibrationError> {
    let n = series[0].len();
    let fs = cfg.sample_rate_hz;
    for s in &mut series {
        let sigma = cfg.noise_fraction * rms(s);
        for v in s.iter_mut() {
            *v += sigma * rng.normal();
        }
    }
    let name = format!("record_{r:02}_{}_{:.3}.csv", if sweep { "sweep" } else { "random" }, level);
    let mut text = String::from(if cfg.head_channel { "time,seat_az,seat_Fz,head_az\n" } else { "time,seat_az,seat_Fz\n" });
    for i in 0..n {
        text += &format!("{:.6},{:.6},{:.5}", i as f64 / fs, series[0][i], series[1][i] + static_seat);
        if cfg.head_channel {
            text += &format!(",{:.6}", series[2][i]);
        }
        text.push('\n');
    }
    std::fs::write(dir.join(&name), text).map_err(|e| CalibrationError::io(&dir.join(&name), e))?;
    entries.push(serde_json::json!({"file": name, "kind": "time_series", "excitation_rms": level, "labels": {"excitation": if sweep {"sine sweep 0.5-20 Hz"} else {"random 0.5-20 Hz"}}}));
    files.push(name);
    Ok(())
}
