//! The occupant on the seat, two ways, in one process:
//! - [`cosimulate`]: SeatedHuman and SeatVehicle as co-simulation models (the same
//!   `CoSimulation` instances the FMUs serve) under the library's fixed-step Jacobi master,
//!   [`crate::cosim::master`], wired by `connections/seated_human_in_vehicle.csv` — the
//!   scheme of the fmpy and fmi-rs masters and of `fmpy.ssp`;
//! - [`monolithic`]: the reference — the vehicle's equations (end stops inactive) and the
//!   SeatedHuman state space as one linear system, the algebraic coupling through the
//!   occupant's direct feedthrough (feet forces depend on the floor acceleration) solved
//!   exactly, stepped by exact discretisation with the road as a first-order-hold input.
//!
//! The master, step n → n+1 (all inputs are the connection values at t_n):
//! 1. set the human's inputs (seat/floor accelerations) and the vehicle's inputs
//!    (occupant forces) from the connection values;
//! 2. `do_step(t_n, h)` on both;
//! 3. read both outputs (with the inputs held: Jacobi); they become the connection values
//!    at t_{n+1}.
//!
//! Initial connection values are the outputs after initialization (static equilibrium).

use crate::models::seat_vehicle::{SeatVehicle, SeatVehicleParameters, DOF};
use crate::cosim::generated::seat_vehicle;
use crate::cosim::master::{ConnectionTable, Exchange, Master, ModelInstance, Participant, Scheme, Signal};
use crate::cosim::{ModelError, Values};
use crate::studies::StudyError;
use crate::models::seated_human::{SeatedHuman, SeatedHumanParameters};
use crate::numerics::discretisation::Simulator;
use crate::numerics::state_space::StateSpace;
use nalgebra::{DMatrix, DVector};

/// Signals recorded at the communication points.
pub const RECORDED: [&str; 11] =
    ["seat_az", "floor_az", "seat_ax", "seat_Fz", "feet_Fz", "L5S1_Fc", "L5S1_Fs", "head_az", "head_ax", "torso_az", "pelvis_az"];

/// A recorded run: time and one column per [`RECORDED`] signal.
#[derive(Debug, Clone, Default)]
pub struct Trajectory {
    pub time: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
}

impl Trajectory {
    fn new() -> Self {
        Trajectory { time: Vec::new(), columns: vec![Vec::new(); RECORDED.len()] }
    }

    pub fn column(&self, name: &str) -> &[f64] {
        &self.columns[RECORDED.iter().position(|n| *n == name).unwrap_or_else(|| panic!("{name} not recorded"))]
    }
}

/// Variable values of both models for a coupled run: the human with its feet on the cab
/// floor, the vehicle levelled for the human's static seat and feet forces.
pub fn coupled_values(human: &SeatedHumanParameters, vehicle: &SeatVehicleParameters) -> Result<(Values, Values), ModelError> {
    // The subject's full parameter set (calibrated extensions included) as FMU variables.
    let h = crate::cosim::bindings::seated_human::values_from(human);
    let model = SeatedHuman::new(&crate::cosim::bindings::seated_human::parameters_from(&h, &Default::default())?)?;
    let mut v = Values::new(&seat_vehicle::DESCRIPTION);
    use seat_vehicle::vr;
    let p = vehicle;
    for (r, x) in [
        (vr::SPEED, p.speed_m_per_s),
        (vr::BUMP_HEIGHT, p.bump.height_m),
        (vr::BUMP_LENGTH, p.bump.length_m),
        (vr::BUMP_POSITION, p.bump.position_m),
        (vr::SEAT_STIFFNESS, p.seat_stiffness),
        (vr::SEAT_DAMPING, p.seat_damping),
        (vr::SEAT_MASS, p.seat_mass),
        (vr::SEAT_TRAVEL, p.seat_travel),
        (vr::SEAT_STOP_STIFFNESS, p.seat_stop_stiffness),
        (vr::SEAT_STATIC_LOAD, model.static_output("seat_Fz").unwrap()),
        (vr::FEET_STATIC_LOAD, model.static_output("feet_Fz").unwrap()),
        (vr::CAB_MASS, p.cab_mass),
        (vr::CAB_STIFFNESS, p.cab_stiffness),
        (vr::CAB_DAMPING, p.cab_damping),
        (vr::CAB_POSITION, p.cab_position),
        (vr::CAB_FLOOR_HEIGHT, p.cab_floor_height),
        (vr::CHASSIS_MASS, p.chassis_mass),
        (vr::CHASSIS_PITCH_INERTIA, p.chassis_pitch_inertia),
        (vr::FRONT_AXLE_DISTANCE, p.front_axle_distance),
        (vr::REAR_AXLE_DISTANCE, p.rear_axle_distance),
        (vr::SUSPENSION_STIFFNESS, p.suspension_stiffness),
        (vr::SUSPENSION_DAMPING, p.suspension_damping),
        (vr::WHEEL_MASS, p.wheel_mass),
        (vr::TYRE_STIFFNESS, p.tyre_stiffness),
        (vr::TYRE_DAMPING, p.tyre_damping),
        (vr::INTEGRATION_STEP, p.integration_step),
    ] {
        v.set_real(r, x);
    }
    v.set_integer(vr::ROAD_CLASS, p.road_class);
    v.set_integer(vr::ROAD_SEED, p.road_seed as i32);
    v.set_boolean(vr::FEET_ON_SEAT, human.feet_on_seat);
    Ok((h, v))
}

/// Where each [`RECORDED`] signal is read: the accelerations from the vehicle, the rest
/// from the occupant (instances named as in `connections/seated_human_in_vehicle.csv`).
pub fn recorded_signals() -> [Signal<'static>; RECORDED.len()] {
    RECORDED.map(|variable| Signal { instance: if ["seat_az", "floor_az", "seat_ax"].contains(&variable) { "vehicle" } else { "human" }, variable })
}

/// Co-simulation of the pair with communication step `h` up to `stop_s` (module docs).
pub fn cosimulate(human: &SeatedHumanParameters, vehicle: &SeatVehicleParameters, h: f64, stop_s: f64) -> Result<Trajectory, StudyError> {
    cosimulate_with(human, vehicle, h, stop_s, false)
}

/// As [`cosimulate`]; with `extrapolate`, the master also passes first input derivatives
/// (`fmi2SetRealInputDerivatives`), the slope of the last two exchanged values, so each
/// model extrapolates its inputs linearly over the step instead of holding them.
pub fn cosimulate_with(
    human: &SeatedHumanParameters,
    vehicle: &SeatVehicleParameters,
    h: f64,
    stop_s: f64,
    extrapolate: bool,
) -> Result<Trajectory, StudyError> {
    let (hv, vv) = coupled_values(human, vehicle)?;
    let hm = crate::cosim::bindings::seated_human::create(&hv, &Default::default())?;
    let vm = crate::cosim::bindings::seat_vehicle::create(&vv, &Default::default())?;
    let (mut human_instance, mut vehicle_instance) = (ModelInstance::new(hm, hv), ModelInstance::new(vm, vv));
    let scheme = Scheme { exchange: Exchange::Jacobi, extrapolate_inputs: extrapolate };
    let instances: Vec<(&str, &mut dyn Participant)> = vec![("human", &mut human_instance), ("vehicle", &mut vehicle_instance)];
    let mut master = Master::new(instances, &ConnectionTable::seated_human_in_vehicle(), scheme)?;
    let recording = master.run(h, stop_s, &recorded_signals())?;
    Ok(Trajectory { time: recording.time_s, columns: recording.columns })
}

/// The monolithic reference, sampled every `h` (a multiple of the internal step `dt`).
/// Fails if the seat deflection leaves the free travel (the reference is linear).
pub fn monolithic(human: &SeatedHumanParameters, vehicle: &SeatVehicleParameters, h: f64, stop_s: f64, dt: f64) -> Result<Trajectory, ModelError> {
    let human_model = SeatedHuman::new(human)?;
    let ss = &human_model.linear.state_space;
    let mut p = vehicle.clone();
    p.seat_static_load = human_model.static_output("seat_Fz").unwrap();
    p.feet_static_load = human_model.static_output("feet_Fz").unwrap();
    p.feet_on_seat = human.feet_on_seat;
    let v = SeatVehicle::new(p.clone()).map_err(|e| ModelError::Failed(e.to_string()))?;
    let statics = [0.0, p.seat_static_load, 0.0, p.feet_static_load];
    let out = |name: &str| crate::models::seated_human::OUTPUTS.iter().position(|n| *n == name).unwrap();
    let force_rows = [out("seat_Fx"), out("seat_Fz"), out("feet_Fx"), out("feet_Fz")];

    let VehicleLinearisation { kq, kv, kr, kf, s } = linearise_vehicle(&v, statics);
    let n = ss.state_count();
    let cf = DMatrix::from_fn(4, n, |i, j| ss.c[(force_rows[i], j)]);
    let df = DMatrix::from_fn(4, 4, |i, j| ss.d[(force_rows[i], j)]);
    // (I − Kf Df S) q̈ = Kq q + Kv q̇ + Kf Cf x_h + Kr r
    let m = DMatrix::identity(DOF, DOF) - &kf * &df * &s;
    let m_inv = m.try_inverse().ok_or_else(|| ModelError::Failed("coupled mass matrix is singular".into()))?;
    let total = 2 * DOF + n;
    // q̈ = G X + H r with X = [q, q̇, x_h]
    let mut g = DMatrix::zeros(DOF, total);
    g.view_mut((0, 0), (DOF, DOF)).copy_from(&(&m_inv * &kq));
    g.view_mut((0, DOF), (DOF, DOF)).copy_from(&(&m_inv * &kv));
    g.view_mut((0, 2 * DOF), (DOF, n)).copy_from(&(&m_inv * &kf * &cf));
    let hr = &m_inv * &kr;
    let mut a = DMatrix::zeros(total, total);
    let mut b = DMatrix::zeros(total, 4);
    for i in 0..DOF {
        a[(i, DOF + i)] = 1.0;
    }
    a.view_mut((DOF, 0), (DOF, total)).copy_from(&g);
    b.view_mut((DOF, 0), (DOF, 4)).copy_from(&hr);
    let bs = &ss.b * &s;
    let mut a_h = &bs * &g;
    {
        let mut block = a_h.view_mut((0, 2 * DOF), (n, n));
        block += &ss.a;
    }
    a.view_mut((2 * DOF, 0), (n, total)).copy_from(&a_h);
    b.view_mut((2 * DOF, 0), (n, 4)).copy_from(&(&bs * &hr));
    let c_out = DMatrix::zeros(1, total);
    let d_out = DMatrix::zeros(1, 4);
    let mut sim = Simulator::new(StateSpace::unnamed(a, b, c_out, d_out)).map_err(|e| ModelError::Failed(e.to_string()))?;

    let road = |t: f64| {
        let r = v.road_at(t);
        [r.front, r.rear, r.front_rate, r.rear_rate]
    };
    let mut trajectory = Trajectory::new();
    let y_static = &ss.output_offset;
    let sample = |x: &DVector<f64>, r: &[f64; 4], t: f64, trajectory: &mut Trajectory| -> Result<(), ModelError> {
        let qdd = &g * x + &hr * DVector::from_row_slice(r);
        let u = &s * &qdd;
        let xh = x.rows(2 * DOF, n);
        let y = y_static + &ss.c * xh + &ss.d * &u;
        let d = x[crate::models::seat_vehicle::Z_S] - x[crate::models::seat_vehicle::Z_C];
        if d.abs() > v.p.seat_travel {
            return Err(ModelError::Failed(format!("seat deflection {d} m leaves the free travel at t = {t} s")));
        }
        trajectory.time.push(t);
        let row = [
            u[1],
            u[3],
            u[0],
            y[out("seat_Fz")],
            y[out("feet_Fz")],
            y[out("L5S1_Fc")],
            y[out("L5S1_Fs")],
            y[out("head_az")],
            y[out("head_ax")],
            y[out("torso_az")],
            y[out("pelvis_az")],
        ];
        for (c, value) in trajectory.columns.iter_mut().zip(row) {
            c.push(value);
        }
        Ok(())
    };
    let per_sample = (h / dt).round().max(1.0) as usize;
    let dt = h / per_sample as f64;
    let samples = (stop_s / h).round() as usize;
    let mut x = DVector::zeros(total);
    sample(&x, &road(0.0), 0.0, &mut trajectory)?;
    let zero = [0.0; 4];
    for k in 0..samples {
        for j in 0..per_sample {
            let t = k as f64 * h + j as f64 * dt;
            let r0 = road(t);
            let r1 = road(t + dt);
            let slope: Vec<f64> = (0..4).map(|i| (r1[i] - r0[i]) / dt).collect();
            sim.step(&r0, &slope, &zero, dt).map_err(|e| ModelError::Failed(e.to_string()))?;
        }
        x.copy_from(sim.state());
        let t = (k + 1) as f64 * h;
        sample(&x, &road(t), t, &mut trajectory)?;
    }
    Ok(trajectory)
}

/// The vehicle's linear equations about the static state and how its motion drives the
/// occupant: q̈ = Kq q + Kv q̇ + Kr r + Kf (f − f_static), u = S q̈.
struct VehicleLinearisation {
    kq: DMatrix<f64>,
    kv: DMatrix<f64>,
    kr: DMatrix<f64>,
    kf: DMatrix<f64>,
    s: DMatrix<f64>,
}

/// The vehicle's linear equations, q̈ = Kq q + Kv q̇ + Kr r + Kf (f − f_static), read off
/// its own acceleration function with small unit perturbations (inside the free travel).
fn linearise_vehicle(v: &SeatVehicle, statics: [f64; 4]) -> VehicleLinearisation {
    let eps = 1e-3;
    let zero_q = [0.0; DOF];
    let zero_r = crate::models::seat_vehicle::RoadInput::default();
    let column = |q: [f64; DOF], qd: [f64; DOF], r: crate::models::seat_vehicle::RoadInput, f: [f64; 4]| -> DVector<f64> {
        DVector::from_row_slice(&v.accelerations(&q, &qd, &r, &f)) / eps
    };
    let mut kq = DMatrix::zeros(DOF, DOF);
    let mut kv = DMatrix::zeros(DOF, DOF);
    for j in 0..DOF {
        let mut e = zero_q;
        e[j] = eps;
        kq.set_column(j, &column(e, zero_q, zero_r, statics));
        kv.set_column(j, &column(zero_q, e, zero_r, statics));
    }
    let mut kr = DMatrix::zeros(DOF, 4);
    for j in 0..4 {
        let mut r = [0.0; 4];
        r[j] = eps;
        let ri = crate::models::seat_vehicle::RoadInput { front: r[0], rear: r[1], front_rate: r[2], rear_rate: r[3] };
        kr.set_column(j, &column(zero_q, zero_q, ri, statics));
    }
    let mut kf = DMatrix::zeros(DOF, 4);
    for j in 0..4 {
        let mut f = statics;
        f[j] += eps;
        kf.set_column(j, &column(zero_q, zero_q, zero_r, f));
    }
    // occupant inputs u = S q̈
    let mut s = DMatrix::zeros(4, DOF);
    for j in 0..DOF {
        let mut e = [0.0; DOF];
        e[j] = 1.0;
        s.set_column(j, &DVector::from_row_slice(&v.occupant_accelerations(&e)));
    }
    VehicleLinearisation { kq, kv, kr, kf, s }
}

/// Relative r.m.s. difference of `a` from `reference` (about the reference's mean).
pub fn relative_rms_error(a: &[f64], reference: &[f64]) -> f64 {
    let n = a.len().min(reference.len());
    let mean = reference[..n].iter().sum::<f64>() / n as f64;
    let e: f64 = (0..n).map(|i| (a[i] - reference[i]).powi(2)).sum::<f64>();
    let s: f64 = (0..n).map(|i| (reference[i] - mean).powi(2)).sum::<f64>();
    (e / s).sqrt()
}
