//! Parameter sweeps of the coupled occupant and vehicle (Gągorowski: seat stiffness
//! 7–24 kN/m at c = 980 N·s/m), run locally on worker threads, one tidy table out.
//!
//! Each point is a co-simulation ([`super::coupled::cosimulate`], the same models the
//! FMUs serve) at communication step `step_s` (1 ms: coupling error ≈ 1.6 % on the seat
//! acceleration, see docs/coupling.md) over `duration_s`, assessed with
//! [`crate::assessment::report::assess`]; the first `settle_s` seconds (road fade-in) are
//! left out of the assessment.

use super::coupled::cosimulate;
use super::StudyError;
use crate::cosim::ModelError;
use crate::models::seat_vehicle::SeatVehicleParameters;
use crate::assessment::report::{assess, Exposure};
use crate::assessment::{metrics, weight, Weighting};
use crate::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// One point of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    pub seat_stiffness: f64,
    pub seat_damping: f64,
    pub road_class: i32,
    pub speed: f64,
    pub body_mass: f64,
    pub body_height: f64,
    pub posture: Posture,
}

/// The full factorial grid of the given values.
pub fn grid(k: &[f64], c: &[f64], class: &[i32], speed: &[f64], mass: &[f64], height: &[f64], posture: &[Posture]) -> Vec<Point> {
    let mut points = Vec::new();
    for &posture in posture {
        for &body_height in height {
            for &body_mass in mass {
                for &road_class in class {
                    for &speed in speed {
                        for &seat_damping in c {
                            for &seat_stiffness in k {
                                points.push(Point { seat_stiffness, seat_damping, road_class, speed, body_mass, body_height, posture });
                            }
                        }
                    }
                }
            }
        }
    }
    points
}

/// Results of one point (weighted values in m/s², doses in m/s², forces in N).
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub point: Point,
    pub seat_awz: f64,
    pub seat_awx: f64,
    pub head_awz: f64,
    pub head_awx: f64,
    pub torso_awz: f64,
    pub pelvis_awz: f64,
    pub seat_vdv_z: f64,
    pub a8: f64,
    pub l5s1_fc_dynamic_rms: f64,
    pub dz_seat: f64,
    pub dz_l5s1: f64,
    pub r_l5s1: f64,
}

pub const COLUMNS: [&str; 19] = [
    "seat_stiffness", "seat_damping", "road_class", "speed", "body_mass", "body_height", "posture", "seat_awz", "seat_awx",
    "head_awz", "head_awx", "torso_awz", "pelvis_awz", "seat_vdv_z", "a8", "l5s1_fc_dynamic_rms", "dz_seat", "dz_l5s1", "r_l5s1",
];

impl Row {
    pub fn csv(&self) -> String {
        let p = &self.point;
        format!(
            "{},{},{},{},{},{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.4},{:.4},{:.4},{:.5}",
            p.seat_stiffness, p.seat_damping, p.road_class, p.speed, p.body_mass, p.body_height, p.posture.name(), self.seat_awz,
            self.seat_awx, self.head_awz, self.head_awx, self.torso_awz, self.pelvis_awz, self.seat_vdv_z, self.a8,
            self.l5s1_fc_dynamic_rms, self.dz_seat, self.dz_l5s1, self.r_l5s1
        )
    }
}

/// Sweep settings.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    pub step_s: f64,
    pub duration_s: f64,
    pub settle_s: f64,
    pub threads: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { step_s: 1e-3, duration_s: 30.0, settle_s: 2.0, threads: std::thread::available_parallelism().map_or(1, |n| n.get()) }
    }
}

/// Runs one point.
pub fn run_point(point: &Point, base: &SeatVehicleParameters, settings: &Settings) -> Result<Row, StudyError> {
    let human = SeatedHumanParameters {
        body_mass_kg: point.body_mass,
        body_height_m: point.body_height,
        posture: point.posture,
        feet_on_seat: false,
        ..Default::default()
    };
    let vehicle = SeatVehicleParameters {
        seat_stiffness: point.seat_stiffness,
        seat_damping: point.seat_damping,
        road_class: point.road_class,
        speed_m_per_s: point.speed,
        ..base.clone()
    };
    let run = cosimulate(&human, &vehicle, settings.step_s, settings.duration_s)?;
    let fs = 1.0 / settings.step_s;
    let skip = (settings.settle_s * fs).round() as usize;
    let col = |name: &str| run.column(name)[skip.min(run.time.len())..].to_vec();
    let l5s1_static = SeatedHuman::new(&human).map_err(ModelError::from)?.static_output("L5S1_Fc").unwrap();
    let (ax, az, fc) = (col("seat_ax"), col("seat_az"), col("L5S1_Fc"));
    let a = assess(fs, &ax, &az, &fc, l5s1_static, Exposure::default());
    let awz = |name: &str| metrics::rms(&weight(Weighting::Wk, &col(name), fs));
    let dynamic: Vec<f64> = fc.iter().map(|f| f - l5s1_static).collect();
    Ok(Row {
        point: point.clone(),
        seat_awz: a.seat_z.rms,
        seat_awx: a.seat_x.rms,
        head_awz: awz("head_az"),
        head_awx: metrics::rms(&weight(Weighting::Wd, &col("head_ax"), fs)),
        torso_awz: awz("torso_az"),
        pelvis_awz: awz("pelvis_az"),
        seat_vdv_z: a.seat_z.vdv,
        a8: a.daily.a8,
        l5s1_fc_dynamic_rms: metrics::rms(&dynamic),
        dz_seat: a.dz_seat,
        dz_l5s1: a.dz_l5s1,
        r_l5s1: a.risk_l5s1.r,
    })
}

/// Runs all points on `settings.threads` workers; `progress(done, total)` after each point.
/// Rows come back in the order of `points`.
pub fn run(points: &[Point], base: &SeatVehicleParameters, settings: &Settings, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<Vec<Row>, StudyError> {
    run_indexed(points.len(), settings.threads, &|i| run_point(&points[i], base, settings), progress)
}

/// Evaluates `point(i)` for i in 0..count on up to `threads` scoped workers (each takes the
/// next index); results in index order, the first error if any; `progress(done, count)`
/// after each point. Shared by the sweeps of the vehicle models.
pub fn run_indexed<R: Send, E: Send>(
    count: usize,
    threads: usize,
    point: &(dyn Fn(usize) -> Result<R, E> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<R>, E> {
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<R, E>>>> = Mutex::new((0..count).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1).min(count.max(1)) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= count {
                    break;
                }
                let row = point(i);
                results.lock().unwrap()[i] = Some(row);
                progress(done.fetch_add(1, Ordering::SeqCst) + 1, count);
            });
        }
    });
    results.into_inner().unwrap().into_iter().map(|r| r.expect("every point ran")).collect()
}

/// The tidy table: one row per point, [`COLUMNS`] as header.
pub fn to_csv(rows: &[Row]) -> String {
    tidy_csv(&COLUMNS, rows.iter().map(Row::csv))
}

/// A tidy table: the header, then one line per row (the sweeps' common CSV form).
pub fn tidy_csv(header: &[&str], lines: impl IntoIterator<Item = String>) -> String {
    let mut s = header.join(",");
    s.push('\n');
    for line in lines {
        s.push_str(&line);
        s.push('\n');
    }
    s
}
