//! ISO 2631-5:2018 compressive dose of the lumbar spine (method of clause 5, as given in
//! `tests/data/README.md`):
//!
//! H(s) = (1 + 2·0.35·s/34 + (s/34)²) / Πₖ (1 + 2ζₖ s/ωₖ + (s/ωₖ)²),
//! (ωₖ [rad/s], ζₖ) = (31, 0.21), (230, 0.88), (260, 0.80), (320, 0.40), (380, 0.75), (420, 0.65);
//!
//! D_z = 1.07·(Σ A⁶_{z,i})^{1/6} over the positive peaks of the response between zero
//! crossings; D_zd = D_z·(t_d/t_m)^{1/6}; S_d = m_z·D_zd; S_stat = m_z·9.81;
//! S_u,i = 6.75 − S_age·(b + i); R = [Σᵢ₌₀ⁿ⁻¹ (S_d·N^{1/6}/(S_u,i − S_stat))⁶]^{1/6};
//! P = 1 − exp(−(R/α)^β).
//!
//! The same dose from a model's own L5/S1 compression force F(t): the force is turned
//! into an equivalent acceleration A_eq = g·(F − F_static)/F_static (the static force
//! stands for 1 g on the supported body) and its positive peaks between zero crossings
//! enter the same D_z formula, without the clause-5 filter (the model is the filter).

use super::weighting::{AnalogueSection, Biquad};

type Complex64 = nalgebra::Complex<f64>;

/// Denominator sections (ωₖ [rad/s], ζₖ).
pub const POLES: [(f64, f64); 6] = [(31.0, 0.21), (230.0, 0.88), (260.0, 0.80), (320.0, 0.40), (380.0, 0.75), (420.0, 0.65)];
/// Numerator (ω [rad/s], ζ).
pub const ZERO: (f64, f64) = (34.0, 0.35);

fn sections() -> Vec<AnalogueSection> {
    POLES
        .iter()
        .enumerate()
        .map(|(i, &(w, z))| {
            let b = if i == 0 { [1.0 / (ZERO.0 * ZERO.0), 2.0 * ZERO.1 / ZERO.0, 1.0] } else { [0.0, 0.0, 1.0] };
            AnalogueSection { b, a: [1.0 / (w * w), 2.0 * z / w, 1.0], warp: w, low_pass: false }
        })
        .collect()
}

/// Analogue H(j2πf).
pub fn response(frequency_hz: f64) -> Complex64 {
    let s = Complex64::new(0.0, 2.0 * std::f64::consts::PI * frequency_hz);
    sections().iter().map(|x| x.eval(s)).product()
}

/// The clause-5 lumbar response to a seat acceleration sampled at `fs` (from rest).
pub fn lumbar_response(seat_az: &[f64], fs: f64) -> Vec<f64> {
    let mut biquads: Vec<Biquad> = sections().iter().map(|s| Biquad::bilinear(s, fs)).collect();
    seat_az.iter().map(|&x| biquads.iter_mut().fold(x, |v, b| b.process(v))).collect()
}

/// Positive peaks between zero crossings: the largest positive value of each stretch
/// where the signal is positive.
pub fn positive_peaks(signal: &[f64]) -> Vec<f64> {
    let mut peaks = Vec::new();
    let mut current: Option<f64> = None;
    for &x in signal {
        if x > 0.0 {
            current = Some(current.map_or(x, |m: f64| m.max(x)));
        } else if let Some(m) = current.take() {
            peaks.push(m);
        }
    }
    peaks.extend(current);
    peaks
}

/// D_z = 1.07·(Σ Aᵢ⁶)^{1/6} [m/s²].
pub fn dose_from_peaks(peaks: &[f64]) -> f64 {
    1.07 * peaks.iter().map(|a| a.powi(6)).sum::<f64>().powf(1.0 / 6.0)
}

/// D_z of a seat acceleration signal through the clause-5 response.
pub fn dose(seat_az: &[f64], fs: f64) -> f64 {
    dose_from_peaks(&positive_peaks(&lumbar_response(seat_az, fs)))
}

/// D_z from a model's L5/S1 compression force (module documentation).
pub fn dose_from_force(force: &[f64], static_force: f64) -> f64 {
    let a: Vec<f64> = force.iter().map(|f| 9.81 * (f - static_force) / static_force).collect();
    dose_from_peaks(&positive_peaks(&a))
}

/// Daily dose D_zd = D_z·(t_d/t_m)^{1/6}.
pub fn daily_dose(dz: f64, measured_s: f64, daily_s: f64) -> f64 {
    dz * (daily_s / measured_s).powf(1.0 / 6.0)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Sex {
    Male,
    Female,
}

/// The population constants of clause 5 / Annex C.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Population {
    /// m_z [MPa/(m/s²)].
    pub m_z: f64,
    /// S_age [MPa/year].
    pub s_age: f64,
    /// Weibull (α, β) of P.
    pub alpha: f64,
    pub beta: f64,
}

impl Population {
    pub fn of(sex: Sex) -> Population {
        match sex {
            Sex::Male => Population { m_z: 0.029, s_age: 0.052, alpha: 1.613, beta: 2.799 },
            Sex::Female => Population { m_z: 0.025, s_age: 0.039, alpha: 0.959, beta: 3.709 },
        }
    }
}

/// Result of the risk assessment.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Risk {
    /// Daily compressive stress dose S_d [MPa].
    pub s_d: f64,
    pub r: f64,
    /// Probability of an adverse health effect, 0 … 1.
    pub p: f64,
}

/// S_d, R and P for a daily dose D_zd, `days_per_year` exposures per year, from age
/// `start_age` (= b) for `years` (= n) years; year i = 0 … n−1 has S_u,i = 6.75 − S_age·(b+i)
/// (this indexing reproduces the worked example: R = 1.22, P = 37 %).
pub fn risk(dzd: f64, population: Population, days_per_year: f64, start_age: f64, years: u32) -> Risk {
    let s_d = population.m_z * dzd;
    let s_stat = population.m_z * 9.81;
    let sum: f64 = (0..years)
        .map(|i| {
            let s_u = 6.75 - population.s_age * (start_age + i as f64);
            (s_d * days_per_year.powf(1.0 / 6.0) / (s_u - s_stat)).powi(6)
        })
        .sum();
    let r = sum.powf(1.0 / 6.0);
    let p = 1.0 - (-(r / population.alpha).powf(population.beta)).exp();
    Risk { s_d, r, p }
}
