//! `seated-human calibrate`: fit the model to measured data, analyse the residual, try the
//! effect library, select by BIC and report (docs/calibration.md).
//!
//! Metric. For each channel c (apparent mass seat_Fz/seat_az; seat-to-head
//! transmissibility head_az/seat_az when measured), e_c² = Σ|H_model − H_meas|² / Σ|H_meas|²
//! over all records and valid frequency points; the error is e = √(mean_c e_c²): the
//! normalised RMS of the complex FRF error. The fits minimise exactly e².

pub mod error;
pub mod data;
pub mod fit;
pub mod lm;
pub mod model;
pub mod synth;
pub mod welch;

pub use error::CalibrationError;
pub use fit::{Candidate, Interval};
use model::{Applied, Channel, Measured, Prediction, Ratio};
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
    /// Effects of the library tried on top of the base fit, each on every channel it can
    /// sit in (all by default).
    pub effects: Vec<Applied>,
}

impl Default for Options {
    fn default() -> Self {
        Options { f_min_hz: 0.5, f_max_hz: 20.0, min_coherence: 0.8, bands_per_decade: 20, max_iterations: 40, effects: Applied::library() }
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
pub fn prepare(ds: &data::Dataset, o: &Options) -> Result<(Vec<Measured>, Vec<String>), CalibrationError> {
    let mut out = Vec::new();
    let mut notes = ds.notes.clone();
    let edges: Vec<f64> = {
        let decades = (o.f_max_hz / o.f_min_hz).log10();
        let n = (decades * o.bands_per_decade as f64).ceil() as usize;
        (0..=n).map(|i| o.f_min_hz * (o.f_max_hz / o.f_min_hz).powf(i as f64 / n as f64)).collect()
    };
    for r in &ds.records {
        out.push(match r.kind {
            data::RecordKind::TimeSeries => time_series_record(r, o, &edges, &mut notes)?,
            data::RecordKind::Frf => frf_record(r, o)?,
        });
    }
    Ok((out, notes))
}

/// One channel's H1 estimate averaged over the bands between `edges` up to `f_top`: per band
/// the mean frequency (NaN for a band rejected for coherence), H, coherence, the relative
/// variance of the mean and the bins averaged; and how many bands were rejected.
struct ChannelBands {
    frequencies_hz: Vec<f64>,
    h: Vec<C64>,
    coherence: Vec<f64>,
    variance: Vec<f64>,
    bins: Vec<Vec<usize>>,
    rejected: usize,
}

fn channel_bands(est: &welch::H1Estimate, edges: &[f64], f_top: f64, min_coherence: f64) -> ChannelBands {
    let mut b = ChannelBands { frequencies_hz: Vec::new(), h: Vec::new(), coherence: Vec::new(), variance: Vec::new(), bins: Vec::new(), rejected: 0 };
    for w in edges.windows(2) {
        if w[0] > f_top {
            break;
        }
        let bins: Vec<usize> = (0..est.frequencies_hz.len()).filter(|&k| est.frequencies_hz[k] >= w[0] && est.frequencies_hz[k] < w[1]).collect();
        if bins.is_empty() {
            continue;
        }
        let good: Vec<usize> = bins.iter().copied().filter(|&k| est.coherence[k] >= min_coherence).collect();
        if good.len() * 2 < bins.len() || good.is_empty() {
            b.rejected += 1;
            b.frequencies_hz.push(f64::NAN);
            b.h.push(C64::new(0.0, 0.0));
            b.coherence.push(0.0);
            b.variance.push(0.0);
            b.bins.push(Vec::new());
            continue;
        }
        let m = good.len() as f64;
        b.frequencies_hz.push(good.iter().map(|&k| est.frequencies_hz[k]).sum::<f64>() / m);
        b.h.push(good.iter().map(|&k| est.h[k]).sum::<C64>() / m);
        b.coherence.push(good.iter().map(|&k| est.coherence[k]).sum::<f64>() / m);
        // Hann, 50 % overlap: adjacent bins correlate; ~m/1.5 independent bins.
        b.variance.push(good.iter().map(|&k| welch::relative_variance(est.coherence[k], est.segments) * est.h[k].norm_sqr()).sum::<f64>() / (m * m) * 1.5);
        b.bins.push(good);
    }
    b
}

/// A time-series record reduced to band FRFs of seat_Fz and head_az per seat_az, on the
/// bands where every channel is coherent.
fn time_series_record(r: &data::Record, o: &Options, edges: &[f64], notes: &mut Vec<String>) -> Result<Measured, CalibrationError> {
    let t = &r.table;
    let time = t.column("time").unwrap();
    let fs = 1.0 / (time[1] - time[0]);
    let x = t.column("seat_az").unwrap();
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let rms = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64).sqrt();
    let nperseg = segment_length(x.len(), fs);
    let f_top = o.f_max_hz.min(0.4 * fs);
    let mut channels = Vec::new();
    let mut freqs_common: Option<Vec<f64>> = None;
    for (name, col) in [("apparent_mass", "seat_Fz"), ("sth", "head_az")] {
        let Some(y) = t.column(col) else { continue };
        let est = welch::h1(x, y, fs, nperseg).map_err(|e| CalibrationError::record(t.source.to_string(), e.to_string()))?;
        let bands = channel_bands(&est, edges, f_top, o.min_coherence);
        if bands.rejected > 0 {
            notes.push(format!("{} {name}: {} band(s) rejected for coherence below {}", r.name, bands.rejected, o.min_coherence));
        }
        freqs_common = Some(match freqs_common {
            None => bands.frequencies_hz.clone(),
            Some(prev) => prev.iter().zip(&bands.frequencies_hz).map(|(a, b)| if a.is_nan() || b.is_nan() { f64::NAN } else { *a }).collect(),
        });
        channels.push((name, bands));
    }
    let freqs = freqs_common.ok_or_else(|| CalibrationError::record(t.source.to_string(), "no output channel"))?;
    let keep: Vec<usize> = (0..freqs.len()).filter(|&i| freqs[i].is_finite()).collect();
    if keep.len() < 5 {
        return Err(CalibrationError::record(t.source.to_string(), format!("only {} frequency bands with coherence ≥ {} in {}–{} Hz", keep.len(), o.min_coherence, o.f_min_hz, f_top)));
    }
    let kept = |v: &[f64]| -> Vec<f64> { keep.iter().map(|&i| v[i]).collect() };
    let band_bins = channels.iter().map(|(name, b)| (name.to_string(), keep.iter().map(|&i| b.bins[i].clone()).collect())).collect();
    Ok(Measured {
        name: r.name.clone(),
        excitation_rms: Some(r.excitation_rms.unwrap_or(rms)),
        time_series: Some(model::TimeSeriesDrive::new(x, fs, nperseg, band_bins, f_top)),
        frequencies_hz: kept(&freqs),
        channels: channels
            .iter()
            .map(|(name, b)| Channel { name: name.to_string(), h: keep.iter().map(|&i| b.h[i]).collect(), coherence: Some(kept(&b.coherence)), variance: Some(kept(&b.variance)) })
            .collect(),
        estimator_bias: Vec::new(),
    })
}

/// An FRF record (modulus and phase per frequency) within the analysed band.
fn frf_record(r: &data::Record, o: &Options) -> Result<Measured, CalibrationError> {
    let t = &r.table;
    let f = t.column("frequency_hz").unwrap();
    let keep: Vec<usize> = (0..f.len()).filter(|&i| f[i] >= o.f_min_hz * 0.999 && f[i] <= o.f_max_hz * 1.001).collect();
    if keep.len() < 5 {
        return Err(CalibrationError::record(t.source.to_string(), format!("only {} frequencies in {}–{} Hz", keep.len(), o.f_min_hz, o.f_max_hz)));
    }
    let mut channels = Vec::new();
    for name in data::FRF_CHANNELS {
        let (Some(m), Some(ph)) = (data::modulus_column(t, name), data::phase_column(t, name)) else { continue };
        channels.push(Channel { name: name.into(), h: keep.iter().map(|&i| C64::from_polar(m[i], ph[i].to_radians())).collect(), coherence: None, variance: None });
    }
    Ok(Measured { name: r.name.clone(), excitation_rms: r.excitation_rms, time_series: None, frequencies_hz: keep.iter().map(|&i| f[i]).collect(), channels, estimator_bias: Vec::new() })
}

/// Normalisation per channel: √(n_channels · Σ|H|²).
pub(crate) fn channel_norms(records: &[Measured]) -> Vec<(String, f64)> {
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
    pred.get(Ratio::from_name(channel).unwrap_or(Ratio::ApparentMass))
}

/// Residual vector (real, imaginary parts) of the normalised complex errors.
pub(crate) fn residual_vector(records: &[Measured], pred: &[Vec<Prediction>], norms: &[(String, f64)]) -> Vec<f64> {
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

/// Residual structure of a fit: where and how large.
#[derive(Debug, Clone, Serialize)]
pub struct ResidualAnalysis {
    /// Share of the residual power per band and the relative rms error in it.
    pub bands: Vec<BandResidual>,
    pub per_channel: Vec<ChannelResidual>,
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
    pub per_record: Vec<RecordResidual>,
    /// Estimated noise level of the error metric (from coherence or point-to-point scatter).
    pub noise_error: f64,
    pub largest_misfit: String,
}

/// The residual in one frequency band of [`ResidualAnalysis`].
#[derive(Debug, Clone, Serialize)]
pub struct BandResidual {
    /// "< 2 Hz", "2–4 Hz", "4–8 Hz", "8–16 Hz" or "> 16 Hz".
    pub band: &'static str,
    /// The band's share of the whole residual power [1].
    pub share_of_residual: f64,
    /// RMS of the residual relative to the measured ratio's in the band [1].
    pub relative_rms_error: f64,
}

/// The normalised error of one measured ratio over every record [1].
#[derive(Debug, Clone, Serialize)]
pub struct ChannelResidual {
    pub channel: String,
    pub error: f64,
}

/// The fit of one ratio of one record: where measurement and model peak, and the error.
#[derive(Debug, Clone, Serialize)]
pub struct RecordResidual {
    pub record: String,
    pub channel: String,
    /// Excitation rms of the record [m/s²], when the dataset gives it.
    pub excitation_rms: Option<f64>,
    pub measured_peak_hz: f64,
    pub measured_peak_modulus: f64,
    pub model_peak_hz: f64,
    pub model_peak_modulus: f64,
    /// RMS of the complex error relative to the measured ratio's [1].
    pub error: f64,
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
        per_channel.push(ChannelResidual { channel: name.clone(), error: (s * norms.len() as f64).sqrt() });
    }
    let (per_record, levels, peaks) = record_residuals(records, pred);
    let level_spread = levels.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - levels.iter().cloned().fold(f64::INFINITY, f64::min);
    let peak_exp = if levels.len() >= 2 && level_spread > 0.3 { Some(regression_slope(&levels, &peaks)) } else { None };
    let band_names = ["< 2 Hz", "2–4 Hz", "4–8 Hz", "8–16 Hz", "> 16 Hz"];
    let bands: Vec<BandResidual> = (0..5)
        .filter(|&b| band_ref[b] > 0.0)
        .map(|b| BandResidual { band: band_names[b], share_of_residual: band_power[b] / total.max(1e-300), relative_rms_error: (band_power[b] / band_ref[b]).sqrt() })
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

/// Per record and channel where measurement and model peak and the error; with the
/// ln(excitation rms) and ln(measured apparent-mass peak frequency) of the records that give
/// a level (the regression of [`ResidualAnalysis::peak_frequency_level_exponent`]).
fn record_residuals(records: &[Measured], pred: &[Vec<Prediction>]) -> (Vec<RecordResidual>, Vec<f64>, Vec<f64>) {
    let (mut per_record, mut levels, mut peaks) = (Vec::new(), Vec::new(), Vec::new());
    for (rec, p) in records.iter().zip(pred) {
        for c in &rec.channels {
            let q: Vec<C64> = p.iter().map(|q| pick(q, &c.name)).collect();
            let i = (0..c.h.len()).max_by(|&a, &b| c.h[a].norm().total_cmp(&c.h[b].norm())).unwrap();
            let j = (0..c.h.len()).max_by(|&a, &b| q[a].norm().total_cmp(&q[b].norm())).unwrap();
            let e: f64 = c.h.iter().zip(&q).map(|(h, q)| (q - h).norm_sqr()).sum::<f64>() / c.h.iter().map(|h| h.norm_sqr()).sum::<f64>();
            per_record.push(RecordResidual {
                record: rec.name.clone(),
                channel: c.name.clone(),
                excitation_rms: rec.excitation_rms,
                measured_peak_hz: rec.frequencies_hz[i],
                measured_peak_modulus: c.h[i].norm(),
                model_peak_hz: rec.frequencies_hz[j],
                model_peak_modulus: q[j].norm(),
                error: e.sqrt(),
            });
            if c.name != "apparent_mass" {
                continue;
            }
            if let Some(a) = rec.excitation_rms {
                levels.push(a.ln());
                peaks.push(rec.frequencies_hz[i].ln());
            }
        }
    }
    (per_record, levels, peaks)
}

/// One accepted effect of the final model (`summary.json` → `effects`).
#[derive(Debug, Clone, Serialize)]
pub struct EffectRecord {
    pub class: String,
    /// The sensor of the measurement chain it sits in; `null` for effects of the body.
    pub channel: Option<model::SensorChannel>,
    pub parameters: serde_json::Map<String, serde_json::Value>,
    pub intervals: Vec<Interval>,
    /// BIC of the model with this effect minus that of the model before it.
    pub delta_bic: f64,
    /// Error of the model with the effects up to this one (refitted at that stage).
    pub error_after: f64,
}

/// A runner-up of a different kind within ΔBIC 10 of an accepted effect.
#[derive(Debug, Clone, Serialize)]
pub struct Alternative {
    pub stage: usize,
    pub chosen: String,
    pub alternative: String,
    pub chosen_parameters: serde_json::Map<String, serde_json::Value>,
    pub alternative_parameters: serde_json::Map<String, serde_json::Value>,
    /// BIC of the alternative minus that of the chosen effect (0–10).
    pub delta_bic: f64,
    pub error_chosen: f64,
    pub error_alternative: f64,
    /// Which measurement would tell the two apart.
    pub tell_apart: String,
}

/// Everything a calibration run produces.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub metric: String,
    pub error_default: f64,
    pub error_before: f64,
    pub error_after: f64,
    pub noise_error: f64,
    /// The first (dominant) accepted effect, or `none` / `unexplained`.
    pub effect_class: String,
    /// How the records' drive reached the body between samples ([`model::DriveTiming`]).
    pub drive_timing: model::DriveTiming,
    /// The first accepted effect's parameters.
    pub effect_parameters: serde_json::Map<String, serde_json::Value>,
    /// The accepted effects in the order they were accepted.
    pub effects: Vec<EffectRecord>,
    pub confidence: f64,
    pub confidence_basis: String,
    /// `none` (base at noise level), `accepted`, `ambiguous` (a runner-up of another kind
    /// within ΔBIC 10: see `alternatives`) or `unexplained`.
    pub decision: String,
    /// The decision in one sentence.
    pub reason: String,
    pub alternatives: Vec<Alternative>,
    pub base_parameters: serde_json::Map<String, serde_json::Value>,
    /// 95 % intervals of every parameter of the final model (base first).
    pub intervals: Vec<Interval>,
    pub interval_method: String,
    /// Lag-1 correlation of the final residual along the bands (see [`fit::band_correlation`]).
    pub band_correlation: f64,
    /// Every fitted candidate of every stage.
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

pub const INTERVAL_METHOD: &str = "95 % intervals u ± 1.96σ in the fit's unit coordinates (log scale where the parameter is fitted on one), mapped to the parameter; covariance s²(JᵀJ)⁻¹ from the forward-difference Jacobian J at the optimum, s² = RSS/(N − k) times (1 + ρ)/(1 − ρ) for the lag-1 correlation ρ of the residual between neighbouring bands (band_correlation)";

/// At noise level: within twice the noise power plus a model-form tolerance of 1.5 % NRMS
/// (band averaging and window bias of the estimator stay below it).
fn at_noise_level(error: f64, noise: f64) -> bool {
    error * error <= 2.0 * noise * noise + MODEL_FORM_TOLERANCE.powi(2)
}

/// Model-form tolerance of [`at_noise_level`] (NRMS).
pub const MODEL_FORM_TOLERANCE: f64 = 0.015;

/// Within the random error alone (twice the noise power plus 0.5 % NRMS): below this no
/// candidate is fitted. Between this and [`at_noise_level`] the candidates are fitted and
/// one is taken only if it meets the acceptance rule, else the decision is `none`: a small
/// discrete damper raises the base error into this range and must not be hidden there.
fn within_random_error(error: f64, noise: f64) -> bool {
    error * error <= 2.0 * noise * noise + 0.005f64.powi(2)
}

/// Share of the residual power above noise that one accepted step must remove.
pub const STEP_SHARE_REMOVED: f64 = 0.5;

/// Share of the base fit's residual power above noise the final model may leave.
pub const FINAL_SHARE_LEFT: f64 = 0.25;

/// Most effects accepted on top of each other.
pub const MAX_EFFECTS: usize = 3;

fn excess(error: f64, noise: f64) -> f64 {
    error * error - noise * noise
}

/// The acceptance rule of an addition to a fit (an effect, or a held drive timing): BIC
/// lower by at least 10 and at most `share_left` of the residual power above noise left
/// (none left when `before` is already within noise).
fn explains_residual(before: &Candidate, after: &Candidate, noise: f64, share_left: f64) -> bool {
    after.bic - before.bic < -10.0 && excess(after.error, noise) <= share_left * excess(before.error, noise).max(0.0)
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
/// [`explains_residual`] (25 % left) against the continuous base fit and brings it to the
/// noise level. The held
/// timing costed best at the continuous fit's values is the one refitted. Returns the
/// records, the base fit and the timing, with a note when a held timing was chosen.
fn choose_timing(subject: &crate::models::seated_human::SeatedHumanParameters, records: Vec<Measured>, base: Candidate, noise: f64, o: &Options) -> (Vec<Measured>, Candidate, model::DriveTiming, Option<String>) {
    let continuous = model::DriveTiming::Continuous;
    if !records.iter().any(|r| r.time_series.is_some()) {
        return (records, base, continuous, None);
    }
    let norms = channel_norms(&records);
    let cost_at = |values: &[f64], timed: &[Measured]| -> Option<f64> {
        let biased = model::with_estimator_bias(subject, &[], values, timed)?;
        let pred = model::predict(subject, &[], values, &biased)?;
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
    match fit::fit(subject, &[], &timed, &fit::Start { values: start, held: vec![] }, o) {
        // A held timing has no parameter, so it must explain the residual whole: one that
        // only lowers it would take the place of an effect (a lead of T/2 is part of an
        // accelerometer delay, and the delay was then reported short by T/2).
        Some(held) if explains_residual(&base, &held, noise, FINAL_SHARE_LEFT) && at_noise_level(held.error, noise) => {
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

/// The library effects that can show in these records: nonlinear ones need time-series
/// records at clearly different levels; a chain effect needs a measured ratio it changes
/// (a gain cancels in the normalised spine transfer, a fixture mass only loads the plate).
fn eligible(records: &[Measured], residual: &ResidualAnalysis, o: &Options) -> Vec<Applied> {
    let has = |name: &str| records.iter().any(|r| r.channels.iter().any(|c| c.name == name));
    let level_records = residual.peak_frequency_level_exponent.is_some() && records.iter().any(|r| r.time_series.is_some());
    let (am, sth, spine) = (has("apparent_mass"), has("sth"), has("spine_transfer"));
    let applies = |a: &Applied| match (a.effect, a.channel) {
        (e, _) if e.is_time_domain() => level_records,
        (model::Effect::MeasurementMass, _) => am,
        (model::Effect::MeasurementGain, Some(model::SensorChannel::Force)) => am,
        (model::Effect::MeasurementGain, _) => am || sth,
        (_, Some(model::SensorChannel::Force)) => am || spine,
        (_, Some(model::SensorChannel::Acceleration)) => am || sth || spine,
        _ => true,
    };
    o.effects.iter().copied().filter(applies).collect()
}

/// One stage of the search: every remaining effect fitted on top of `current` (all its
/// parameters refitted from `current`'s values), side by side.
fn fit_stage(subject: &crate::models::seated_human::SeatedHumanParameters, records: &[Measured], current: &Candidate, remaining: &[Applied], o: &Options) -> Vec<Candidate> {
    let start = fit::Start { values: current.values.clone(), held: vec![] };
    let fits: Vec<Option<Candidate>> = std::thread::scope(|scope| {
        let handles: Vec<_> = remaining
            .iter()
            .map(|a| {
                let effects: Vec<Applied> = current.effects.iter().copied().chain([*a]).collect();
                let start = &start;
                scope.spawn(move || fit::fit(subject, &effects, records, start, o))
            })
            .collect();
        handles.into_iter().map(|h| h.join().ok().flatten()).collect()
    });
    let mut out: Vec<Candidate> = fits.into_iter().flatten().collect();
    for c in &mut out {
        c.delta_bic_vs_previous = c.bic - current.bic;
    }
    out.sort_by(|a, b| a.bic.total_cmp(&b.bic));
    out
}

/// Which measurement tells effect `a` from effect `b` (see docs/calibration.md, "Ambiguity").
pub fn tell_apart(a: Applied, b: Applied) -> String {
    use model::Effect::*;
    let pair = |x, y| (a.effect == x && b.effect == y) || (a.effect == y && b.effect == x);
    if a.effect == b.effect {
        return "a second accelerometer ratio: the seat-to-head transmissibility (head_az) is divided by an effect of the seat accelerometer and untouched by one of the load cell".into();
    }
    if pair(MeasurementDelay, SensorFilter) {
        return "content above the analysed band, or a step or impulse on the rig: a low-pass falls in modulus above its cut-off, a delay keeps the modulus and only turns the phase".into();
    }
    if pair(MeasurementGain, MeasurementMass) {
        return "a known rigid mass on the plate: a gain scales its apparent mass by a constant factor, a fixture mass adds a constant".into();
    }
    if a.effect.is_measurement() != b.effect.is_measurement() {
        return "a calibration record with a known rigid mass on the plate (its apparent mass is that mass at every frequency): it shows the measurement chain without the body".into();
    }
    "records at other excitation levels, postures or with the backrest/feet changed: the body's elements move the resonances differently".into()
}

/// The first runner-up of another kind within ΔBIC 10 of `chosen` among `candidates`.
fn alternative(stage: usize, chosen: &Candidate, candidates: &[Candidate]) -> Option<Alternative> {
    let other = candidates.iter().filter(|c| c.rejected.is_none() && c.added() != chosen.added()).find(|c| c.bic - chosen.bic < 10.0)?;
    let (a, b) = (chosen.added()?, other.added()?);
    let own = |c: &Candidate, x: Applied| -> serde_json::Map<String, serde_json::Value> { x.params().iter().map(|s| (s.name.to_string(), c.parameters[s.name].clone())).collect() };
    Some(Alternative {
        stage,
        chosen: a.label(),
        alternative: b.label(),
        chosen_parameters: own(chosen, a),
        alternative_parameters: own(other, b),
        delta_bic: other.bic - chosen.bic,
        error_chosen: chosen.error,
        error_alternative: other.error,
        tell_apart: tell_apart(a, b),
    })
}

/// What the search found: the accepted models in order (each with the effects so far),
/// the alternatives met on the way and every candidate fitted.
struct Search {
    accepted: Vec<Candidate>,
    alternatives: Vec<Alternative>,
    candidates: Vec<Candidate>,
}

/// Effects in order: at each stage every remaining effect (of a class not yet accepted) is
/// fitted on top of the model so far; the best is accepted when it lowers BIC by at least
/// 10 and removes at least [`STEP_SHARE_REMOVED`] of the residual power above noise left;
/// at most [`MAX_EFFECTS`], and none once the model is within the random error
/// ([`within_random_error`]: a model within the model-form tolerance may still miss an
/// effect that a further stage finds).
fn search(subject: &crate::models::seated_human::SeatedHumanParameters, records: &[Measured], base: &Candidate, eligible: &[Applied], noise: f64, o: &Options, progress: &mut dyn FnMut(usize, usize, &str)) -> Search {
    let mut found = Search { accepted: Vec::new(), alternatives: Vec::new(), candidates: Vec::new() };
    let mut current = base.clone();
    for stage in 1..=MAX_EFFECTS {
        if stage > 1 && within_random_error(current.error, noise) {
            break;
        }
        let remaining: Vec<Applied> = eligible.iter().copied().filter(|a| !current.effects.iter().any(|c| c.effect == a.effect)).collect();
        if remaining.is_empty() {
            break;
        }
        progress(stage, MAX_EFFECTS + 1, &format!("stage {stage}: {} candidates", remaining.len()));
        let candidates = fit_stage(subject, records, &current, &remaining, o);
        let best = candidates.iter().find(|c| c.rejected.is_none()).cloned();
        let accepted = best.filter(|b| explains_residual(&current, b, noise, 1.0 - STEP_SHARE_REMOVED));
        if let Some(b) = &accepted {
            found.alternatives.extend(alternative(stage, b, &candidates));
        }
        found.candidates.extend(candidates);
        match accepted {
            Some(b) => {
                current = b.clone();
                found.accepted.push(b);
            }
            None => break,
        }
    }
    found
}

/// The accepted effects of `selected` as records, each with the BIC change and error of the
/// stage that accepted it.
fn effect_records(selected: &Candidate, stages: &[Candidate]) -> Vec<EffectRecord> {
    let intervals = &selected.intervals;
    let mut offset = model::BASE_PARAMETERS;
    selected
        .effects
        .iter()
        .zip(stages)
        .map(|(a, stage)| {
            let specs = a.params();
            let own = &intervals[offset..offset + specs.len()];
            offset += specs.len();
            EffectRecord {
                class: a.effect.name().into(),
                channel: a.channel,
                parameters: specs.iter().map(|s| (s.name.to_string(), selected.parameters[s.name].clone())).collect(),
                intervals: own.to_vec(),
                delta_bic: stage.delta_bic_vs_previous,
                error_after: stage.error,
            }
        })
        .collect()
}

/// `calibrated.json`: the model core's parameters with every accepted body effect, and the
/// measurement chain's effects (not part of the FMU) with their channels.
fn calibrated_json(subject: &crate::models::seated_human::SeatedHumanParameters, class: &str, selected: &Candidate, effects: &[EffectRecord]) -> serde_json::Value {
    let core = model::core_parameters(subject, &selected.effects, &selected.values);
    let chain: Vec<serde_json::Value> = effects
        .iter()
        .filter(|e| model::Effect::from_name(&e.class).is_some_and(|c| c.is_measurement()))
        .map(|e| serde_json::json!({"effect": e.class, "channel": e.channel, "parameters": e.parameters}))
        .collect();
    let cushion = effects.iter().find(|e| e.class == model::Effect::SeatContactCompliance.name()).map(|e| serde_json::json!(e.parameters));
    serde_json::json!({
        "format": "seated-human-calibration/1",
        "effect_class": class,
        "effects": effects.iter().map(|e| serde_json::json!({"class": e.class, "channel": e.channel, "parameters": e.parameters})).collect::<Vec<_>>(),
        "parameters": core,
        "measurement_model": if chain.is_empty() { serde_json::Value::Null } else { serde_json::json!(chain) },
        "seat_cushion": cushion.unwrap_or(serde_json::Value::Null),
    })
}

/// The decision: (class, decision keyword, the final model, one sentence).
fn decide(base: &Candidate, found: &Search, noise: f64, residual_before: &ResidualAnalysis) -> (String, &'static str, Candidate, String) {
    let e_b = base.error;
    if at_noise_level(e_b, noise) && found.accepted.is_empty() {
        let tried = if found.candidates.is_empty() { String::new() } else { format!(" No candidate meets the acceptance rule (best: {}, ΔBIC {:+.1}).", found.candidates[0].name, found.candidates[0].delta_bic_vs_previous) };
        return ("none".into(), "none", base.clone(), format!("The base fit's error {e_b:.4} is at the noise level ({noise:.4}): nothing is added.{tried}"));
    }
    let last = found.accepted.last().filter(|c| at_noise_level(c.error, noise) || excess(c.error, noise) <= FINAL_SHARE_LEFT * excess(e_b, noise));
    let Some(last) = last else {
        let why = match (found.accepted.last(), found.candidates.first()) {
            (Some(c), _) => format!("the best set, {}, reaches {:.4}, which leaves more than {:.0} % of the residual power above noise", c.name, c.error, 100.0 * FINAL_SHARE_LEFT),
            (None, Some(c)) => format!("the best candidate, {}, reaches {:.4} (ΔBIC {:+.1}){}", c.name, c.error, c.delta_bic_vs_previous, c.rejected.as_ref().map(|r| format!("; {r}")).unwrap_or_default()),
            (None, None) => "no candidate could be fitted".into(),
        };
        return ("unexplained".into(), "unexplained", base.clone(), format!("No effect of the library explains the residual: {why}. Residual: {}.", residual_before.largest_misfit));
    };
    let removed = 100.0 * (1.0 - excess(last.error, noise) / excess(e_b, noise));
    let class = last.effects[0].effect.name().to_string();
    let mut reason = format!("{} lower{} BIC by {:.1} and remove{} {removed:.0} % of the residual power above noise (error {e_b:.4} → {:.4}, noise {noise:.4}).", last.name, if last.effects.len() == 1 { "s" } else { "" }, -(last.bic - base.bic), if last.effects.len() == 1 { "s" } else { "" }, last.error);
    if found.alternatives.is_empty() {
        return (class, "accepted", last.clone(), reason);
    }
    for a in &found.alternatives {
        reason += &format!(" Ambiguous: {} fits within ΔBIC {:.1} of {}; {} would tell them apart.", a.alternative, a.delta_bic, a.chosen, a.tell_apart);
    }
    (class, "ambiguous", last.clone(), reason)
}

/// The whole loop. `progress(step, total, message)` is called as it goes.
pub fn calibrate(ds: &data::Dataset, o: &Options, progress: &mut dyn FnMut(usize, usize, &str)) -> Result<Outcome, CalibrationError> {
    let t0 = std::time::Instant::now();
    let subject = model::subject_model(ds.subject.mass_kg, ds.subject.height_m, &ds.subject.posture, ds.subject.feet_on_seat)?;
    let (records, mut notes) = prepare(ds, o)?;
    let total = MAX_EFFECTS + 1;
    progress(0, total, "base fit");
    let norms = channel_norms(&records);
    let continuous_base = fit::fit(&subject, &[], &records, &fit::Start::default(), o).ok_or_else(|| CalibrationError::Model("base fit failed".into()))?;
    let noise = analyse_residual(&records, &continuous_base.predictions).noise_error;
    let (records, mut base, drive_timing, timing_note) = choose_timing(&subject, records, continuous_base, noise, o);
    notes.extend(timing_note);
    let residual_before = analyse_residual(&records, &base.predictions);
    let start: Vec<f64> = model::base_params().iter().map(|s| s.start).collect();
    let default_prediction = model::with_estimator_bias(&subject, &[], &start, &records)
        .and_then(|biased| model::predict(&subject, &[], &start, &biased))
        .ok_or_else(|| CalibrationError::Model("the default model could not be evaluated".into()))?;
    let error_default = residual_vector(&records, &default_prediction, &norms).iter().map(|v| v * v).sum::<f64>().sqrt();
    let found = if within_random_error(base.error, noise) {
        Search { accepted: Vec::new(), alternatives: Vec::new(), candidates: Vec::new() }
    } else {
        search(&subject, &records, &base, &eligible(&records, &residual_before, o), noise, o, progress)
    };
    progress(total, total, "selection");
    base.delta_bic_vs_base = 0.0;
    let mut candidates = found.candidates.clone();
    for c in &mut candidates {
        c.delta_bic_vs_base = c.bic - base.bic;
    }
    let (class, decision, selected, reason) = decide(&base, &found, noise, &residual_before);
    // Posterior weight from BIC of the final model among its rivals: the model it was
    // fitted on top of and every candidate of its stage (the base and stage 1 for `none`).
    let stage = selected.effects.len().max(1);
    let before = found.accepted.get(stage.wrapping_sub(2)).map_or(base.bic, |c| c.bic);
    let rivals: Vec<f64> = std::iter::once(before).chain(candidates.iter().filter(|c| c.stage == stage && c.rejected.is_none()).map(|c| c.bic)).collect();
    let min_bic = rivals.iter().copied().fold(f64::INFINITY, f64::min);
    let weight = |b: f64| (-(b - min_bic) / 2.0).exp();
    let wsum: f64 = rivals.iter().map(|b| weight(*b)).sum();
    let confidence = if decision == "unexplained" { 0.0 } else { (weight(selected.bic) / wsum).min(1.0) };
    let residual_after = analyse_residual(&records, &selected.predictions);
    let effects = if decision == "none" || decision == "unexplained" { Vec::new() } else { effect_records(&selected, &found.accepted) };
    let base_parameters = model::base_params().iter().map(|s| (s.name.to_string(), selected.parameters[s.name].clone())).collect();
    let calibrated = calibrated_json(&subject, &class, &selected, &effects);
    let residual = serde_json::json!({
        "where": residual_before.largest_misfit,
        "how_large": base.error,
        "bands_before": residual_before.bands,
        "bands_after": residual_after.bands,
    });
    let band_correlation = fit::band_correlation(&residual_vector(&records, &selected.predictions, &norms));
    let summary = Summary {
        metric: METRIC.into(),
        error_default,
        error_before: base.error,
        error_after: selected.error,
        noise_error: noise,
        effect_parameters: effects.first().map(|e| e.parameters.clone()).unwrap_or_default(),
        effect_class: class,
        drive_timing,
        effects,
        confidence,
        confidence_basis: "BIC posterior weight exp(-BIC/2) of the final model normalised over the model it was fitted on top of and every non-rejected candidate of its stage".into(),
        decision: decision.into(),
        reason,
        alternatives: if decision == "ambiguous" { found.alternatives.clone() } else { Vec::new() },
        base_parameters,
        intervals: selected.intervals.clone(),
        interval_method: INTERVAL_METHOD.into(),
        band_correlation,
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
