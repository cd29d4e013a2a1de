//! Gągorowski, section 2: the driver on the suspension seat in the vehicle on a random road,
//! Wk-weighted r.m.s. accelerations (ISO 2631-1) of head, L3, L4, L5 as functions of the
//! suspension stiffness k (7–24 kN/m at c = 980 N·s/m).
//!
//! The cab floor motion comes from the SeatVehicle model (half-car on an ISO 8608 road, cab
//! on mounts), two-way coupled by the fixed-step master of [`crate::cosim::master`]
//! (`connections/suspended_driver_in_vehicle.csv`, outputs read sequentially): the driver (SuspendedDriver's `CoSimulation`)
//! takes the cab `floor_az`, and its `floor_Fz` (suspension and feet) loads the cab through
//! SeatVehicle's `feet_Fz` input. SeatVehicle's own seat is not used — SuspendedDriver
//! carries the suspension — so it is unloaded and made a light, stiff part (0.5 kg at
//! 71 Hz) that puts no dynamics of its own into the cab. Settings (communication step,
//! duration, settling time, worker threads) are those of the SeatedHuman sweep,
//! [`crate::studies::sweep::Settings`]; the weighting is
//! [`crate::assessment::weight`].

use crate::models::suspended_driver::SuspendedDriverParameters;
use crate::assessment::{metrics, weight, Weighting};
use crate::cosim::generated::{seat_vehicle, suspended_driver};
use crate::cosim::master::{ConnectionTable, Exchange, Master, ModelInstance, Participant, Scheme, Signal};
use crate::cosim::{ModelError, Values};
use crate::studies::StudyError;
use crate::studies::sweep::Settings;
use crate::models::seat_vehicle::SeatVehicleParameters;
use crate::models::seated_human::SeatedHumanParameters;

/// Gągorowski's seat stiffnesses: 7000, 8000, … 24000 N/m.
pub fn seed_stiffnesses_n_per_m() -> Vec<f64> {
    (7..=24).map(|k| k as f64 * 1000.0).collect()
}

/// Gągorowski's suspension damping [N·s/m].
pub const SEED_DAMPING_N_S_PER_M: f64 = 980.0;

/// Signals recorded at the communication points.
pub const RECORDED: [&str; 7] = ["floor_az", "seat_az", "pelvis_az", "L5_az", "L4_az", "L3_az", "head_az"];

/// The vehicle values for the coupled run: SeatVehicle's own seat unloaded, light and stiff,
/// the driver's static floor force as the cab's static feet load.
pub fn vehicle_values(vehicle: &SeatVehicleParameters, driver_static_floor_force_n: f64) -> Result<Values, ModelError> {
    let (_, mut v) = crate::studies::coupled::coupled_values(&SeatedHumanParameters::default(), vehicle)?;
    use seat_vehicle::vr;
    v.set_real(vr::SEAT_MASS, 0.5);
    v.set_real(vr::SEAT_STIFFNESS, 1.0e5);
    v.set_real(vr::SEAT_DAMPING, 50.0);
    v.set_real(vr::SEAT_STATIC_LOAD, 0.0);
    v.set_real(vr::FEET_STATIC_LOAD, driver_static_floor_force_n);
    v.set_boolean(vr::FEET_ON_SEAT, false);
    for r in [vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX] {
        v.set_real(r, 0.0);
    }
    v.set_real(vr::FEET_FZ, driver_static_floor_force_n);
    Ok(v)
}

/// The SuspendedDriver values for the given parameters.
pub fn driver_values(p: &SuspendedDriverParameters) -> Values {
    use suspended_driver::vr;
    let mut d = Values::new(&suspended_driver::DESCRIPTION);
    d.set_real(vr::SEAT_STIFFNESS, p.seat_stiffness_n_per_m);
    d.set_real(vr::SEAT_DAMPING, p.seat_damping_n_s_per_m);
    d.set_real(vr::SEAT_MASS, p.seat_mass_kg);
    d.set_real(vr::CUSHION_STIFFNESS, p.cushion_stiffness_n_per_m);
    d.set_real(vr::CUSHION_DAMPING, p.cushion_damping_n_s_per_m);
    d
}

/// Coupled run with communication step `h_s` up to `stop_s`: time and the [`RECORDED`]
/// columns. The master reads the outputs sequentially, the vehicle first
/// ([`Exchange::Sequential`]): the driver's outputs are absolute accelerations and the
/// floor force, all with direct feedthrough of `floor_az`, so at each communication point
/// they are computed with the cab floor acceleration of that point, not the one held over
/// the step before.
pub fn cosimulate(driver: &SuspendedDriverParameters, vehicle: &SeatVehicleParameters, h_s: f64, stop_s: f64) -> Result<(Vec<f64>, Vec<Vec<f64>>), StudyError> {
    let dv = driver_values(driver);
    let dm = crate::cosim::bindings::suspended_driver::create(&dv, &Default::default())?;
    let mut driver_instance = ModelInstance::new(dm, dv);
    let vv = vehicle_values(vehicle, driver_instance.values().real(suspended_driver::vr::FLOOR_FZ))?;
    let vm = crate::cosim::bindings::seat_vehicle::create(&vv, &Default::default())?;
    let mut vehicle_instance = ModelInstance::new(vm, vv);
    let scheme = Scheme { exchange: Exchange::Sequential, extrapolate_inputs: false };
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("vehicle", &mut vehicle_instance), ("driver", &mut driver_instance)];
    let mut master = Master::new(instances, &ConnectionTable::suspended_driver_in_vehicle(), scheme)?;
    let signals = RECORDED.map(|variable| Signal { instance: if variable == "floor_az" { "vehicle" } else { "driver" }, variable });
    let recording = master.run(h_s, stop_s, &signals)?;
    Ok((recording.time_s, recording.columns))
}

/// One point of the stiffness sweep: Wk-weighted r.m.s. accelerations [m/s²].
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub seat_stiffness_n_per_m: f64,
    pub seat_damping_n_s_per_m: f64,
    pub floor_awz: f64,
    pub seat_awz: f64,
    pub pelvis_awz: f64,
    pub l5_awz: f64,
    pub l4_awz: f64,
    pub l3_awz: f64,
    pub head_awz: f64,
}

pub const COLUMNS: [&str; 9] = ["seat_stiffness", "seat_damping", "floor_awz", "seat_awz", "pelvis_awz", "L5_awz", "L4_awz", "L3_awz", "head_awz"];

impl Row {
    pub fn csv(&self) -> String {
        format!(
            "{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
            self.seat_stiffness_n_per_m, self.seat_damping_n_s_per_m, self.floor_awz, self.seat_awz, self.pelvis_awz, self.l5_awz,
            self.l4_awz, self.l3_awz, self.head_awz
        )
    }
}

/// Runs one stiffness: coupled run, the first `settle_s` seconds left out, Wk weighting.
pub fn run_point(driver: &SuspendedDriverParameters, vehicle: &SeatVehicleParameters, settings: &Settings) -> Result<Row, StudyError> {
    let (_, columns) = cosimulate(driver, vehicle, settings.step_s, settings.duration_s)?;
    let fs = 1.0 / settings.step_s;
    let skip = (settings.settle_s / settings.step_s).round() as usize;
    let awz = |i: usize| {
        let weighted = weight(Weighting::Wk, &columns[i], fs);
        metrics::rms(&weighted[skip.min(weighted.len())..])
    };
    Ok(Row {
        seat_stiffness_n_per_m: driver.seat_stiffness_n_per_m,
        seat_damping_n_s_per_m: driver.seat_damping_n_s_per_m,
        floor_awz: awz(0),
        seat_awz: awz(1),
        pelvis_awz: awz(2),
        l5_awz: awz(3),
        l4_awz: awz(4),
        l3_awz: awz(5),
        head_awz: awz(6),
    })
}

/// The sweep over `stiffnesses` at damping `damping`, on `settings.threads` workers; rows
/// in the order of `stiffnesses`.
pub fn run(stiffnesses: &[f64], damping: f64, base: &SuspendedDriverParameters, vehicle: &SeatVehicleParameters, settings: &Settings) -> Result<Vec<Row>, StudyError> {
    let point = |i: usize| {
        let driver = SuspendedDriverParameters { seat_stiffness_n_per_m: stiffnesses[i], seat_damping_n_s_per_m: damping, ..base.clone() };
        run_point(&driver, vehicle, settings)
    };
    crate::studies::sweep::run_indexed(stiffnesses.len(), settings.threads, &point, &|_, _| {})
}

/// The tidy table: one row per stiffness, [`COLUMNS`] as header.
pub fn to_csv(rows: &[Row]) -> String {
    crate::studies::sweep::tidy_csv(&COLUMNS, rows.iter().map(Row::csv))
}
