//! The SeatVehicle FMU: maps the variables of `modelDescription/SeatVehicle.xml` onto
//! [`SeatVehicleParameters`] and steps the vehicle with RK4 sub-steps.

use crate::models::seat_vehicle::{rk4_step, RoadInput, SeatVehicle, SeatVehicleParameters, VehicleState, DOF, FORCE_INPUTS, SAMPLE_CHUNK, Z_C, Z_S};
use crate::models::seat_vehicle::road::Bump;
use crate::cosim::generated::seat_vehicle::vr;
use crate::cosim::{CoSimulation, InputDerivatives, ModelError, ValueReference, Values};

const FORCE_VRS: [ValueReference; 4] = [vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX, vr::FEET_FZ];

pub fn parameters_from(values: &Values) -> Result<SeatVehicleParameters, ModelError> {
    let seed = values.integer(vr::ROAD_SEED);
    if seed < 0 {
        return Err(ModelError::InvalidValue { variable: "road_seed".into(), message: format!("{seed} must not be negative") });
    }
    Ok(SeatVehicleParameters {
        speed_m_per_s: values.real(vr::SPEED),
        road_class: values.integer(vr::ROAD_CLASS),
        road_seed: seed as u64,
        bump: Bump {
            height_m: values.real(vr::BUMP_HEIGHT),
            length_m: values.real(vr::BUMP_LENGTH),
            position_m: values.real(vr::BUMP_POSITION),
        },
        seat_stiffness: values.real(vr::SEAT_STIFFNESS),
        seat_damping: values.real(vr::SEAT_DAMPING),
        seat_mass: values.real(vr::SEAT_MASS),
        seat_travel: values.real(vr::SEAT_TRAVEL),
        seat_stop_stiffness: values.real(vr::SEAT_STOP_STIFFNESS),
        seat_static_load: values.real(vr::SEAT_STATIC_LOAD),
        feet_static_load: values.real(vr::FEET_STATIC_LOAD),
        feet_on_seat: values.boolean(vr::FEET_ON_SEAT),
        cab_mass: values.real(vr::CAB_MASS),
        cab_stiffness: values.real(vr::CAB_STIFFNESS),
        cab_damping: values.real(vr::CAB_DAMPING),
        cab_position: values.real(vr::CAB_POSITION),
        cab_floor_height: values.real(vr::CAB_FLOOR_HEIGHT),
        chassis_mass: values.real(vr::CHASSIS_MASS),
        chassis_pitch_inertia: values.real(vr::CHASSIS_PITCH_INERTIA),
        front_axle_distance: values.real(vr::FRONT_AXLE_DISTANCE),
        rear_axle_distance: values.real(vr::REAR_AXLE_DISTANCE),
        suspension_stiffness: values.real(vr::SUSPENSION_STIFFNESS),
        suspension_damping: values.real(vr::SUSPENSION_DAMPING),
        wheel_mass: values.real(vr::WHEEL_MASS),
        tyre_stiffness: values.real(vr::TYRE_STIFFNESS),
        tyre_damping: values.real(vr::TYRE_DAMPING),
        integration_step: values.real(vr::INTEGRATION_STEP),
    })
}

/// One instance: the vehicle, its integrator state, and the occupant forces the last step
/// ended with (what the acceleration outputs are evaluated with).
pub struct SeatVehicleFmu {
    vehicle: SeatVehicle,
    x: VehicleState,
    force: [f64; 4],
    time: f64,
}

pub fn create(values: &Values, _context: &crate::cosim::ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    let vehicle = SeatVehicle::new(parameters_from(values)?).map_err(|e| ModelError::Failed(e.to_string()))?;
    // At rest, before the first step, the outputs are those of the static equilibrium.
    let force = [0.0, vehicle.p.seat_static_load, 0.0, vehicle.p.feet_static_load];
    Ok(Box::new(SeatVehicleFmu { vehicle, x: [0.0; 2 * DOF], force, time: 0.0 }))
}

impl SeatVehicleFmu {
    fn qdd(&self, road: &RoadInput) -> [f64; DOF] {
        let q: [f64; DOF] = self.x[..DOF].try_into().unwrap();
        let qd: [f64; DOF] = self.x[DOF..].try_into().unwrap();
        self.vehicle.accelerations(&q, &qd, road, &self.force)
    }

    /// RK4 sub-steps of `h` from `t_s`, `n` of them, the road sampled at their stages
    /// ([`SeatVehicle::road_sampled`]: one anchor per 8 sub-steps, rotations between).
    fn integrate(&mut self, t_s: f64, h: f64, n: usize, force: impl Fn(f64) -> [f64; 4] + Copy) {
        let per_chunk = (SAMPLE_CHUNK - 1) / 2;
        let mut road = [RoadInput::default(); SAMPLE_CHUNK];
        let mut k = 0;
        while k < n {
            let m = (n - k).min(per_chunk);
            let stages = &mut road[..2 * m + 1];
            self.vehicle.road_sampled(t_s + k as f64 * h, h / 2.0, stages);
            for j in 0..m {
                let at = [stages[2 * j], stages[2 * j + 1], stages[2 * j + 2]];
                rk4_step(&self.vehicle, &mut self.x, t_s + (k + j) as f64 * h, h, &at, force);
            }
            k += m;
        }
    }
}

impl CoSimulation for SeatVehicleFmu {
    fn retune(&mut self, values: &Values, _context: &crate::cosim::ModelContext) -> Result<(), ModelError> {
        self.vehicle = SeatVehicle::new(parameters_from(values)?).map_err(|e| ModelError::Failed(e.to_string()))?;
        Ok(())
    }

    fn write_outputs(&self, values: &mut Values) {
        let road = self.vehicle.road_at(self.time);
        let a = self.vehicle.occupant_accelerations(&self.qdd(&road));
        values.set_real(vr::SEAT_AX, a[0]);
        values.set_real(vr::SEAT_AZ, a[1]);
        values.set_real(vr::FLOOR_AX, a[2]);
        values.set_real(vr::FLOOR_AZ, a[3]);
        values.set_real(vr::SEAT_DEFLECTION, self.x[Z_S] - self.x[Z_C]);
        values.set_real(vr::ROAD_FRONT_Z, road.front);
        values.set_real(vr::ROAD_GD_N0, self.vehicle.road.gd_n0);
        values.set_real(vr::SEAT_NATURAL_FREQUENCY, self.vehicle.seat_natural_frequency());
    }

    fn do_step(&mut self, current_time: f64, step_size: f64, values: &Values, derivatives: &InputDerivatives) -> Result<(), ModelError> {
        if !(step_size.is_finite() && step_size >= 0.0) {
            return Err(ModelError::InvalidValue { variable: "step size".into(), message: format!("{step_size} s") });
        }
        let mut f0 = [0.0; 4];
        let mut f1 = [0.0; 4];
        let mut f2 = [0.0; 4];
        for i in 0..4 {
            f0[i] = values.real(FORCE_VRS[i]);
            f1[i] = derivatives.get(FORCE_VRS[i], 1);
            f2[i] = derivatives.get(FORCE_VRS[i], 2);
            if !(f0[i].is_finite() && f1[i].is_finite() && f2[i].is_finite()) {
                return Err(ModelError::InvalidValue { variable: FORCE_INPUTS[i].into(), message: "input or its derivative is not finite".into() });
            }
        }
        let force = |t: f64| {
            let tau = t - current_time;
            std::array::from_fn(|i| f0[i] + f1[i] * tau + 0.5 * f2[i] * tau * tau)
        };
        let n = (step_size / self.vehicle.p.integration_step).ceil().max(1.0) as usize;
        let h = step_size / n as f64;
        self.integrate(current_time, h, n, force);
        if self.x.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Failed(format!("vehicle state not finite at t = {} s", current_time + step_size)));
        }
        self.time = current_time + step_size;
        self.force = force(self.time);
        Ok(())
    }

    fn state(&self) -> Vec<f64> {
        let mut s = self.x.to_vec();
        s.extend_from_slice(&self.force);
        s.push(self.time);
        s
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), ModelError> {
        if state.len() != 2 * DOF + 5 || state.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Failed(format!("a SeatVehicle state has {} finite entries, got {}", 2 * DOF + 5, state.len())));
        }
        self.x.copy_from_slice(&state[..2 * DOF]);
        self.force.copy_from_slice(&state[2 * DOF..2 * DOF + 4]);
        self.time = state[2 * DOF + 4];
        Ok(())
    }
}
