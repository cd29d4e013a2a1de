//! The SagittalSpine FMU: maps the variables of `modelDescription/SagittalSpine.xml` onto
//! [`SagittalSpineParameters`] and integrates the nonlinear model inside each communication
//! step with the adaptive Dormand–Prince 5(4) method.
//!
//! Inputs within a step are the values at its start, extended with the input derivatives
//! (`fmi2SetRealInputDerivatives`) when the master gives them. Outputs are evaluated from
//! the state and the input the last step ended with, so none depends directly on an input.

use crate::models::sagittal_spine::parameters::{self, JointParameters, SagittalSpineParameters, HEAD, L3, L3L4, L4L5, L5S1, THORAX};
use crate::models::sagittal_spine::{body_offset, SagittalSpine, VehicleMotion, PELVIS_Z, STATE_SIZE, VEHICLE_X, VEHICLE_Z};
use crate::cosim::generated::sagittal_spine::vr;
use crate::cosim::{CoSimulation, InputDerivatives, ModelContext, ModelError, ValueReference, Values};
use crate::numerics::dormand_prince::{DormandPrince, Tolerances};

const INPUT_VRS: [ValueReference; 3] = [vr::VEHICLE_FORWARD_VELOCITY, vr::VEHICLE_UPWARD_VELOCITY, vr::VEHICLE_PITCH_RATE];
const INPUT_NAMES: [&str; 3] = ["vehicle_forward_velocity", "vehicle_upward_velocity", "vehicle_pitch_rate"];

/// The model parameters the variable values describe.
pub fn parameters_from(values: &Values) -> Result<SagittalSpineParameters, ModelError> {
    let mass = values.real(vr::BODY_MASS);
    if !(mass.is_finite() && mass > 0.0) {
        return Err(ModelError::InvalidValue { variable: "body_mass".into(), message: format!("{mass} kg must be positive") });
    }
    let mut p = SagittalSpineParameters::for_body_mass(mass);
    let lumbar = JointParameters::stiffness_proportional(
        values.real(vr::LUMBAR_AXIAL_STIFFNESS),
        values.real(vr::LUMBAR_SHEAR_STIFFNESS),
        values.real(vr::LUMBAR_ROTARY_STIFFNESS),
        values.real(vr::DISC_DAMPING_TIME_CONSTANT),
    );
    let neck = JointParameters::stiffness_proportional(
        values.real(vr::NECK_AXIAL_STIFFNESS),
        values.real(vr::NECK_SHEAR_STIFFNESS),
        values.real(vr::NECK_ROTARY_STIFFNESS),
        values.real(vr::NECK_DAMPING_TIME_CONSTANT),
    );
    for j in 0..parameters::JOINTS - 1 {
        p.joints[j] = lumbar;
    }
    p.joints[parameters::JOINTS - 1] = neck;
    let tau = values.real(vr::SOFT_TISSUE_DAMPING_TIME_CONSTANT);
    for b in 1..=5 {
        p.bodies[b].soft_tissue_stiffness_nm_per_rad = values.real(vr::LUMBAR_SOFT_TISSUE_STIFFNESS);
        p.bodies[b].soft_tissue_damping_nms_per_rad = tau * values.real(vr::LUMBAR_SOFT_TISSUE_STIFFNESS);
    }
    p.bodies[THORAX].soft_tissue_stiffness_nm_per_rad = values.real(vr::THORAX_SOFT_TISSUE_STIFFNESS);
    p.bodies[THORAX].soft_tissue_damping_nms_per_rad = tau * values.real(vr::THORAX_SOFT_TISSUE_STIFFNESS);
    p.cushion_stiffness_n_per_m = values.real(vr::CUSHION_STIFFNESS);
    p.cushion_damping_ns_per_m = values.real(vr::CUSHION_DAMPING);
    Ok(p)
}

/// The integration settings the variable values describe.
pub fn tolerances_from(values: &Values) -> Result<Tolerances, ModelError> {
    let t = Tolerances {
        relative: values.real(vr::RELATIVE_TOLERANCE),
        absolute: values.real(vr::ABSOLUTE_TOLERANCE),
        max_step_s: values.real(vr::MAX_INTEGRATION_STEP),
    };
    for (name, v) in [("relative_tolerance", t.relative), ("absolute_tolerance", t.absolute), ("max_integration_step", t.max_step_s)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ModelError::InvalidValue { variable: name.into(), message: format!("{v} must be positive") });
        }
    }
    Ok(t)
}

/// One instance: the model, its state, the integrator (which keeps its step size between
/// communication steps) and the input the last step ended with.
pub struct SagittalSpineFmu {
    model: SagittalSpine,
    state: [f64; STATE_SIZE],
    integrator: DormandPrince,
    input: VehicleMotion,
}

fn motion(v: [f64; 3]) -> VehicleMotion {
    VehicleMotion { forward_m_per_s: v[0], upward_m_per_s: v[1], pitch_rate_rad_per_s: v[2] }
}

fn motion_values(u: &VehicleMotion) -> [f64; 3] {
    [u.forward_m_per_s, u.upward_m_per_s, u.pitch_rate_rad_per_s]
}

pub fn create(values: &Values, _context: &ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    let model = SagittalSpine::new(parameters_from(values)?).map_err(|e| ModelError::Failed(e.to_string()))?;
    let input = motion(INPUT_VRS.map(|r| values.real(r)));
    // At rest under gravity, moving with the seat; then the paper's L3 impulse, if any.
    let mut state = model.with_rigid_motion(&input);
    let anterior = values.real(vr::L3_INITIAL_ANTERIOR_VELOCITY);
    if !anterior.is_finite() {
        return Err(ModelError::InvalidValue { variable: "l3_initial_anterior_velocity".into(), message: "not finite".into() });
    }
    state[body_offset(L3) + 1] -= anterior;
    let integrator = DormandPrince::new(STATE_SIZE, tolerances_from(values)?);
    Ok(Box::new(SagittalSpineFmu { model, state, integrator, input }))
}

impl CoSimulation for SagittalSpineFmu {
    fn retune(&mut self, values: &Values, _context: &ModelContext) -> Result<(), ModelError> {
        // The XML declares no tunable parameter; rebuilding keeps the contract if one is added.
        self.model = SagittalSpine::new(parameters_from(values)?).map_err(|e| ModelError::Failed(e.to_string()))?;
        self.integrator.tolerances = tolerances_from(values)?;
        Ok(())
    }

    fn write_outputs(&self, values: &mut Values) {
        let m = &self.model;
        let s = &self.state;
        let u = &self.input;
        let eq = &m.equilibrium;
        let q = |j: usize, k: usize| crate::models::sagittal_spine::JOINT_Q + 3 * j + k;
        values.set_real(vr::L3L4_AXIAL_DISPLACEMENT, s[q(L3L4, 0)] - eq[q(L3L4, 0)]);
        values.set_real(vr::L3L4_SHEAR_DISPLACEMENT, s[q(L3L4, 1)] - eq[q(L3L4, 1)]);
        values.set_real(vr::L3L4_ROTATION, s[q(L3L4, 2)] - eq[q(L3L4, 2)]);
        let l34 = m.joint_load(s, u, L3L4);
        values.set_real(vr::L3L4_AXIAL_FORCE, l34.axial_force_n);
        values.set_real(vr::L3L4_SHEAR_FORCE, l34.shear_force_n);
        values.set_real(vr::L3L4_MOMENT, l34.moment_nm);
        let l45 = m.joint_load(s, u, L4L5);
        values.set_real(vr::L4L5_AXIAL_FORCE, l45.axial_force_n);
        values.set_real(vr::L4L5_SHEAR_FORCE, l45.shear_force_n);
        let l5s1 = m.joint_load(s, u, L5S1);
        values.set_real(vr::L5S1_AXIAL_FORCE, l5s1.axial_force_n);
        values.set_real(vr::L5S1_SHEAR_FORCE, l5s1.shear_force_n);
        values.set_real(vr::SEAT_FZ, m.cushion_force_n(s, u));
        let h = body_offset(HEAD);
        values.set_real(vr::HEAD_X, s[h + 3] - m.rest_x_m[HEAD] - s[VEHICLE_X]);
        values.set_real(vr::HEAD_Z, s[h + 4] - m.rest_z_m[HEAD] - s[VEHICLE_Z]);
        values.set_real(vr::HEAD_PITCH, s[h + 5] - m.rest_theta_rad[HEAD]);
        let mut ds = [0.0; STATE_SIZE];
        m.derivatives(s, u, &mut ds);
        let (ax, az) = m.body_acceleration(s, &ds, HEAD);
        values.set_real(vr::HEAD_AX, ax);
        values.set_real(vr::HEAD_AZ, az);
        values.set_real(vr::THORAX_PITCH, s[body_offset(THORAX) + 5] - m.rest_theta_rad[THORAX]);
        values.set_real(vr::PELVIS_Z, s[PELVIS_Z] - m.rest_z_m[parameters::PELVIS] - s[VEHICLE_Z]);
        values.set_real(vr::TOTAL_MASS, m.p.total_mass_kg());
        let static_u = VehicleMotion::default();
        values.set_real(vr::SEAT_FZ_STATIC, m.cushion_force_n(eq, &static_u));
        values.set_real(vr::L3L4_AXIAL_FORCE_STATIC, m.joint_load(eq, &static_u, L3L4).axial_force_n);
        values.set_real(vr::L5S1_AXIAL_FORCE_STATIC, m.joint_load(eq, &static_u, L5S1).axial_force_n);
    }

    fn do_step(&mut self, current_time: f64, step_size: f64, values: &Values, derivatives: &InputDerivatives) -> Result<(), ModelError> {
        if !(step_size.is_finite() && step_size >= 0.0) {
            return Err(ModelError::InvalidValue { variable: "step size".into(), message: format!("{step_size} s") });
        }
        let mut u0 = [0.0; 3];
        let mut u1 = [0.0; 3];
        let mut u2 = [0.0; 3];
        for i in 0..3 {
            u0[i] = values.real(INPUT_VRS[i]);
            u1[i] = derivatives.get(INPUT_VRS[i], 1);
            u2[i] = derivatives.get(INPUT_VRS[i], 2);
            if !(u0[i].is_finite() && u1[i].is_finite() && u2[i].is_finite()) {
                return Err(ModelError::InvalidValue { variable: INPUT_NAMES[i].into(), message: "input or its derivative is not finite".into() });
            }
        }
        let input_at = |t: f64| {
            let tau = t - current_time;
            motion(std::array::from_fn(|i| u0[i] + u1[i] * tau + 0.5 * u2[i] * tau * tau))
        };
        let end = current_time + step_size;
        let model = &self.model;
        let mut y = self.state;
        self.integrator
            .integrate(|t, y, dy| model.derivatives(y, &input_at(t), dy), current_time, end, &mut y)
            .map_err(|e| ModelError::Failed(format!("SagittalSpine integration: {e}")))?;
        self.state = y;
        self.input = input_at(end);
        Ok(())
    }

    fn state(&self) -> Vec<f64> {
        let mut s = self.state.to_vec();
        s.extend_from_slice(&motion_values(&self.input));
        s.push(self.integrator.next_step_s);
        s.push(self.integrator.previous_error);
        s
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), ModelError> {
        let n = STATE_SIZE + 5;
        if state.len() != n || state.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Failed(format!("a SagittalSpine state has {n} finite entries, got {}", state.len())));
        }
        self.state.copy_from_slice(&state[..STATE_SIZE]);
        self.input = motion([state[STATE_SIZE], state[STATE_SIZE + 1], state[STATE_SIZE + 2]]);
        self.integrator.next_step_s = state[STATE_SIZE + 3];
        self.integrator.previous_error = state[STATE_SIZE + 4];
        Ok(())
    }
}
