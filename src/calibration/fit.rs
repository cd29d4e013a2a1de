//! Nested fits of the base model with a list of effects, and the 95 % intervals of their
//! parameters (docs/calibration.md, "Metric and fit" and "Uncertainty").

use super::lm;
use super::model::{self, Applied, BaseParameter, Measured, ParamSpec, Prediction};
use super::{channel_norms, residual_vector, Options};
use crate::models::seated_human::SeatedHumanParameters;
use serde::Serialize;

/// The 95 % interval of one fitted parameter (see [`intervals`]).
#[derive(Debug, Clone, Serialize)]
pub struct Interval {
    pub name: String,
    pub unit: String,
    pub value: f64,
    /// Ends of the 95 % interval; `null` when the parameter was held (not fitted).
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    /// The fit ended on (within 0.1 % of the range of) a bound of the parameter.
    pub at_bound: bool,
    /// The value at which the element is absent ([`ParamSpec::null`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub null: Option<f64>,
    /// The interval contains the null value: the data do not show the element.
    pub null_in_interval: bool,
    /// Held at its null value or at the previous fit's value instead of fitted.
    pub held: bool,
}

/// One fitted model: the base with `effects`.
#[derive(Debug, Clone, Serialize)]
pub struct Candidate {
    /// The effects' labels joined by " + " (`class` or `class@channel`), `base` for none.
    pub name: String,
    pub effects: Vec<Applied>,
    pub error: f64,
    pub bic: f64,
    pub delta_bic_vs_base: f64,
    /// Against the model the candidate was fitted on top of (the previous stage's).
    pub delta_bic_vs_previous: f64,
    /// 1 for a single effect on the base, 2 for a second on top of the first, …
    pub stage: usize,
    pub parameters: serde_json::Map<String, serde_json::Value>,
    pub intervals: Vec<Interval>,
    /// Why the candidate cannot be accepted, if it cannot (an effect parameter's interval
    /// contains its null value).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rejected: Option<String>,
    /// Wall time of this candidate's fit [s] (the candidates are fitted side by side, so on
    /// fewer cores than candidates this includes waiting for a core).
    pub runtime_s: f64,
    #[serde(skip)]
    pub values: Vec<f64>,
    #[serde(skip)]
    pub predictions: Vec<Vec<Prediction>>,
}

impl Candidate {
    /// The last effect of the list (the one this candidate added).
    pub fn added(&self) -> Option<Applied> {
        self.effects.last().copied()
    }
}

/// Change of the estimator bias (normalised like the metric) below which a fit is not
/// refined with the bias at its optimum.
const BIAS_CHANGE_TOLERANCE: f64 = 2.0e-3;

/// What a fit starts from and holds.
#[derive(Debug, Clone, Default)]
pub struct Start {
    /// Values of the first parameters (the base's and the already accepted effects'); the
    /// rest start from their defaults and a grid over their range.
    pub values: Vec<f64>,
    /// Parameters held at their start value.
    pub held: Vec<usize>,
}

/// Fit the base model with `effects` to the records: the model is compared as each record's
/// estimator sees it ([`model::with_estimator_bias`]), with the bias of the start values
/// first, then (when the optimum moved it by more than [`BIAS_CHANGE_TOLERANCE`]) refined
/// from the optimum with the bias there. A parameter of the last effect other than its
/// first whose interval contains its null value is then held there and the fit repeated;
/// the candidate is marked rejected when the first parameter's interval contains its null.
pub fn fit(subject: &SeatedHumanParameters, effects: &[Applied], records: &[Measured], start: &Start, o: &Options) -> Option<Candidate> {
    let started = std::time::Instant::now();
    let mut best = fit_biased(subject, effects, records, start, o)?;
    let new_from = start.values.len().max(model::BASE_PARAMETERS);
    if let Some(extra) = best.intervals.iter().enumerate().skip(new_from + 1).find(|(_, i)| i.null_in_interval && !i.held).map(|(k, _)| k) {
        let specs = model::all_params(effects);
        let mut values = best.values.clone();
        values[extra] = specs[extra].null.unwrap_or(values[extra]);
        let mut held = start.held.clone();
        held.push(extra);
        if let Some(refit) = fit_biased(subject, effects, records, &Start { values, held }, o) {
            best = refit;
        }
    }
    if let Some(first) = best.intervals.get(new_from).filter(|i| i.null_in_interval && effects.len() > 0) {
        best.rejected = Some(format!("the 95 % interval of {} ({}–{} {}) contains its null value {}", first.name, fmt(first.lower), fmt(first.upper), first.unit, fmt(first.null)));
    }
    best.runtime_s = started.elapsed().as_secs_f64();
    Some(best)
}

fn fmt(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.4}"))
}

/// [`fit`] without the null check: the biased fit and its refinement.
fn fit_biased(subject: &SeatedHumanParameters, effects: &[Applied], records: &[Measured], start: &Start, o: &Options) -> Option<Candidate> {
    let mut values: Vec<f64> = model::all_params(effects).iter().map(|s| s.start).collect();
    values[..start.values.len()].copy_from_slice(&start.values);
    let biased = model::with_estimator_bias(subject, effects, &values, records)?;
    let first = fit_once(subject, effects, &biased, start, o, false)?;
    let rebiased = model::with_estimator_bias(subject, effects, &first.values, records)?;
    let norms = channel_norms(records);
    let norm = |name: &str| norms.iter().find(|(n, _)| n == name).map_or(f64::INFINITY, |(_, v)| *v);
    let (am, sth) = (norm("apparent_mass"), norm("sth"));
    let change: f64 = biased
        .iter()
        .zip(&rebiased)
        .flat_map(|(a, b)| a.estimator_bias.iter().zip(&b.estimator_bias).map(|(p, q)| ((p.0 - q.0) / am).norm_sqr() + ((p.1 - q.1) / sth).norm_sqr()))
        .sum();
    let (mut best, records) = if change.sqrt() > BIAS_CHANGE_TOLERANCE {
        let refine = Start { values: first.values.clone(), held: start.held.clone() };
        (fit_once(subject, effects, &rebiased, &refine, o, true)?, rebiased)
    } else {
        (first, biased)
    };
    // Intervals of the final pass only (a first pass that is refined would waste them).
    best.intervals = intervals_at(subject, effects, &records, &best.values, &start.held)?;
    Some(best)
}

/// The parameters a fit moves: all but the held ones. With a nonlinear (time-domain)
/// effect every evaluation simulates every record twice, so only what the tissue law trades
/// against moves among the base parameters: the pelvis–seat stiffness scale and the damping
/// of the first vertical mode (an equivalent-linear fit across levels broadens it); the
/// disc stiffness and the second mode's damping stay at the start.
fn free_parameters(effects: &[Applied], held: &[usize]) -> Vec<usize> {
    let n = model::all_params(effects).len();
    let time_domain = effects.iter().any(|a| a.effect.is_time_domain());
    let traded = [BaseParameter::PelvisSeatStiffnessScale.index(), BaseParameter::DampingRatioVertical1.index()];
    (0..n).filter(|k| !held.contains(k) && (!time_domain || *k >= model::BASE_PARAMETERS || traded.contains(k))).collect()
}

/// Starts of the fit in unit coordinates: the start values; for a new effect's parameters
/// also a grid of 0.2, 0.5, 0.8 of their range (those marked `grid`); for a new nonlinear
/// effect the best of a grid of its softening β instead (see [`tissue_law_start`]).
fn starts(subject: &SeatedHumanParameters, effects: &[Applied], records: &[Measured], start: &Start, res: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>) -> Option<Vec<Vec<f64>>> {
    let specs = model::all_params(effects);
    let mut u0: Vec<f64> = specs.iter().map(|s| s.to_unit(s.start)).collect();
    for (k, v) in start.values.iter().enumerate() {
        u0[k] = specs[k].to_unit(*v);
    }
    let new: Vec<usize> = (start.values.len().max(model::BASE_PARAMETERS)..specs.len()).filter(|k| !start.held.contains(k)).collect();
    if new.is_empty() {
        return Some(vec![u0]);
    }
    if effects.last().is_some_and(|a| a.effect.is_time_domain()) {
        return Some(vec![tissue_law_start(subject, effects, records, &u0, new[0], res)?]);
    }
    let gridded: Vec<usize> = new.iter().copied().filter(|&k| specs[k].grid).collect();
    let fracs = [0.2, 0.5, 0.8];
    let mut out = vec![u0.clone()];
    for index in 0..fracs.len().pow(gridded.len() as u32) {
        let mut u = u0.clone();
        let mut rest = index;
        for &k in &gridded {
            u[k] = fracs[rest % fracs.len()];
            rest /= fracs.len();
        }
        out.push(u);
    }
    Some(out)
}

/// Start of a new tissue law (softening β at index `beta`): the best of a grid of β
/// (−150, 30, 100, 300, 1000 1/m), the pelvis–seat stiffness scale raised so that the
/// secant stiffness at the records' typical deflection ē stays that of the start
/// (k₀/(1 + 0.8 β ē), 0.8 = E|e|/σ of a Gaussian).
fn tissue_law_start(subject: &SeatedHumanParameters, effects: &[Applied], records: &[Measured], u0: &[f64], beta: usize, res: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>) -> Option<Vec<f64>> {
    let specs = model::all_params(effects);
    let values: Vec<f64> = specs.iter().zip(u0).map(|(s, u)| s.from_unit(*u)).collect();
    let linear = model::core_parameters(subject, &effects[..effects.len() - 1], &values[..beta]);
    let deflections: Vec<f64> = records.iter().filter_map(|r| r.time_series.as_ref()).filter_map(|d| model::pelvis_deflection_rms_m(&linear, d)).collect();
    if deflections.is_empty() {
        return None;
    }
    let typical = (deflections.iter().map(|e| e.max(1e-9).ln()).sum::<f64>() / deflections.len() as f64).exp();
    let mut cost = |u: &[f64]| res(u).map(|r| r.iter().map(|v| v * v).sum::<f64>());
    let mut best = (cost(u0).unwrap_or(f64::INFINITY), u0.to_vec());
    for b in [-150.0, 30.0, 100.0, 300.0, 1000.0] {
        let mut u = u0.to_vec();
        let secant = 1.0 + 0.8 * f64::abs(b) * typical;
        let k = BaseParameter::PelvisSeatStiffnessScale.index();
        let scale = values[k] * if b > 0.0 { secant } else { 1.0 / secant };
        u[k] = specs[k].to_unit(scale);
        u[beta] = specs[beta].to_unit(b);
        if let Some(c) = cost(&u) {
            if c < best.0 {
                best = (c, u);
            }
        }
    }
    Some(best.1)
}

/// One fit with the records' estimator bias fixed. `refine`: a single start at the start
/// values with at most 10 iterations.
fn fit_once(subject: &SeatedHumanParameters, effects: &[Applied], records: &[Measured], start: &Start, o: &Options, refine: bool) -> Option<Candidate> {
    let started = std::time::Instant::now();
    let specs: Vec<ParamSpec> = model::all_params(effects);
    let norms = channel_norms(records);
    let to_values = |u: &[f64]| -> Vec<f64> { specs.iter().zip(u).map(|(s, u)| s.from_unit(*u)).collect() };
    let mut res = |u: &[f64]| -> Option<Vec<f64>> {
        let pred = model::predict(subject, effects, &to_values(u), records)?;
        Some(residual_vector(records, &pred, &norms))
    };
    let time_domain = effects.iter().any(|a| a.effect.is_time_domain());
    let starts = if refine { vec![specs.iter().zip(&start.values).map(|(s, v)| s.to_unit(*v)).collect()] } else { starts(subject, effects, records, start, &mut res)? };
    let max_iterations = if refine || time_domain { o.max_iterations.min(10) } else { o.max_iterations };
    let free = free_parameters(effects, &start.held);
    let expand = |s: &[f64], free_values: &[f64]| -> Vec<f64> {
        let mut u = s.to_vec();
        for (&i, &v) in free.iter().zip(free_values) {
            u[i] = v;
        }
        u
    };
    let mut best: Option<(f64, Vec<f64>)> = None;
    // Every start runs to convergence: the cost at a start, or after a few iterations,
    // did not tell the basin of the optimum (tried: the cushion's fit then missed it).
    for s in &starts {
        let v0: Vec<f64> = free.iter().map(|&i| s[i]).collect();
        if let Some(r) = lm::minimise(&mut |v: &[f64]| res(&expand(s, v)), &v0, max_iterations) {
            if best.as_ref().map_or(true, |b| r.cost < b.0) {
                best = Some((r.cost, expand(s, &r.u)));
            }
        }
    }
    let (_, u) = best?;
    let values = to_values(&u);
    let predictions = model::predict(subject, effects, &values, records)?;
    let rv = residual_vector(records, &predictions, &norms);
    let rss: f64 = rv.iter().map(|v| v * v).sum();
    let n = rv.len() as f64;
    let k = (specs.len() - start.held.len()) as f64;
    let parameters = specs.iter().zip(&values).map(|(s, v)| (s.name.to_string(), serde_json::json!(v))).collect();
    let name = if effects.is_empty() { "base".to_string() } else { effects.iter().map(|a| a.label()).collect::<Vec<_>>().join(" + ") };
    Some(Candidate {
        name,
        effects: effects.to_vec(),
        error: rss.sqrt(),
        bic: n * (rss / n).max(1e-300).ln() + k * n.ln(),
        delta_bic_vs_base: 0.0,
        delta_bic_vs_previous: 0.0,
        stage: effects.len(),
        parameters,
        intervals: Vec::new(),
        rejected: None,
        runtime_s: started.elapsed().as_secs_f64(),
        values,
        predictions,
    })
}

/// [`intervals`] of the model with `effects` at `values` (the records' bias fixed).
fn intervals_at(subject: &SeatedHumanParameters, effects: &[Applied], records: &[Measured], values: &[f64], held: &[usize]) -> Option<Vec<Interval>> {
    let specs = model::all_params(effects);
    let norms = channel_norms(records);
    let u: Vec<f64> = specs.iter().zip(values).map(|(s, v)| s.to_unit(*v)).collect();
    let free = free_parameters(effects, held);
    let rv = residual_vector(records, &model::predict(subject, effects, values, records)?, &norms);
    let mut res = |free_u: &[f64]| -> Option<Vec<f64>> {
        let mut w = u.clone();
        for (&i, &v) in free.iter().zip(free_u) {
            w[i] = v;
        }
        let v: Vec<f64> = specs.iter().zip(&w).map(|(s, u)| s.from_unit(*u)).collect();
        Some(residual_vector(records, &model::predict(subject, effects, &v, records)?, &norms))
    };
    intervals(&specs, &u, &free, held, &rv, &mut res)
}

/// Lag-1 correlation of the complex residual along the frequency bands (the residual
/// vector holds real and imaginary parts per band): Re Σ r_i r̄_{i+1} / Σ|r_i|², in [0, 0.95].
pub fn band_correlation(residual: &[f64]) -> f64 {
    let z: Vec<(f64, f64)> = residual.chunks(2).map(|c| (c[0], *c.get(1).unwrap_or(&0.0))).collect();
    let power: f64 = z.iter().map(|(a, b)| a * a + b * b).sum();
    let lag: f64 = z.windows(2).map(|w| w[0].0 * w[1].0 + w[0].1 * w[1].1).sum();
    if power <= 0.0 {
        return 0.0;
    }
    (lag / power).clamp(0.0, 0.95)
}

/// 95 % intervals from the Jacobian J at the optimum (unit coordinates u): covariance
/// s²(JᵀJ)⁻¹ with s² = RSS/(N − k), times (1 + ρ)/(1 − ρ) for the correlation ρ of
/// neighbouring bands ([`band_correlation`]: N correlated residuals carry the information
/// of N(1 − ρ)/(1 + ρ) independent ones); u ± 1.96σ mapped to the parameter's scale.
/// Parameters not in `free` are reported as held.
fn intervals(specs: &[ParamSpec], u: &[f64], free: &[usize], held: &[usize], rv: &[f64], res: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>) -> Option<Vec<Interval>> {
    let free_u: Vec<f64> = free.iter().map(|&i| u[i]).collect();
    let j = lm::jacobian(res, &free_u, rv)?;
    let (n, k) = (rv.len() as f64, free.len() as f64);
    let rho = band_correlation(rv);
    let s2 = rv.iter().map(|v| v * v).sum::<f64>() / (n - k).max(1.0) * (1.0 + rho) / (1.0 - rho);
    let covariance = (j.transpose() * &j).try_inverse();
    Some(
        specs
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let value = s.from_unit(u[i]);
                let at_bound = u[i] <= 1e-3 || u[i] >= 1.0 - 1e-3;
                let sigma = free.iter().position(|&f| f == i).map(|p| covariance.as_ref().map_or(f64::INFINITY, |c| (c[(p, p)] * s2).max(0.0).sqrt()));
                let (lower, upper, null_in_interval) = match sigma {
                    Some(sigma) => {
                        let (lo, hi) = (u[i] - 1.96 * sigma, u[i] + 1.96 * sigma);
                        let contains = s.null.is_some_and(|null| (lo..=hi).contains(&s.to_unit(null)));
                        (Some(s.from_unit(lo)), Some(s.from_unit(hi)), contains)
                    }
                    None => (None, None, false),
                };
                Interval { name: s.name.into(), unit: s.unit.into(), value, lower, upper, at_bound, null: s.null, null_in_interval, held: held.contains(&i) || sigma.is_none() }
            })
            .collect(),
    )
}
