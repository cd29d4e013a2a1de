//! Gągorowski, section 2: the driver on the suspension seat in the vehicle on a random road,
//! Wk-weighted r.m.s. accelerations (ISO 2631-1) of head, L3, L4, L5 as functions of the
//! suspension stiffness k (7–24 kN/m at c = 980 N·s/m).
//!
//! The cab floor motion comes from the SeatVehicle model (half-car on an ISO 8608 road, cab
//! on mounts), two-way coupled by a fixed-step Jacobi master as in
//! [`crate::studies::coupled`]: the driver (SuspendedDriver's `CoSimulation`)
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
use crate::cosim::{CoSimulation, InputDerivatives, ModelError, Values};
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
/// columns.
pub fn cosimulate(driver: &SuspendedDriverParameters, vehicle: &SeatVehicleParameters, h_s: f64, stop_s: f64) -> Result<(Vec<f64>, Vec<Vec<f64>>), ModelError> {
    use seat_vehicle::vr as v;
    use suspended_driver::vr as d;
    let mut dv = driver_values(driver);
    let mut dm: Box<dyn CoSimulation> = crate::cosim::bindings::suspended_driver::create(&dv, &Default::default())?;
    dm.write_outputs(&mut dv);
    let mut vv = vehicle_values(vehicle, dv.real(d::FLOOR_FZ))?;
    let mut vm: Box<dyn CoSimulation> = crate::cosim::bindings::seat_vehicle::create(&vv, &Default::default())?;
    vm.write_outputs(&mut vv);
    let steps = (stop_s / h_s).round() as usize;
    let mut time = Vec::with_capacity(steps + 1);
    let mut columns = vec![Vec::with_capacity(steps + 1); RECORDED.len()];
    let outputs = [d::SEAT_AZ, d::PELVIS_AZ, d::L5_AZ, d::L4_AZ, d::L3_AZ, d::HEAD_AZ];
    let none = InputDerivatives::default();
    for n in 0..=steps {
        if n > 0 {
            let t = (n - 1) as f64 * h_s;
            let floor_az = vv.real(v::FLOOR_AZ);
            let floor_force = dv.real(d::FLOOR_FZ);
            dv.set_real(d::FLOOR_AZ, floor_az);
            vv.set_real(v::FEET_FZ, floor_force);
            dm.do_step(t, h_s, &dv, &none)?;
            vm.do_step(t, h_s, &vv, &none)?;
            vm.write_outputs(&mut vv);
            dv.set_real(d::FLOOR_AZ, vv.real(v::FLOOR_AZ));
            dm.write_outputs(&mut dv);
        }
        time.push(n as f64 * h_s);
        columns[0].push(vv.real(v::FLOOR_AZ));
        for (c, r) in columns[1..].iter_mut().zip(outputs) {
            c.push(dv.real(r));
        }
    }
    Ok((time, columns))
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
pub fn run_point(driver: &SuspendedDriverParameters, vehicle: &SeatVehicleParameters, settings: &Settings) -> Result<Row, String> {
    let (_, columns) = cosimulate(driver, vehicle, settings.step_s, settings.duration_s).map_err(|e| e.to_string())?;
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
pub fn run(stiffnesses: &[f64], damping: f64, base: &SuspendedDriverParameters, vehicle: &SeatVehicleParameters, settings: &Settings) -> Result<Vec<Row>, String> {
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
