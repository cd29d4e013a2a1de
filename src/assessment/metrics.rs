//! ISO 2631-1:1997 evaluation quantities and EU Directive 2002/44/EC exposure values.

/// EU 2002/44/EC whole-body daily exposure action and limit values, A(8) [m/s²].
pub const A8_ACTION: f64 = 0.5;
pub const A8_LIMIT: f64 = 1.15;
/// EU 2002/44/EC VDV action and limit values [m/s^1.75].
pub const VDV_ACTION: f64 = 9.1;
pub const VDV_LIMIT: f64 = 21.0;
/// Multiplying factors of ISO 2631-1 §7.2.3 (health, seated): kx = ky = 1.4, kz = 1.
pub const K_HEALTH: [f64; 3] = [1.4, 1.4, 1.0];
/// Reference duration of A(8) [s].
pub const EIGHT_HOURS_S: f64 = 8.0 * 3600.0;

/// r.m.s. of a signal (ISO 2631-1 equation 1, the mean over the samples).
pub fn rms(a: &[f64]) -> f64 {
    if a.is_empty() {
        return 0.0;
    }
    (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt()
}

/// Running r.m.s. with linear integration over `window_s` (ISO 2631-1 equation 2) at every
/// sample from the first full window on (one value, the overall r.m.s., when the signal is
/// shorter than the window).
pub fn running_rms(a: &[f64], fs: f64, window_s: f64) -> Vec<f64> {
    let n = ((window_s * fs).round() as usize).max(1);
    if a.len() < n {
        return vec![rms(a)];
    }
    let mut out = Vec::with_capacity(a.len() - n + 1);
    let mut sum: f64 = a[..n].iter().map(|x| x * x).sum();
    out.push((sum / n as f64).max(0.0).sqrt());
    for i in n..a.len() {
        sum += a[i] * a[i] - a[i - n] * a[i - n];
        out.push((sum / n as f64).max(0.0).sqrt());
    }
    out
}

/// Maximum transient vibration value: the largest 1 s running r.m.s. (ISO 2631-1 eq. 3).
pub fn mtvv(a: &[f64], fs: f64) -> f64 {
    running_rms(a, fs, 1.0).into_iter().fold(0.0, f64::max)
}

/// Vibration dose value (∫ a⁴ dt)^¼ [m/s^1.75] (ISO 2631-1 equation 5).
pub fn vdv(a: &[f64], fs: f64) -> f64 {
    (a.iter().map(|x| x.powi(4)).sum::<f64>() / fs).powf(0.25)
}

/// Crest factor: peak modulus over r.m.s.
pub fn crest_factor(a: &[f64]) -> f64 {
    let peak = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    peak / rms(a)
}

/// Vector sum √(Σ kᵢ² aᵢ²) of per-axis values (ISO 2631-1 equation 10).
pub fn vector_sum(values: [f64; 3], k: [f64; 3]) -> f64 {
    values.iter().zip(k).map(|(a, k)| (k * a).powi(2)).sum::<f64>().sqrt()
}

/// Summary of one weighted acceleration signal.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Summary {
    pub rms: f64,
    pub mtvv: f64,
    pub vdv: f64,
    pub crest_factor: f64,
    pub peak: f64,
}

pub fn summary(weighted: &[f64], fs: f64) -> Summary {
    Summary {
        rms: rms(weighted),
        mtvv: mtvv(weighted, fs),
        vdv: vdv(weighted, fs),
        crest_factor: crest_factor(weighted),
        peak: weighted.iter().fold(0.0f64, |m, x| m.max(x.abs())),
    }
}

/// Where an exposure stands against the Directive's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum ExposureLevel {
    BelowAction,
    AboveAction,
    AboveLimit,
}

fn level(value: f64, action: f64, limit: f64) -> ExposureLevel {
    if value > limit {
        ExposureLevel::AboveLimit
    } else if value > action {
        ExposureLevel::AboveAction
    } else {
        ExposureLevel::BelowAction
    }
}

/// Daily exposure by EU 2002/44/EC, from per-axis weighted r.m.s. and VDV measured over
/// `measured_s`, for a daily exposure of `exposure_s`: A(8) is the highest of
/// 1.4·a_wx, 1.4·a_wy, a_wz scaled by √(T/8 h); the daily VDV the highest of 1.4·VDV_x,
/// 1.4·VDV_y, VDV_z scaled by (T/T_meas)^¼.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DailyExposure {
    pub a8: f64,
    pub vdv: f64,
    pub a8_level: ExposureLevel,
    pub vdv_level: ExposureLevel,
}

pub fn daily_exposure(rms_xyz: [f64; 3], vdv_xyz: [f64; 3], measured_s: f64, exposure_s: f64) -> DailyExposure {
    let worst = |v: [f64; 3]| v.iter().zip(K_HEALTH).map(|(a, k)| k * a).fold(0.0, f64::max);
    let a8 = worst(rms_xyz) * (exposure_s / EIGHT_HOURS_S).sqrt();
    let vdv = worst(vdv_xyz) * (exposure_s / measured_s).powf(0.25);
    DailyExposure { a8, vdv, a8_level: level(a8, A8_ACTION, A8_LIMIT), vdv_level: level(vdv, VDV_ACTION, VDV_LIMIT) }
}
