//! One assessment of a seated occupant's exposure, from the seat accelerations and the
//! occupant model's L5/S1 compression: ISO 2631-1 weighted values, EU 2002/44/EC daily
//! exposure, ISO 2631-5 dose from the seat acceleration and from the model's own force side
//! by side, and the crossing and rainflow counts of the disc force.

use super::counting::{class_boundary_crossings, rainflow, Cycle};
use super::iso2631_5::{self, Population, Risk, Sex};
use super::metrics::{self, DailyExposure, Summary};
use super::weighting::{weight, Weighting};

/// Exposure assumptions: daily duration and, for ISO 2631-5, the working life.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Exposure {
    pub daily_s: f64,
    pub days_per_year: f64,
    pub start_age: f64,
    pub years: u32,
}

impl Default for Exposure {
    /// 8 h a day, 240 days a year, from age 20 for 40 years.
    fn default() -> Self {
        Exposure { daily_s: 8.0 * 3600.0, days_per_year: 240.0, start_age: 20.0, years: 40 }
    }
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct Assessment {
    pub duration_s: f64,
    /// Wd-weighted fore-aft and Wk-weighted vertical seat acceleration.
    pub seat_x: Summary,
    pub seat_z: Summary,
    /// Vector sum of the weighted r.m.s. (kx = ky = 1.4, kz = 1; no lateral axis here).
    pub vector_sum_rms: f64,
    pub daily: DailyExposure,
    /// ISO 2631-5 D_z from the seat acceleration through the clause-5 response [m/s²].
    pub dz_seat: f64,
    /// The same dose from the model's L5/S1 compression (equivalent acceleration).
    pub dz_l5s1: f64,
    pub risk_seat: Risk,
    pub risk_l5s1: Risk,
    /// L5/S1 compression: class boundaries [N] and rising crossings per boundary (Pankoke et al., eq. 6).
    pub crossing_boundaries: Vec<f64>,
    pub crossings: Vec<usize>,
    /// Rainflow cycles of the L5/S1 compression.
    pub rainflow: Vec<Cycle>,
}

/// Assess signals sampled at `fs`: seat accelerations (m/s²) and the L5/S1 compression
/// force with its static value (N).
pub fn assess(fs: f64, seat_ax: &[f64], seat_az: &[f64], l5s1_fc: &[f64], l5s1_static: f64, exposure: Exposure) -> Assessment {
    let duration_s = seat_az.len() as f64 / fs;
    let seat_x = metrics::summary(&weight(Weighting::Wd, seat_ax, fs), fs);
    let seat_z = metrics::summary(&weight(Weighting::Wk, seat_az, fs), fs);
    let vector_sum_rms = metrics::vector_sum([seat_x.rms, 0.0, seat_z.rms], metrics::K_HEALTH);
    let daily = metrics::daily_exposure([seat_x.rms, 0.0, seat_z.rms], [seat_x.vdv, 0.0, seat_z.vdv], duration_s, exposure.daily_s);
    let dz_seat = iso2631_5::dose(seat_az, fs);
    let dz_l5s1 = iso2631_5::dose_from_force(l5s1_fc, l5s1_static);
    let risk = |dz: f64| {
        let dzd = iso2631_5::daily_dose(dz, duration_s, exposure.daily_s);
        iso2631_5::risk(dzd, Population::of(Sex::Male), exposure.days_per_year, exposure.start_age, exposure.years)
    };
    let (crossing_boundaries, crossings) = class_boundary_crossings(l5s1_fc, 10);
    Assessment {
        duration_s,
        seat_x,
        seat_z,
        vector_sum_rms,
        daily,
        dz_seat,
        dz_l5s1,
        risk_seat: risk(dz_seat),
        risk_l5s1: risk(dz_l5s1),
        crossing_boundaries,
        crossings,
        rainflow: rainflow(l5s1_fc),
    }
}
