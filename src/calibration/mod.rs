//! `seated-human calibrate`: fit the model to measured data, analyse the residual, try the
//! effect library, select by BIC and report (docs/calibration.md).
//!
//! Metric. For each channel c (apparent mass seat_Fz/seat_az; seat-to-head
//! transmissibility head_az/seat_az when measured), e_c² = Σ|H_model − H_meas|² / Σ|H_meas|²
//! over all records and valid frequency points; the error is e = √(mean_c e_c²): the
//! normalised RMS of the complex FRF error. The fits minimise exactly e².

pub mod data;
pub mod lm;
pub mod model;
pub mod report;
pub mod synth;
pub mod welch;

use model::{Channel, Effect, Measured, ParamSpec, Prediction};
use nalgebra::Complex;
use serde::Serialize;

type C64 = Complex<f64>;

/// Options of a calibration run.
#[derive(Debug, Clone)]
pub struct Options {
    pub f_min_hz: f64,
    pub f_max_hz: f64,
    /// Frequency bins with a lower coherence γ² are rejected.
    pub min_coherence: f64,
    /// Log-spaced analysis bands per decade.
    pub bands_per_decade: usize,
    pub max_iterations: usize,
    /// Effects of the library tried on top of the base fit (all by default).
    pub effects: Vec<Effect>,
}

impl Default for Options {
    fn default() -> Self {
        Options { f_min_hz: 0.5, f_max_hz: 20.0, min_coherence: 0.8, bands_per_decade: 20, max_iterations: 40, effects: Effect::LIBRARY.to_vec() }
    }
}

/// Welch segment length [samples] of a time-series record of `samples`: a quarter of the
/// record (7 averages with 50 % overlap; 16 s and 0.0625 Hz bins for a 64 s record, so
/// that the 12 % wide bands hold a bin down to 0.5 Hz), at most 32 s (longer records
/// average more), rounded down to a multiple of 64 so that the simulations' decimation
/// keeps the bins.
/// The Hann window's bandwidth 1.5/T would have to stay below a quarter of a mode's
/// half-power bandwidth 2ζf to keep the leakage bias at its peak below 2 %, i.e.
/// T ≥ 3/(ζf): 47 s for the 0.64 Hz, ζ = 0.10 bending mode and 63 s for the 0.95 Hz,
/// ζ = 0.05 arm mode of the relaxed posture. No record of a few minutes meets that with
/// averages to spare, so the model is compared as the estimator sees it
/// ([`model::estimator_view`]) instead of assuming the estimate unbiased.
pub fn segment_length(samples: usize, sample_rate_hz: f64) -> usize {
    let longest = (32.0 * sample_rate_hz) as usize;
    ((samples / 4).min(longest) / 64 * 64).max(64).min(samples)
}

/// Reduce a dataset to FRFs on log-spaced bands over the valid band.
pub fn prepare(ds: &data::Dataset, o: &Options) -> Result<(Vec<Measured>, Vec<String>), String> {
    let mut out = Vec::new();
    let mut notes = ds.notes.clone();
    let edges: Vec<f64> = {
        let decades = (o.f_max_hz / o.f_min_hz).log10();
        let n = (decades * o.bands_per_decade as f64).ceil() as usize;
        (0..=n).map(|i| o.f_min_hz * (o.f_max_hz / o.f_min_hz).powf(i as f64 / n as f64)).collect()
    };
    for r in &ds.records {
        let t = &r.table;
        match r.kind {
            data::RecordKind::TimeSeries => {
                let time = t.column("time").unwrap();
                let fs = 1.0 / (time[1] - time[0]);
                let x = t.column("seat_az").unwrap();
                let mean = x.iter().sum::<f64>() / x.len() as f64;
                let rms = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64).sqrt();
                let nperseg = segment_length(x.len(), fs);
                let f_top = o.f_max_hz.min(0.4 * fs);
                let mut channels = Vec::new();
                let mut band_bins = Vec::new();
                let mut freqs_common: Option<Vec<f64>> = None;
                for (name, col) in [("apparent_mass", "seat_Fz"), ("sth", "head_az")] {
                    let Some(y) = t.column(col) else { continue };
                    let est = welch::h1(x, y, fs, nperseg).map_err(|e| format!("{}: {e}", t.source))?;
                    let mut f_b = Vec::new();
                    let mut h_b = Vec::new();
                    let mut g_b = Vec::new();
                    let mut v_b = Vec::new();
                    let mut bins_b: Vec<Vec<usize>> = Vec::new();
                    let mut rejected = 0;
                    for w in edges.windows(2) {
                        if w[0] > f_top {
                            break;
                        }
                        let bins: Vec<usize> = (0..est.frequencies_hz.len()).filter(|&k| est.frequencies_hz[k] >= w[0] && est.frequencies_hz[k] < w[1]).collect();
                        if bins.is_empty() {
                            continue;
                        }
                        let good: Vec<usize> = bins.iter().copied().filter(|&k| est.coherence[k] >= o.min_coherence).collect();
                        if good.len() * 2 < bins.len() || good.is_empty() {
                            rejected += 1;
                            f_b.push(f64::NAN);
                            h_b.push(C64::new(0.0, 0.0));
                            g_b.push(0.0);
                            v_b.push(0.0);
                            bins_b.push(Vec::new());
                            continue;
                        }
                        let m = good.len() as f64;
                        f_b.push(good.iter().map(|&k| est.frequencies_hz[k]).sum::<f64>() / m);
                        let h = good.iter().map(|&k| est.h[k]).sum::<C64>() / m;
                        h_b.push(h);
                        g_b.push(good.iter().map(|&k| est.coherence[k]).sum::<f64>() / m);
                        // Hann, 50 % overlap: adjacent bins correlate; ~m/1.5 independent bins.
                        let var = good.iter().map(|&k| welch::relative_variance(est.coherence[k], est.segments) * est.h[k].norm_sqr()).sum::<f64>() / (m * m) * 1.5;
                        v_b.push(var);
                        bins_b.push(good);
                    }
                    if rejected > 0 {
                        notes.push(format!("{} {name}: {rejected} band(s) rejected for coherence below {}", r.name, o.min_coherence));
                    }
                    freqs_common = Some(match freqs_common {
                        None => f_b.clone(),
                        Some(prev) => prev.iter().zip(&f_b).map(|(a, b)| if a.is_nan() || b.is_nan() { f64::NAN } else { *a }).collect(),
                    });
                    channels.push((name, h_b, g_b, v_b));
                    band_bins.push((name.to_string(), bins_b));
                }
                let freqs = freqs_common.ok_or_else(|| format!("{}: no output channel", t.source))?;
                let keep: Vec<usize> = (0..freqs.len()).filter(|&i| freqs[i].is_finite()).collect();
                if keep.len() < 5 {
                    return Err(format!("{}: only {} frequency bands with coherence ≥ {} in {}–{} Hz", t.source, keep.len(), o.min_coherence, o.f_min_hz, f_top));
                }
                let band_bins = band_bins.into_iter().map(|(name, bins)| (name, keep.iter().map(|&i| bins[i].clone()).collect())).collect();
                let time_series = model::TimeSeriesDrive::new(x, fs, nperseg, band_bins, f_top);
                out.push(Measured {
                    name: r.name.clone(),
                    excitation_rms: Some(r.excitation_rms.unwrap_or(rms)),
                    time_series: Some(time_series),
                    frequencies_hz: keep.iter().map(|&i| freqs[i]).collect(),
                    channels: channels
                        .into_iter()
                        .map(|(name, h, g, v)| Channel {
                            name: name.into(),
                            h: keep.iter().map(|&i| h[i]).collect(),
                            coherence: Some(keep.iter().map(|&i| g[i]).collect()),
                            variance: Some(keep.iter().map(|&i| v[i]).collect()),
                        })
                        .collect(),
                    estimator_bias: Vec::new(),
                });
            }
            data::RecordKind::Frf => {
                let f = t.column("frequency_hz").unwrap();
                let keep: Vec<usize> = (0..f.len()).filter(|&i| f[i] >= o.f_min_hz * 0.999 && f[i] <= o.f_max_hz * 1.001).collect();
                if keep.len() < 5 {
                    return Err(format!("{}: only {} frequencies in {}–{} Hz", t.source, keep.len(), o.f_min_hz, o.f_max_hz));
                }
                let mut channels = Vec::new();
                for name in data::FRF_CHANNELS {
                    let (Some(m), Some(ph)) = (data::modulus_column(t, name), data::phase_column(t, name)) else { continue };
                    channels.push(Channel {
                        name: name.into(),
                        h: keep.iter().map(|&i| C64::from_polar(m[i], ph[i].to_radians())).collect(),
                        coherence: None,
                        variance: None,
                    });
                }
                out.push(Measured { name: r.name.clone(), excitation_rms: r.excitation_rms, time_series: None, frequencies_hz: keep.iter().map(|&i| f[i]).collect(), channels, estimator_bias: Vec::new() });
            }
        }
    }
    Ok((out, notes))
}

/// Normalisation per channel: √(n_channels · Σ|H|²).
fn channel_norms(records: &[Measured]) -> Vec<(String, f64)> {
    let mut names: Vec<String> = Vec::new();
    for r in records {
        for c in &r.channels {
            if !names.contains(&c.name) {
                names.push(c.name.clone());
            }
        }
    }
    let nc = names.len() as f64;
    names
        .iter()
        .map(|n| {
            let s: f64 = records.iter().flat_map(|r| r.channels.iter().filter(|c| &c.name == n)).flat_map(|c| c.h.iter().map(|h| h.norm_sqr())).sum();
            (n.clone(), (nc * s).sqrt())
        })
        .collect()
}

/// The predicted value of a channel.
pub fn pick(pred: &Prediction, channel: &str) -> C64 {
    match channel {
        "sth" => pred.1,
        "spine_transfer" => pred.2,
        _ => pred.0,
    }
}

/// Residual vector (real, imaginary parts) of the normalised complex errors.
fn residual_vector(records: &[Measured], pred: &[Vec<Prediction>], norms: &[(String, f64)]) -> Vec<f64> {
    let mut r = Vec::new();
    for (rec, p) in records.iter().zip(pred) {
        for c in &rec.channels {
            let norm = norms.iter().find(|(n, _)| *n == c.name).unwrap().1;
            for (i, h) in c.h.iter().enumerate() {
                let e = (pick(&p[i], &c.name) - h) / norm;
                r.push(e.re);
                r.push(e.im);
            }
        }
    }
    r
}

/// One fitted candidate.
#[derive(Debug, Clone, Serialize)]
pub struct Candidate {
    pub name: String,
    pub error: f64,
    pub bic: f64,
    pub delta_bic_vs_base: f64,
    pub parameters: serde_json::Map<String, serde_json::Value>,
    /// Wall time of this candidate's fit [s] (the candidates are fitted side by side, so on
    /// fewer cores than candidates this includes waiting for a core).
    pub runtime_s: f64,
    #[serde(skip)]
    pub effect: Effect,
    #[serde(skip)]
    pub values: Vec<f64>,
    #[serde(skip)]
    pub predictions: Vec<Vec<Prediction>>,
}

/// Change of the estimator bias (normalised like the metric) below which a fit is not
/// refined with the bias at its optimum.
const BIAS_CHANGE_TOLERANCE: f64 = 2.0e-3;

/// Fit the base model with `effect` to the records: the model is compared as each record's
/// estimator sees it ([`model::with_estimator_bias`]), with the bias of the start values
/// first, then (when the optimum moved it by more than [`BIAS_CHANGE_TOLERANCE`]) refined
/// from the optimum with the bias there. `start` gives the base values (and optionally the
/// effect's) to start from.
fn fit(subject: &crate::model::seated_human::SeatedHumanParameters, effect: Effect, records: &[Measured], start: Option<&[f64]>, o: &Options) -> Option<Candidate> {
    let started = std::time::Instant::now();
    let mut values: Vec<f64> = model::base_params().iter().chain(effect.params().iter()).map(|s| s.start).collect();
    for (v, s) in values.iter_mut().zip(start.unwrap_or(&[])) {
        *v = *s;
    }
    let biased = model::with_estimator_bias(subject, effect, &values, records)?;
    let first = fit_once(subject, effect, &biased, start, o, false)?;
    let rebiased = model::with_estimator_bias(subject, effect, &first.values, records)?;
    let norms = channel_norms(records);
    let norm = |name: &str| norms.iter().find(|(n, _)| n == name).map_or(f64::INFINITY, |(_, v)| *v);
    let (am, sth) = (norm("apparent_mass"), norm("sth"));
    let change: f64 = biased
        .iter()
        .zip(&rebiased)
        .flat_map(|(a, b)| a.estimator_bias.iter().zip(&b.estimator_bias).map(|(p, q)| ((p.0 - q.0) / am).norm_sqr() + ((p.1 - q.1) / sth).norm_sqr()))
        .sum();
    let mut best = if change.sqrt() > BIAS_CHANGE_TOLERANCE { fit_once(subject, effect, &rebiased, Some(&first.values), o, true)? } else { first };
    best.runtime_s = started.elapsed().as_secs_f64();
    Some(best)
}

/// One fit with the records' estimator bias fixed. `refine`: a single start at `start`
/// (all values) with at most 10 iterations.
fn fit_once(subject: &crate::model::seated_human::SeatedHumanParameters, effect: Effect, records: &[Measured], start_base: Option<&[f64]>, o: &Options, refine: bool) -> Option<Candidate> {
    let started = std::time::Instant::now();
    let mut specs: Vec<ParamSpec> = model::base_params();
    specs.extend(effect.params());
    let norms = channel_norms(records);
    let to_values = |u: &[f64]| -> Vec<f64> { specs.iter().zip(u).map(|(s, u)| s.from_unit(*u)).collect() };
    let mut u0: Vec<f64> = specs.iter().map(|s| s.to_unit(s.start)).collect();
    if let Some(b) = start_base {
        for (i, v) in b.iter().enumerate() {
            u0[i] = specs[i].to_unit(*v);
        }
    }
    let mut res = |u: &[f64]| -> Option<Vec<f64>> {
        let v = to_values(u);
        let pred = model::predict(subject, effect, &v, records)?;
        Some(residual_vector(records, &pred, &norms))
    };
    // Effect parameters: try starts across their range (a 3-point grid per parameter, in
    // unit coordinates), keep the best.
    let n_base = model::base_params().len();
    let mut starts = vec![u0.clone()];
    let n_effect = specs.len() - n_base;
    let mut max_iterations = o.max_iterations;
    // Parameters the LM moves (all, except for the time-domain effects: see below).
    let mut free: Vec<usize> = (0..specs.len()).collect();
    if refine {
        max_iterations = max_iterations.min(10);
        if effect.is_time_domain() {
            free = vec![0, 2, n_base];
        }
    } else if effect.is_time_domain() {
        // Each evaluation simulates every record twice: pick one start from a grid of the
        // softening β, the pelvis–seat stiffness scale raised so that the secant stiffness at
        // the records' typical deflection ē stays that of the base fit (k₀/(1 + 0.8 β ē),
        // 0.8 = E|e|/σ of a Gaussian), and refine from there with fewer iterations, moving
        // what the law trades against: β, the pelvis–seat stiffness scale and the damping of
        // the first vertical mode (an equivalent-linear fit across levels broadens it); the
        // disc stiffness and the second mode's damping stay at the base fit.
        let subject_fit = model::core_parameters(subject, Effect::None, &to_values(&u0));
        let deflections: Vec<f64> = records.iter().filter_map(|r| r.time_series.as_ref()).filter_map(|d| model::pelvis_deflection_rms_m(&subject_fit, d)).collect();
        if deflections.is_empty() {
            return None;
        }
        let typical = (deflections.iter().map(|e| e.max(1e-9).ln()).sum::<f64>() / deflections.len() as f64).exp();
        let cost = |u: &[f64], res: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>| res(u).map(|r| r.iter().map(|v| v * v).sum::<f64>());
        let mut best = (cost(&u0, &mut res).unwrap_or(f64::INFINITY), u0.clone());
        for beta in [-150.0, 30.0, 100.0, 300.0, 1000.0] {
            let mut u = u0.clone();
            let secant = 1.0 + 0.8 * f64::abs(beta) * typical;
            let scale = to_values(&u0)[0] * if beta > 0.0 { secant } else { 1.0 / secant };
            u[0] = specs[0].to_unit(scale);
            u[n_base] = specs[n_base].to_unit(beta);
            if let Some(c) = cost(&u, &mut res) {
                if c < best.0 {
                    best = (c, u);
                }
            }
        }
        starts = vec![best.1];
        max_iterations = max_iterations.min(10);
        free = vec![0, 2, n_base];
    } else if n_effect > 0 {
        let fracs = [0.2, 0.5, 0.8];
        for index in 0..fracs.len().pow(n_effect as u32) {
            let mut u = u0.clone();
            let mut rest = index;
            for k in n_base..specs.len() {
                u[k] = fracs[rest % fracs.len()];
                rest /= fracs.len();
            }
            starts.push(u);
        }
    }
    // LM over the free coordinates; the others stay at the start (the base fit's values).
    let expand = |start: &[f64], free_values: &[f64]| -> Vec<f64> {
        let mut u = start.to_vec();
        for (&i, &v) in free.iter().zip(free_values) {
            u[i] = v;
        }
        u
    };
    let mut best: Option<(f64, Vec<f64>)> = None;
    for s in starts {
        let v0: Vec<f64> = free.iter().map(|&i| s[i]).collect();
        if let Some(r) = lm::minimise(&mut |v: &[f64]| res(&expand(&s, v)), &v0, max_iterations) {
            if best.as_ref().map_or(true, |b| r.cost < b.0) {
                best = Some((r.cost, expand(&s, &r.u)));
            }
        }
    }
    let best = best?;
    let values = to_values(&best.1);
    let predictions = model::predict(subject, effect, &values, records)?;
    let rv = residual_vector(records, &predictions, &norms);
    let rss: f64 = rv.iter().map(|v| v * v).sum();
    let n = rv.len() as f64;
    let k = specs.len() as f64;
    let mut parameters = serde_json::Map::new();
    for (s, v) in specs.iter().zip(&values) {
        parameters.insert(s.name.to_string(), serde_json::json!(v));
    }
    Some(Candidate {
        name: effect.name().into(),
        error: rss.sqrt(),
        bic: n * (rss / n).max(1e-300).ln() + k * n.ln(),
        delta_bic_vs_base: 0.0,
        parameters,
        runtime_s: started.elapsed().as_secs_f64(),
        effect,
        values,
        predictions,
    })
}

/// Residual structure of a fit: where and how large.
#[derive(Debug, Clone, Serialize)]
pub struct ResidualAnalysis {
    /// Share of the residual power per band and the relative rms error in it.
    pub bands: Vec<serde_json::Value>,
    pub per_channel: Vec<serde_json::Value>,
    /// RMS of ln|H_meas/H_model| (magnitude) and of the phase error [deg], apparent mass
    /// (or the first channel measured when there is no apparent mass).
    pub magnitude_rms_log: f64,
    pub phase_rms_deg: f64,
    /// Slope of the apparent-mass phase error vs frequency [deg/Hz]; −360·τ for a delay τ.
    pub phase_slope_deg_per_hz: f64,
    pub implied_delay_s: f64,
    /// Mean real part of H_meas − H_model above 10 Hz [kg]: an added mass shows as a constant.
    pub high_frequency_mass_offset_kg: f64,
    /// Regression of ln(peak frequency of the measured apparent mass) on ln(excitation rms):
    /// negative for softening with level (≈ 0 for a linear body).
    pub peak_frequency_level_exponent: Option<f64>,
    pub per_record: Vec<serde_json::Value>,
    /// Estimated noise level of the error metric (from coherence or point-to-point scatter).
    pub noise_error: f64,
    pub largest_misfit: String,
}

fn regression_slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    if x.len() < 2 {
        return 0.0;
    }
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxx: f64 = x.iter().map(|v| (v - mx).powi(2)).sum();
    if sxx == 0.0 {
        return 0.0;
    }
    x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum::<f64>() / sxx
}

pub fn analyse_residual(records: &[Measured], pred: &[Vec<Prediction>]) -> ResidualAnalysis {
    let norms = channel_norms(records);
    let edges = [0.0, 2.0, 4.0, 8.0, 16.0, f64::INFINITY];
    let mut band_power = vec![0.0; 5];
    let mut band_ref = vec![0.0; 5];
    let mut total = 0.0;
    let mut per_channel = Vec::new();
    let (mut lm_sq, mut ph_sq, mut count) = (0.0f64, 0.0f64, 0.0f64);
    let (mut fs, mut phs) = (Vec::new(), Vec::new());
    let (mut hf_sum, mut hf_n) = (0.0, 0.0);
    let mut noise = 0.0;
    let mut per_record = Vec::new();
    // Magnitude/phase statistics on the apparent mass, else on the first channel measured.
    let primary = norms.iter().map(|(n, _)| n.as_str()).find(|n| *n == "apparent_mass").or(norms.first().map(|(n, _)| n.as_str())).unwrap_or("apparent_mass").to_string();
    for (name, norm) in &norms {
        let mut s = 0.0;
        for (rec, p) in records.iter().zip(pred) {
            for c in rec.channels.iter().filter(|c| &c.name == name) {
                let r: Vec<C64> = c.h.iter().enumerate().map(|(i, h)| (pick(&p[i], name) - h) / *norm).collect();
                match &c.variance {
                    Some(v) => noise += v.iter().sum::<f64>() / norm / norm,
                    None => {
                        // Point-to-point scatter of the residual: white noise doubles in a difference.
                        let d: f64 = r.windows(2).map(|w| (w[1] - w[0]).norm_sqr()).sum();
                        noise += d / 2.0 * r.len() as f64 / (r.len() as f64 - 1.0);
                    }
                }
                for (i, e) in r.iter().enumerate() {
                    let f = rec.frequencies_hz[i];
                    let b = edges.windows(2).position(|w| f >= w[0] && f < w[1]).unwrap();
                    band_power[b] += e.norm_sqr();
                    band_ref[b] += (c.h[i] / *norm).norm_sqr();
                    total += e.norm_sqr();
                    s += e.norm_sqr();
                    if *name == primary {
                        let ratio = c.h[i] / pick(&p[i], name);
                        lm_sq += ratio.norm().ln().powi(2);
                        ph_sq += ratio.arg().to_degrees().powi(2);
                        count += 1.0;
                        fs.push(f);
                        phs.push(ratio.arg().to_degrees());
                        if f >= 10.0 && name == "apparent_mass" {
                            hf_sum += (c.h[i] - pick(&p[i], name)).re;
                            hf_n += 1.0;
                        }
                    }
                }
            }
        }
        per_channel.push(serde_json::json!({"channel": name, "error": (s * norms.len() as f64).sqrt()}));
    }
    let mut levels = Vec::new();
    let mut peaks = Vec::new();
    for (rec, p) in records.iter().zip(pred) {
        for c in &rec.channels {
            let q: Vec<C64> = p.iter().map(|q| pick(q, &c.name)).collect();
            let i = (0..c.h.len()).max_by(|&a, &b| c.h[a].norm().total_cmp(&c.h[b].norm())).unwrap();
            let j = (0..c.h.len()).max_by(|&a, &b| q[a].norm().total_cmp(&q[b].norm())).unwrap();
            let e: f64 = c.h.iter().zip(&q).map(|(h, q)| (q - h).norm_sqr()).sum::<f64>() / c.h.iter().map(|h| h.norm_sqr()).sum::<f64>();
            per_record.push(serde_json::json!({"record": rec.name, "channel": c.name, "excitation_rms": rec.excitation_rms,
                "measured_peak_hz": rec.frequencies_hz[i], "measured_peak_modulus": c.h[i].norm(),
                "model_peak_hz": rec.frequencies_hz[j], "model_peak_modulus": q[j].norm(), "error": e.sqrt()}));
            if c.name != "apparent_mass" {
                continue;
            }
            if let Some(a) = rec.excitation_rms {
                levels.push(a.ln());
                peaks.push(rec.frequencies_hz[i].ln());
            }
        }
    }
    let level_spread = levels.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - levels.iter().cloned().fold(f64::INFINITY, f64::min);
    let peak_exp = if levels.len() >= 2 && level_spread > 0.3 { Some(regression_slope(&levels, &peaks)) } else { None };
    let band_names = ["< 2 Hz", "2–4 Hz", "4–8 Hz", "8–16 Hz", "> 16 Hz"];
    let bands: Vec<serde_json::Value> = (0..5)
        .filter(|&b| band_ref[b] > 0.0)
        .map(|b| serde_json::json!({"band": band_names[b], "share_of_residual": band_power[b] / total.max(1e-300), "relative_rms_error": (band_power[b] / band_ref[b]).sqrt()}))
        .collect();
    let largest = (0..5).filter(|&b| band_ref[b] > 0.0).max_by(|&a, &b| band_power[a].total_cmp(&band_power[b])).map(|b| band_names[b]).unwrap_or("-");
    let slope = regression_slope(&fs, &phs);
    let mag = (lm_sq / count.max(1.0)).sqrt();
    let ph = (ph_sq / count.max(1.0)).sqrt();
    let kind = if mag * 57.3 > ph { "magnitude" } else { "phase" };
    ResidualAnalysis {
        bands,
        per_channel,
        magnitude_rms_log: mag,
        phase_rms_deg: ph,
        phase_slope_deg_per_hz: slope,
        implied_delay_s: -slope / 360.0,
        high_frequency_mass_offset_kg: if hf_n > 0.0 { hf_sum / hf_n } else { 0.0 },
        peak_frequency_level_exponent: peak_exp,
        per_record,
        noise_error: noise.sqrt(),
        largest_misfit: format!("{largest}, mostly in {kind} (|ln ratio| rms {mag:.3}, phase rms {ph:.1}°)"),
    }
}

/// Everything a calibration run produces.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub metric: String,
    pub error_default: f64,
    pub error_before: f64,
    pub error_after: f64,
    pub noise_error: f64,
    pub effect_class: String,
    /// How the records' drive reached the body between samples ([`model::DriveTiming`]).
    pub drive_timing: model::DriveTiming,
    pub effect_parameters: serde_json::Map<String, serde_json::Value>,
    pub confidence: f64,
    pub confidence_basis: String,
    pub decision: String,
    pub base_parameters: serde_json::Map<String, serde_json::Value>,
    pub candidates: Vec<Candidate>,
    pub residual_before: ResidualAnalysis,
    pub residual_after: ResidualAnalysis,
    pub residual: serde_json::Value,
    pub data_notes: Vec<String>,
    pub records: Vec<String>,
    pub subject: data::Subject,
    pub runtime_s: f64,
}

pub struct Outcome {
    pub summary: Summary,
    pub records: Vec<Measured>,
    pub default_prediction: Vec<Vec<Prediction>>,
    pub base: Candidate,
    pub selected: Candidate,
    pub calibrated: serde_json::Value,
}

pub const METRIC: &str = "sqrt(mean over channels c of sum|H_model - H_meas|^2 / sum|H_meas|^2), sums over all records and valid frequency bands; channels: apparent_mass = seat_Fz/seat_az [kg], sth = head_az/seat_az when measured";

/// At noise level: within twice the noise power plus a model-form tolerance of 1.5 % NRMS
/// (band averaging and window bias of the estimator stay below it).
fn at_noise_level(error: f64, noise: f64) -> bool {
    error * error <= 2.0 * noise * noise + 0.015f64.powi(2)
}

/// The acceptance rule of an addition to a fit (an effect, or a held drive timing): BIC
/// lower by at least 10 and at most 25 % of the residual power above noise left (none left
/// when `before` is already within noise; an effect is only tried above noise level).
fn explains_residual(before: &Candidate, after: &Candidate, noise: f64) -> bool {
    let excess_before = before.error * before.error - noise * noise;
    let excess_after = after.error * after.error - noise * noise;
    after.bic - before.bic < -10.0 && excess_after <= 0.25 * excess_before.max(0.0)
}

/// The records with every time-series drive given `timing`.
fn with_timing(records: &[Measured], timing: model::DriveTiming) -> Vec<Measured> {
    let mut out = records.to_vec();
    for d in out.iter_mut().filter_map(|r| r.time_series.as_mut()) {
        d.timing = timing;
    }
    out
}

/// The drive timing of the time-series records ([`model::DriveTiming`]): continuous, unless
/// a held timing (no parameter of its own, the period is the record's) refitted meets
/// [`explains_residual`] against the continuous base fit. The held
/// timing costed best at the continuous fit's values is the one refitted. Returns the
/// records, the base fit and the timing, with a note when a held timing was chosen.
fn choose_timing(subject: &crate::model::seated_human::SeatedHumanParameters, records: Vec<Measured>, base: Candidate, noise: f64, o: &Options) -> (Vec<Measured>, Candidate, model::DriveTiming, Option<String>) {
    let continuous = model::DriveTiming::Continuous;
    if !records.iter().any(|r| r.time_series.is_some()) {
        return (records, base, continuous, None);
    }
    let norms = channel_norms(&records);
    let cost_at = |values: &[f64], timed: &[Measured]| -> Option<f64> {
        let biased = model::with_estimator_bias(subject, Effect::None, values, timed)?;
        let pred = model::predict(subject, Effect::None, values, &biased)?;
        Some(residual_vector(&biased, &pred, &norms).iter().map(|v| v * v).sum::<f64>())
    };
    // The continuous fit may have bent the parameters towards the timing's phase: each held
    // timing is costed at the default values and at the continuous fit's.
    let default_values: Vec<f64> = model::base_params().iter().map(|s| s.start).collect();
    let mut best: Option<(f64, model::DriveTiming, Vec<Measured>, Vec<f64>)> = None;
    for timing in model::DriveTiming::HELD {
        let timed = with_timing(&records, timing);
        for values in [&default_values, &base.values] {
            if let Some(cost) = cost_at(values, &timed) {
                if best.as_ref().map_or(true, |b| cost < b.0) {
                    best = Some((cost, timing, timed.clone(), values.clone()));
                }
            }
        }
    }
    let Some((cost, timing, timed, start)) = best else { return (records, base, continuous, None) };
    if cost >= base.error * base.error {
        return (records, base, continuous, None);
    }
    match fit(subject, Effect::None, &timed, Some(&start), o) {
        Some(held) if explains_residual(&base, &held, noise) => {
            let period_ms = timed.iter().find_map(|r| r.time_series.as_ref()).map_or(0.0, |d| 1e3 * d.record_period_s);
            let note = format!(
                "drive timing {}: the records behave as a drive held over each sample ({period_ms:.3} ms, a co-simulation master without input derivatives) and are compared so; base fit error {:.4} → {:.4}, ΔBIC {:+.1}",
                timing.name(), base.error, held.error, held.bic - base.bic
            );
            (timed, held, timing, Some(note))
        }
        _ => (records, base, continuous, None),
    }
}

/// The whole loop. `progress(step, total, message)` is called as it goes.
pub fn calibrate(ds: &data::Dataset, o: &Options, progress: &mut dyn FnMut(usize, usize, &str)) -> Result<Outcome, String> {
    let t0 = std::time::Instant::now();
    let subject = model::subject_model(ds.subject.mass_kg, ds.subject.height_m, &ds.subject.posture, ds.subject.feet_on_seat)?;
    let (records, mut notes) = prepare(ds, o)?;
    let total = 2 + o.effects.len();
    progress(0, total, "base fit");
    let norms = channel_norms(&records);
    let continuous_base = fit(&subject, Effect::None, &records, None, o).ok_or("base fit failed")?;
    let noise = analyse_residual(&records, &continuous_base.predictions).noise_error;
    let (records, mut base, drive_timing, timing_note) = choose_timing(&subject, records, continuous_base, noise, o);
    notes.extend(timing_note);
    let residual_before = analyse_residual(&records, &base.predictions);
    let start: Vec<f64> = model::base_params().iter().map(|s| s.start).collect();
    let default_prediction = model::with_estimator_bias(&subject, Effect::None, &start, &records)
        .and_then(|biased| model::predict(&subject, Effect::None, &start, &biased))
        .ok_or("the default model could not be evaluated")?;
    let error_default = residual_vector(&records, &default_prediction, &norms).iter().map(|v| v * v).sum::<f64>().sqrt();
    // Measurement-chain effects act on force channels: the fixture mass on the apparent
    // mass only, delay and low-pass also on the spine transfer.
    let has = |name: &str| records.iter().any(|r| r.channels.iter().any(|c| c.name == name));
    // time-domain effects need time-series records at clearly different levels
    let level_records = residual_before.peak_frequency_level_exponent.is_some() && records.iter().any(|r| r.time_series.is_some());
    let applies = |e: &Effect| {
        let force_measured = has("apparent_mass") || (*e != Effect::MeasurementMass && has("spine_transfer"));
        (!e.is_time_domain() || level_records) && (!e.is_measurement() || force_measured)
    };
    let eligible: Vec<Effect> = o.effects.iter().copied().filter(applies).collect();
    // The candidates are independent nested fits on the base: they run side by side.
    let fits: Vec<Option<Candidate>> = std::thread::scope(|scope| {
        let handles: Vec<_> = eligible.iter().map(|e| scope.spawn(|| fit(&subject, *e, &records, Some(&base.values[..4]), o))).collect();
        handles.into_iter().map(|h| h.join().ok().flatten()).collect()
    });
    let mut candidates = Vec::new();
    for (i, (e, c)) in eligible.iter().zip(fits).enumerate() {
        progress(1 + i, total, e.name());
        candidates.extend(c);
    }
    progress(total - 1, total, "selection");
    base.delta_bic_vs_base = 0.0;
    for c in &mut candidates {
        c.delta_bic_vs_base = c.bic - base.bic;
    }
    candidates.sort_by(|a, b| a.bic.total_cmp(&b.bic));
    // Posterior weights from BIC over {base} ∪ candidates.
    let min_bic = candidates.iter().map(|c| c.bic).fold(base.bic, f64::min);
    let weight = |b: f64| (-(b - min_bic) / 2.0).exp();
    let wsum = weight(base.bic) + candidates.iter().map(|c| weight(c.bic)).sum::<f64>();
    let e_b = base.error;
    let at_noise = at_noise_level(e_b, noise);
    let (class, selected, confidence, decision) = if at_noise {
        ("none".to_string(), base.clone(), weight(base.bic) / wsum, format!("base fit error {e_b:.4} is at the noise level ({noise:.4}): nothing added"))
    } else if let Some(best) = candidates.first().filter(|c| explains_residual(&base, c, noise)) {
        let second = candidates.get(1).map(|c| format!("; runner-up {} (ΔBIC {:+.1})", c.name, c.bic - best.bic)).unwrap_or_default();
        (best.name.clone(), best.clone(), weight(best.bic) / wsum, format!("{} lowers BIC by {:.1} and removes {:.0} % of the residual power above noise{second}", best.name, -best.delta_bic_vs_base, 100.0 * (1.0 - (best.error.powi(2) - noise.powi(2)) / (e_b * e_b - noise * noise))))
    } else {
        let why = candidates.first().map(|c| format!("best candidate {} reaches {:.4} (ΔBIC {:+.1}), which leaves more than 25 % of the residual power above noise", c.name, c.error, c.delta_bic_vs_base)).unwrap_or_else(|| "no candidate could be fitted".into());
        ("unexplained".to_string(), base.clone(), 0.0, format!("no effect of the library explains the residual: {why}. Residual: {}", residual_before.largest_misfit))
    };
    let residual_after = analyse_residual(&records, &selected.predictions);
    let mut effect_parameters = serde_json::Map::new();
    if class != "none" && class != "unexplained" {
        for s in selected.effect.params() {
            effect_parameters.insert(s.name.into(), selected.parameters[s.name].clone());
        }
    }
    let mut base_parameters = serde_json::Map::new();
    for s in model::base_params() {
        base_parameters.insert(s.name.into(), selected.parameters[s.name].clone());
    }
    let core = model::core_parameters(&subject, selected.effect, &selected.values);
    let calibrated = serde_json::json!({
        "format": "seated-human-calibration/1",
        "effect_class": class,
        "parameters": core,
        "measurement_model": if selected.effect.is_measurement() { serde_json::json!({"effect": class, "parameters": effect_parameters}) } else { serde_json::Value::Null },
        "seat_cushion": if selected.effect == Effect::SeatContactCompliance { serde_json::json!(effect_parameters) } else { serde_json::Value::Null },
    });
    let residual = serde_json::json!({
        "where": residual_before.largest_misfit,
        "how_large": base.error,
        "bands_before": residual_before.bands,
        "bands_after": residual_after.bands,
    });
    let summary = Summary {
        metric: METRIC.into(),
        error_default,
        error_before: base.error,
        error_after: selected.error,
        noise_error: noise,
        effect_class: class,
        drive_timing,
        effect_parameters,
        confidence,
        confidence_basis: "BIC posterior weight exp(-BIC/2) normalised over the base model and all fitted candidates".into(),
        decision,
        base_parameters,
        candidates,
        residual_before,
        residual_after,
        residual,
        data_notes: notes,
        records: records.iter().map(|r| r.name.clone()).collect(),
        subject: ds.subject.clone(),
        runtime_s: t0.elapsed().as_secs_f64(),
    };
    progress(total, total, "done");
    Ok(Outcome { summary, records, default_prediction, base, selected, calibrated })
}
