//! SeatVehicle: a half-car on an ISO 8608 road, a cab on mounts and a suspension seat with
//! end stops, to carry a SeatedHuman occupant in a two-way coupled co-simulation.
//!
//! Coordinates (all from the static equilibrium, z up, x forward, gravity excluded):
//! chassis heave `z_b` and pitch `θ` (front up positive, so a point `x` ahead of the centre
//! of gravity moves by `z_b + x·θ`), front and rear unsprung masses `z_f`, `z_r`, cab heave
//! `z_c` (mounts at `x_c`), seat `z_s` on the cab floor. The road reaches the front axle
//! `a + b` metres after the rear axle; the rear axle is at road position `v·t`.
//!
//! ```text
//! m_b z̈_b = F_sf + F_sr + F_c
//! I θ̈     = a F_sf − b F_sr + x_c F_c + h (seat_Fx + feet_Fx)
//! m_u z̈_f = F_tf − F_sf,      m_u z̈_r = F_tr − F_sr
//! m_c z̈_c = −F_c + F_seat − (feet_Fz − P_f)            (feet on the cab floor)
//! m_s z̈_s = −F_seat − (seat_Fz − P_s)                  (− (feet_Fz − P_f) if feet on seat)
//! F_s* = k_s (z_* − z_b ∓ a θ) + c_s (…)·,  F_t* = k_t (r_* − z_*) + c_t (ṙ_* − ż_*),
//! F_c = k_c (z_c − z_b − x_c θ) + c_c (…)·,  F_seat = k d + c ḋ + k_stop·(|d| − travel)₊·sgn d,
//! d = z_s − z_c.
//! ```
//!
//! The occupant forces are the forces from the support on the body (SeatedHuman's outputs,
//! z up), so the body acts on the seat and floor with the opposite sign. Their static parts
//! `P_s = seat_static_load`, `P_f = feet_static_load` are balanced at zero deflection: the
//! suspension is levelled to mid-ride for that load, as a seat's height adjustment does.
//! Fore-aft: the vehicle runs at constant speed (no surge); the cab floor and seat move
//! fore-aft with the chassis pitch at height `h` above the pitch axis: `floor_ax = seat_ax
//! = −h θ̈`; the occupant's fore-aft forces act on the chassis at that height.
//!
//! Integration: the end stops make the model nonlinear, so a communication step is split
//! into equal RK4 sub-steps no longer than `integration_step`. The occupant forces within
//! the step are the input values at the start, extended with the input derivatives when
//! the master gives them. The road at the stages of the sub-steps comes from
//! [`SeatVehicle::road_sampled`] (rotation of each cosine instead of a sine and cosine per
//! stage: the road is most of a step's cost).
//!
//! Causality: the accelerations output at the end of a step are evaluated from the end
//! state and the occupant forces the step ended with (the extrapolated input), not from the
//! input values set afterwards. So no output depends directly on an input; the price is
//! that the acceleration sent to the occupant lags the occupant's force by one
//! communication step (an O(h) coupling error, measured in `tests/coupling_monolithic.rs`).

pub mod road;

use road::{Bump, Road};

pub const GRAVITY: f64 = 9.81;

/// Number of generalised coordinates: z_b, θ, z_f, z_r, z_c, z_s.
pub const DOF: usize = 6;
pub const Z_B: usize = 0;
pub const THETA: usize = 1;
pub const Z_F: usize = 2;
pub const Z_R: usize = 3;
pub const Z_C: usize = 4;
pub const Z_S: usize = 5;

/// Occupant force inputs, in this order: seat_Fx, seat_Fz, feet_Fx, feet_Fz [N].
pub const FORCE_INPUTS: [&str; 4] = ["seat_Fx", "seat_Fz", "feet_Fx", "feet_Fz"];

#[derive(Debug, Clone, PartialEq)]
pub struct SeatVehicleParameters {
    pub speed_m_per_s: f64,
    pub road_class: i32,
    pub road_seed: u64,
    pub bump: Bump,
    pub seat_stiffness: f64,
    pub seat_damping: f64,
    pub seat_mass: f64,
    pub seat_travel: f64,
    pub seat_stop_stiffness: f64,
    pub seat_static_load: f64,
    pub feet_static_load: f64,
    pub feet_on_seat: bool,
    pub cab_mass: f64,
    pub cab_stiffness: f64,
    pub cab_damping: f64,
    pub cab_position: f64,
    pub cab_floor_height: f64,
    pub chassis_mass: f64,
    pub chassis_pitch_inertia: f64,
    pub front_axle_distance: f64,
    pub rear_axle_distance: f64,
    pub suspension_stiffness: f64,
    pub suspension_damping: f64,
    pub wheel_mass: f64,
    pub tyre_stiffness: f64,
    pub tyre_damping: f64,
    pub integration_step: f64,
}

impl Default for SeatVehicleParameters {
    /// The start values of `modelDescription/SeatVehicle.xml`.
    fn default() -> Self {
        SeatVehicleParameters {
            speed_m_per_s: 15.0,
            road_class: 3,
            road_seed: 1,
            bump: Bump { height_m: 0.0, length_m: 0.5, position_m: 30.0 },
            seat_stiffness: 15000.0,
            seat_damping: 980.0,
            seat_mass: 20.0,
            seat_travel: 0.05,
            seat_stop_stiffness: 5e5,
            seat_static_load: 567.5,
            feet_static_load: 167.7,
            feet_on_seat: false,
            cab_mass: 300.0,
            cab_stiffness: 75000.0,
            cab_damping: 3000.0,
            cab_position: 1.5,
            cab_floor_height: 1.0,
            chassis_mass: 8000.0,
            chassis_pitch_inertia: 40000.0,
            front_axle_distance: 2.0,
            rear_axle_distance: 2.5,
            suspension_stiffness: 3e5,
            suspension_damping: 2e4,
            wheel_mass: 600.0,
            tyre_stiffness: 2e6,
            tyre_damping: 0.0,
            integration_step: 2.5e-4,
        }
    }
}

/// Road inputs of the vehicle at one instant: heights and their time derivatives under
/// the front and rear axle.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RoadInput {
    pub front: f64,
    pub rear: f64,
    pub front_rate: f64,
    pub rear_rate: f64,
}

impl RoadInput {
    /// The inputs at speed `speed_m_per_s` from the height [m] and slope [–] under each axle.
    fn from_heights_and_slopes(speed_m_per_s: f64, (rear, rear_slope): (f64, f64), (front, front_slope): (f64, f64)) -> Self {
        RoadInput { front, rear, front_rate: speed_m_per_s * front_slope, rear_rate: speed_m_per_s * rear_slope }
    }
}

/// Why the vehicle cannot be built from its parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum SeatVehicleError {
    /// The road class is not one of 0 (smooth) … 5 (E).
    RoadClass(i32),
    /// A parameter (by its variable name) is not a positive finite number.
    NotPositive { name: &'static str, value: f64 },
}

impl std::fmt::Display for SeatVehicleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SeatVehicleError::RoadClass(class) => write!(f, "road class {class} is not 0 (smooth) … 5 (E)"),
            SeatVehicleError::NotPositive { name, value } => write!(f, "{name} = {value} must be positive"),
        }
    }
}

impl std::error::Error for SeatVehicleError {}

/// The vehicle: parameters and road; the equations of motion.
#[derive(Debug, Clone)]
pub struct SeatVehicle {
    pub p: SeatVehicleParameters,
    pub road: Road,
}

impl SeatVehicle {
    pub fn new(p: SeatVehicleParameters) -> Result<SeatVehicle, SeatVehicleError> {
        let road = Road::new(p.road_class, p.road_seed, Some(p.bump)).ok_or(SeatVehicleError::RoadClass(p.road_class))?;
        for (name, value) in [
            ("speed", p.speed_m_per_s),
            ("seat_mass", p.seat_mass),
            ("seat_travel", p.seat_travel),
            ("cab_mass", p.cab_mass),
            ("chassis_mass", p.chassis_mass),
            ("chassis_pitch_inertia", p.chassis_pitch_inertia),
            ("wheel_mass", p.wheel_mass),
            ("integration_step", p.integration_step),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SeatVehicleError::NotPositive { name, value });
            }
        }
        if !p.bump.length_m.is_finite() || p.bump.length_m <= 0.0 {
            return Err(SeatVehicleError::NotPositive { name: "bump_length", value: p.bump.length_m });
        }
        Ok(SeatVehicle { p, road })
    }

    pub fn wheelbase(&self) -> f64 {
        self.p.front_axle_distance + self.p.rear_axle_distance
    }

    /// Road under both axles at time `t`.
    pub fn road_at(&self, t: f64) -> RoadInput {
        let x_rear = self.p.speed_m_per_s * t;
        let rear = self.road.height_and_slope(x_rear);
        let front = self.road.height_and_slope(x_rear + self.wheelbase());
        RoadInput::from_heights_and_slopes(self.p.speed_m_per_s, rear, front)
    }

    /// Road under both axles at `t0 + j·dt` for j = 0 … `out.len()` − 1: point 0 is
    /// [`SeatVehicle::road_at`] exactly, the others by rotation ([`Road::sample`], anchored
    /// anew every [`SAMPLE_CHUNK`] points so the rounding stays that of a few products).
    pub fn road_sampled(&self, t0: f64, dt: f64, out: &mut [RoadInput]) {
        let v = self.p.speed_m_per_s;
        let mut points = [[(0.0, 0.0); 2]; SAMPLE_CHUNK];
        for (c, chunk) in out.chunks_mut(SAMPLE_CHUNK).enumerate() {
            let x_rear = v * (t0 + (c * SAMPLE_CHUNK) as f64 * dt);
            let points = &mut points[..chunk.len()];
            self.road.sample(&[x_rear, x_rear + self.wheelbase()], v * dt, points);
            for (r, &[rear, front]) in chunk.iter_mut().zip(points.iter()) {
                *r = RoadInput::from_heights_and_slopes(v, rear, front);
            }
        }
    }

    /// End-stop force for seat deflection `d` (zero within ± travel).
    pub fn stop_force(&self, d: f64) -> f64 {
        let excess = d.abs() - self.p.seat_travel;
        if excess > 0.0 {
            self.p.seat_stop_stiffness * excess * d.signum()
        } else {
            0.0
        }
    }

    /// Generalised accelerations q̈ for coordinates q, velocities qd, road input r and
    /// occupant forces `force` (seat_Fx, seat_Fz, feet_Fx, feet_Fz, static parts included).
    pub fn accelerations(&self, q: &[f64; DOF], qd: &[f64; DOF], r: &RoadInput, force: &[f64; 4]) -> [f64; DOF] {
        let p = &self.p;
        let (a, b, xc, h) = (p.front_axle_distance, p.rear_axle_distance, p.cab_position, p.cab_floor_height);
        let body = |x: f64| (q[Z_B] + x * q[THETA], qd[Z_B] + x * qd[THETA]);
        let (zf_b, vf_b) = body(a);
        let (zr_b, vr_b) = body(-b);
        let (zc_b, vc_b) = body(xc);
        let f_sf = p.suspension_stiffness * (q[Z_F] - zf_b) + p.suspension_damping * (qd[Z_F] - vf_b);
        let f_sr = p.suspension_stiffness * (q[Z_R] - zr_b) + p.suspension_damping * (qd[Z_R] - vr_b);
        let f_tf = p.tyre_stiffness * (r.front - q[Z_F]) + p.tyre_damping * (r.front_rate - qd[Z_F]);
        let f_tr = p.tyre_stiffness * (r.rear - q[Z_R]) + p.tyre_damping * (r.rear_rate - qd[Z_R]);
        let f_c = p.cab_stiffness * (q[Z_C] - zc_b) + p.cab_damping * (qd[Z_C] - vc_b);
        let d = q[Z_S] - q[Z_C];
        let f_seat = p.seat_stiffness * d + p.seat_damping * (qd[Z_S] - qd[Z_C]) + self.stop_force(d);
        let on_seat = -(force[1] - p.seat_static_load);
        let on_feet = -(force[3] - p.feet_static_load);
        let (cab_extra, seat_extra) = if p.feet_on_seat { (0.0, on_feet) } else { (on_feet, 0.0) };
        let mut qdd = [0.0; DOF];
        qdd[Z_B] = (f_sf + f_sr + f_c) / p.chassis_mass;
        qdd[THETA] = (a * f_sf - b * f_sr + xc * f_c + h * (force[0] + force[2])) / p.chassis_pitch_inertia;
        qdd[Z_F] = (f_tf - f_sf) / p.wheel_mass;
        qdd[Z_R] = (f_tr - f_sr) / p.wheel_mass;
        qdd[Z_C] = (-f_c + f_seat + cab_extra) / p.cab_mass;
        qdd[Z_S] = (-f_seat + on_seat + seat_extra) / p.seat_mass;
        qdd
    }

    /// The occupant's inputs from the generalised accelerations:
    /// (seat_ax, seat_az, floor_ax, floor_az).
    pub fn occupant_accelerations(&self, qdd: &[f64; DOF]) -> [f64; 4] {
        let ax = -self.p.cab_floor_height * qdd[THETA];
        [ax, qdd[Z_S], ax, qdd[Z_C]]
    }

    /// Natural frequency of the seat on a rigid occupant of the static seat load [Hz].
    pub fn seat_natural_frequency(&self) -> f64 {
        let m = self.p.seat_mass + self.p.seat_static_load / GRAVITY;
        (self.p.seat_stiffness / m).sqrt() / (2.0 * std::f64::consts::PI)
    }
}

/// State of the integrator: coordinates and velocities.
pub type VehicleState = [f64; 2 * DOF];

/// Points of [`SeatVehicle::road_sampled`] from one anchor: the stages of 8 RK4 sub-steps.
pub const SAMPLE_CHUNK: usize = 17;

/// One RK4 step of length `h` from time `t`, the road at its start, middle and end
/// (`road`, as [`SeatVehicle::road_at`] gives them), forces `force(τ)` within the step.
pub fn rk4_step(vehicle: &SeatVehicle, x: &mut VehicleState, t: f64, h: f64, road: &[RoadInput; 3], force: impl Fn(f64) -> [f64; 4]) {
    let f = |stage: usize, x: &VehicleState| -> VehicleState {
        let q: [f64; DOF] = x[..DOF].try_into().unwrap();
        let qd: [f64; DOF] = x[DOF..].try_into().unwrap();
        let qdd = vehicle.accelerations(&q, &qd, &road[stage], &force(t + stage as f64 * (h / 2.0)));
        let mut dx = [0.0; 2 * DOF];
        dx[..DOF].copy_from_slice(&qd);
        dx[DOF..].copy_from_slice(&qdd);
        dx
    };
    let add = |x: &VehicleState, k: &VehicleState, s: f64| -> VehicleState {
        let mut y = *x;
        for i in 0..2 * DOF {
            y[i] += s * k[i];
        }
        y
    };
    let k1 = f(0, x);
    let k2 = f(1, &add(x, &k1, h / 2.0));
    let k3 = f(1, &add(x, &k2, h / 2.0));
    let k4 = f(2, &add(x, &k3, h));
    for i in 0..2 * DOF {
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_keep_their_messages() {
        let e = SeatVehicle::new(SeatVehicleParameters { road_class: 9, ..Default::default() }).unwrap_err();
        assert_eq!(e, SeatVehicleError::RoadClass(9));
        assert_eq!(e.to_string(), "road class 9 is not 0 (smooth) … 5 (E)");
        let e = SeatVehicle::new(SeatVehicleParameters { cab_mass: 0.0, ..Default::default() }).unwrap_err();
        assert_eq!(e.to_string(), "cab_mass = 0 must be positive");
    }
}
