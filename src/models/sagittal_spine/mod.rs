//! SagittalSpine: the 22-DOF curvilinear model of the seated sagittal spine of the bond-graph sagittal-spine paper
//! (bond-graph derivation, eqs. 1–24), with large-rotation kinematics.
//!
//! Bodies, bottom to top: pelvis (vertical DOF only, on the seat cushion), the lumbar
//! vertebrae L5 … L1, a rigid thorax and the head, each of the seven upper bodies with
//! tangential, normal and rotational velocity (7·3 + 1 = 22 DOF). Consecutive bodies are
//! connected by all-DOF compliances (axial, shear, rotary spring and damper, fig. 4 of the bond-graph spine paper)
//! acting between their disc interfaces, which sit a half-thickness D along the tangent
//! from each centre of mass (eqs. 6–7). Soft tissue pulls each vertebra back with a passive
//! rotary moment (eq. 24).
//!
//! # State (69 values)
//! per upper body: `V_t, V_n, ω, x, z, θ`; pelvis: vertical velocity and height; vehicle
//! seat point displacement `∫U, ∫W` and pitch `∫p`; per joint: the compliance
//! displacements `q_a, q_s, q_r` (eqs. 21–23, compression positive); cushion compression.
//! The compliance displacements are integrals of the relative velocities along the
//! current compliance directions, as in the bond graph; they are not recomputed from the
//! positions.
//!
//! # Conventions (and where the paper's printed equations disagree)
//! x forward, z up, angles counter-clockwise seen from the subject's right. The tangent of
//! a body is `e_t = (cos θ, sin θ)`, the normal `e_n = (−sin θ, cos θ)` (the tangent turned
//! +90°): this is the normal for which eqs. 6–9 (interface velocity and projections) and
//! eqs. 12–13 (gyroscopic and gravity terms) hold as printed. Eqs. 1–2 are printed with the
//! opposite normal; with this one they read `ẋ = V_t cos θ − V_n sin θ`,
//! `ż = V_t sin θ + V_n cos θ`. At a vertical vertebra (θ = 90°) `e_n` points backwards.
//!
//! The axial direction of joint T/B is `e_a = (cos φ, sin φ)` from B to T with
//! `φ = atan2(z_T − z_B, x_T − x_B)` (eq. 3), the shear direction `e_s` is `e_a` turned
//! +90°, `ψ = θ − φ` (eqs. 4–5). Forces as eqs. 12–17. Eqs. 14 and 17 as printed omit the
//! moment of the joint force about the centre of mass: the interface sits D from it, and
//! the velocity transfer of eqs. 6–7 implies (by power conservation of the bond graph's
//! transformer) the moments `−D_T·F_n,T` on the top and `+D_B·F_n,B` on the bottom body,
//! where `F_n` is the joint force's normal component on that body. They are included;
//! without them the model does not conserve energy.
//!
//! the paper's eq. 24 uses the absolute angle. Here the soft-tissue moment acts on the
//! angle relative to the rest posture carried along by the vehicle pitch:
//! `M_p = k_p (θ − θ₀ − β) + b_p (ω − p)`, which is eq. 24 when the vehicle does not pitch.
//!
//! # Inputs
//! the paper's vehicle motion (section 2.1, fig. 3) as velocities of the seat reference
//! point in the inertial frame: `U` forward [m/s], `W` up [m/s], and the pitch rate `p`
//! [rad/s], counter-clockwise (x towards z, nose up) positive. The seat moves the pelvis
//! forward with `U` and turns it with `p`; vertically the pelvis is free and rests on the
//! cushion spring–damper whose compression rate is `W − V_z,pelvis`. The pelvis slides
//! vertically in the inertial frame (small-pitch assumption of the paper's fig. 3).
//!
//! # Static equilibrium
//! As the paper's section 2.6: all velocities zero, positions and angles at the literature
//! posture, and the compliance displacements solved from the steady-state equations
//! (a linear system in the 22 displacements, since the geometry is given).

pub mod parameters;

use nalgebra::{DMatrix, DVector};
use parameters::{SagittalSpineParameters, BODIES, JOINTS, PELVIS};
pub use parameters::SagittalSpineError;

/// Upper bodies with three DOF each (L5 … head).
pub const UPPER_BODIES: usize = BODIES - 1;
pub const STATE_SIZE: usize = 6 * UPPER_BODIES + 2 + 3 + 3 * JOINTS + 1;
/// Offsets into the state vector.
pub const PELVIS_VZ: usize = 6 * UPPER_BODIES;
pub const PELVIS_Z: usize = PELVIS_VZ + 1;
pub const VEHICLE_X: usize = PELVIS_Z + 1;
pub const VEHICLE_Z: usize = VEHICLE_X + 1;
pub const VEHICLE_PITCH: usize = VEHICLE_Z + 1;
pub const JOINT_Q: usize = VEHICLE_PITCH + 1;
pub const CUSHION_Q: usize = JOINT_Q + 3 * JOINTS;

/// Offset of upper body `b` (1 … 7) in the state: V_t, V_n, ω, x, z, θ.
pub fn body_offset(b: usize) -> usize {
    assert!((1..BODIES).contains(&b), "body {b} is not an upper body");
    6 * (b - 1)
}

/// Velocities of the seat reference point (the paper's U, W, p).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct VehicleMotion {
    /// U: forward velocity [m/s].
    pub forward_m_per_s: f64,
    /// W: upward velocity [m/s].
    pub upward_m_per_s: f64,
    /// p: pitch rate, counter-clockwise (nose up) positive [rad/s].
    pub pitch_rate_rad_per_s: f64,
}

/// Position, orientation and body-fixed velocities of one body.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BodyMotion {
    pub x_m: f64,
    pub z_m: f64,
    pub theta_rad: f64,
    pub tangential_m_per_s: f64,
    pub normal_m_per_s: f64,
    pub angular_rad_per_s: f64,
}

/// What one all-DOF compliance carries: its forces (eqs. 18–20, on the top body along
/// +e_a, +e_s, counter-clockwise), directions (eqs. 3–5) and relative velocities (eqs. 10–11).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct JointLoad {
    pub axial_force_n: f64,
    pub shear_force_n: f64,
    pub moment_nm: f64,
    pub phi_rad: f64,
    pub psi_top_rad: f64,
    pub psi_bottom_rad: f64,
    pub axial_rate_m_per_s: f64,
    pub shear_rate_m_per_s: f64,
    pub angular_rate_rad_per_s: f64,
}

/// The model: parameters, rest posture and the static compliance displacements.
#[derive(Debug, Clone)]
pub struct SagittalSpine {
    pub p: SagittalSpineParameters,
    /// Rest posture: centre of mass positions [m] and tangent angles [rad] per body.
    pub rest_x_m: [f64; BODIES],
    pub rest_z_m: [f64; BODIES],
    pub rest_theta_rad: [f64; BODIES],
    /// The static equilibrium state.
    pub equilibrium: [f64; STATE_SIZE],
}

impl SagittalSpine {
    /// Builds the rest posture from the tangent angles, half-thicknesses and disc height
    /// (each disc runs from one interface to the next along the mean of the two tangents),
    /// and solves the static equilibrium.
    pub fn new(p: SagittalSpineParameters) -> Result<SagittalSpine, SagittalSpineError> {
        p.validate()?;
        let mut rest_x_m = [0.0; BODIES];
        let mut rest_z_m = [0.0; BODIES];
        let rest_theta_rad: [f64; BODIES] = std::array::from_fn(|b| p.bodies[b].tangent_angle_rad);
        rest_z_m[PELVIS] = p.pelvis_height_m;
        for b in 1..BODIES {
            let (below, this) = (&p.bodies[b - 1], &p.bodies[b]);
            let mean = 0.5 * (below.tangent_angle_rad + this.tangent_angle_rad);
            let disc = if b == BODIES - 1 { 0.0 } else { p.disc_height_m };
            rest_x_m[b] = rest_x_m[b - 1]
                + below.half_thickness_above_m * below.tangent_angle_rad.cos()
                + disc * mean.cos()
                + this.half_thickness_below_m * this.tangent_angle_rad.cos();
            rest_z_m[b] = rest_z_m[b - 1]
                + below.half_thickness_above_m * below.tangent_angle_rad.sin()
                + disc * mean.sin()
                + this.half_thickness_below_m * this.tangent_angle_rad.sin();
        }
        let mut model = SagittalSpine { p, rest_x_m, rest_z_m, rest_theta_rad, equilibrium: [0.0; STATE_SIZE] };
        model.equilibrium = model.solve_equilibrium()?;
        Ok(model)
    }

    /// The rest posture with zero velocities and zero compliance displacements.
    fn rest_state(&self) -> [f64; STATE_SIZE] {
        let mut s = [0.0; STATE_SIZE];
        for b in 1..BODIES {
            let o = body_offset(b);
            s[o + 3] = self.rest_x_m[b];
            s[o + 4] = self.rest_z_m[b];
            s[o + 5] = self.rest_theta_rad[b];
        }
        s[PELVIS_Z] = self.rest_z_m[PELVIS];
        s
    }

    /// The 22 accelerations (V̇_t, V̇_n, ω̇ of the upper bodies, then the pelvis V̇_z) at a state.
    fn accelerations(&self, s: &[f64; STATE_SIZE]) -> [f64; 22] {
        let mut ds = [0.0; STATE_SIZE];
        self.derivatives(s, &VehicleMotion::default(), &mut ds);
        let mut a = [0.0; 22];
        for b in 1..BODIES {
            let o = body_offset(b);
            a[3 * (b - 1)..3 * b].copy_from_slice(&ds[o..o + 3]);
        }
        a[21] = ds[PELVIS_VZ];
        a
    }

    /// Static compliance displacements: zero accelerations at rest (section 2.6 of the bond-graph spine paper).
    fn solve_equilibrium(&self) -> Result<[f64; STATE_SIZE], SagittalSpineError> {
        let base = self.rest_state();
        let r0 = self.accelerations(&base);
        let unknowns: Vec<usize> = (JOINT_Q..JOINT_Q + 3 * JOINTS).chain([CUSHION_Q]).collect();
        let mut a = DMatrix::<f64>::zeros(22, unknowns.len());
        for (c, &i) in unknowns.iter().enumerate() {
            let mut s = base;
            s[i] = 1.0;
            let r = self.accelerations(&s);
            for row in 0..22 {
                a[(row, c)] = r[row] - r0[row];
            }
        }
        let rhs = -DVector::from_row_slice(&r0);
        let solution = a.lu().solve(&rhs).ok_or(SagittalSpineError::SingularEquilibrium)?;
        let mut s = base;
        for (c, &i) in unknowns.iter().enumerate() {
            s[i] = solution[c];
        }
        Ok(s)
    }

    /// The largest acceleration residual at the equilibrium state, scaled by g.
    pub fn equilibrium_residual(&self) -> f64 {
        self.accelerations(&self.equilibrium).iter().fold(0.0f64, |m, a| m.max(a.abs())) / self.p.gravity_m_per_s2
    }

    /// Position, orientation and velocities of body `b` at state `s` under vehicle motion `u`.
    pub fn body_motion(&self, s: &[f64], u: &VehicleMotion, b: usize) -> BodyMotion {
        if b == PELVIS {
            let theta = self.rest_theta_rad[PELVIS] + s[VEHICLE_PITCH];
            let (sin, cos) = theta.sin_cos();
            let (vx, vz) = (u.forward_m_per_s, s[PELVIS_VZ]);
            BodyMotion {
                x_m: self.rest_x_m[PELVIS] + s[VEHICLE_X],
                z_m: s[PELVIS_Z],
                theta_rad: theta,
                tangential_m_per_s: vx * cos + vz * sin,
                normal_m_per_s: -vx * sin + vz * cos,
                angular_rad_per_s: u.pitch_rate_rad_per_s,
            }
        } else {
            let o = body_offset(b);
            BodyMotion {
                tangential_m_per_s: s[o],
                normal_m_per_s: s[o + 1],
                angular_rad_per_s: s[o + 2],
                x_m: s[o + 3],
                z_m: s[o + 4],
                theta_rad: s[o + 5],
            }
        }
    }

    /// Forces, directions and relative velocities of joint `j` (bodies j and j + 1).
    pub fn joint_load(&self, s: &[f64], u: &VehicleMotion, j: usize) -> JointLoad {
        let bottom = self.body_motion(s, u, j);
        let top = self.body_motion(s, u, j + 1);
        let d_b = self.p.bodies[j].half_thickness_above_m;
        let d_t = self.p.bodies[j + 1].half_thickness_below_m;
        // eq. 3 (atan2: the quadrant from numerator and denominator).
        let phi = (top.z_m - bottom.z_m).atan2(top.x_m - bottom.x_m);
        let psi_t = top.theta_rad - phi; // eq. 4
        let psi_b = bottom.theta_rad - phi; // eq. 5
        let vn_b = bottom.normal_m_per_s + d_b * bottom.angular_rad_per_s; // eq. 6
        let vn_t = top.normal_m_per_s - d_t * top.angular_rad_per_s; // eq. 7
        let (st, ct) = psi_t.sin_cos();
        let (sb, cb) = psi_b.sin_cos();
        // eqs. 8–10: axial and shear components, relative velocity B − T.
        let top_a = top.tangential_m_per_s * ct - vn_t * st;
        let top_s = top.tangential_m_per_s * st + vn_t * ct;
        let bottom_a = bottom.tangential_m_per_s * cb - vn_b * sb;
        let bottom_s = bottom.tangential_m_per_s * sb + vn_b * cb;
        let rate_a = bottom_a - top_a;
        let rate_s = bottom_s - top_s;
        let rate_r = bottom.angular_rad_per_s - top.angular_rad_per_s; // eq. 11
        let q = JOINT_Q + 3 * j;
        let k = &self.p.joints[j];
        // eqs. 18–20
        JointLoad {
            axial_force_n: k.axial_stiffness_n_per_m * s[q] + k.axial_damping_ns_per_m * rate_a,
            shear_force_n: k.shear_stiffness_n_per_m * s[q + 1] + k.shear_damping_ns_per_m * rate_s,
            moment_nm: k.rotary_stiffness_nm_per_rad * s[q + 2] + k.rotary_damping_nms_per_rad * rate_r,
            phi_rad: phi,
            psi_top_rad: psi_t,
            psi_bottom_rad: psi_b,
            axial_rate_m_per_s: rate_a,
            shear_rate_m_per_s: rate_s,
            angular_rate_rad_per_s: rate_r,
        }
    }

    /// Cushion force on the pelvis, upward [N].
    pub fn cushion_force_n(&self, s: &[f64], u: &VehicleMotion) -> f64 {
        self.p.cushion_stiffness_n_per_m * s[CUSHION_Q] + self.p.cushion_damping_ns_per_m * (u.upward_m_per_s - s[PELVIS_VZ])
    }

    /// Soft-tissue moment on body `b` (eq. 24, relative to the pitching seat).
    pub fn soft_tissue_moment_nm(&self, s: &[f64], u: &VehicleMotion, b: usize) -> f64 {
        let body = &self.p.bodies[b];
        let m = self.body_motion(s, u, b);
        body.soft_tissue_stiffness_nm_per_rad * (m.theta_rad - self.rest_theta_rad[b] - s[VEHICLE_PITCH])
            + body.soft_tissue_damping_nms_per_rad * (m.angular_rad_per_s - u.pitch_rate_rad_per_s)
    }

    /// The state derivative (eqs. 1–24) at state `s` under vehicle motion `u`.
    pub fn derivatives(&self, s: &[f64], u: &VehicleMotion, ds: &mut [f64]) {
        let g = self.p.gravity_m_per_s2;
        // Generalised forces per body, in its own tangent/normal axes: F_t, F_n, M.
        let mut force = [[0.0f64; 3]; BODIES];
        let loads: [JointLoad; JOINTS] = std::array::from_fn(|j| self.joint_load(s, u, j));
        for (j, l) in loads.iter().enumerate() {
            let (st, ct) = l.psi_top_rad.sin_cos();
            let (sb, cb) = l.psi_bottom_rad.sin_cos();
            // Top body (eqs. 12–14), with the moment of the normal force at its lower interface.
            let ft = l.axial_force_n * ct + l.shear_force_n * st;
            let fn_t = -l.axial_force_n * st + l.shear_force_n * ct;
            let d_t = self.p.bodies[j + 1].half_thickness_below_m;
            force[j + 1][0] += ft;
            force[j + 1][1] += fn_t;
            force[j + 1][2] += l.moment_nm - d_t * fn_t;
            // Bottom body (eqs. 15–17), the moment of the normal force at its upper interface.
            let fb = -l.axial_force_n * cb - l.shear_force_n * sb;
            let fn_b = l.axial_force_n * sb - l.shear_force_n * cb;
            let d_b = self.p.bodies[j].half_thickness_above_m;
            force[j][0] += fb;
            force[j][1] += fn_b;
            force[j][2] += -l.moment_nm + d_b * fn_b;
        }
        for b in 1..BODIES {
            let o = body_offset(b);
            let body = &self.p.bodies[b];
            let (vt, vn, w, theta) = (s[o], s[o + 1], s[o + 2], s[o + 5]);
            let (sin, cos) = theta.sin_cos();
            let mp = self.soft_tissue_moment_nm(s, u, b);
            ds[o] = force[b][0] / body.mass_kg + w * vn - g * sin; // eq. 12/15
            ds[o + 1] = force[b][1] / body.mass_kg - w * vt - g * cos; // eq. 13/16
            ds[o + 2] = (force[b][2] - mp) / body.inertia_kg_m2; // eq. 14/17
            ds[o + 3] = vt * cos - vn * sin; // eq. 1
            ds[o + 4] = vt * sin + vn * cos; // eq. 2
            ds[o + 5] = w;
        }
        // Pelvis: vertical only; the joint force's vertical part, the cushion, gravity.
        let theta_p = self.rest_theta_rad[PELVIS] + s[VEHICLE_PITCH];
        let fz = force[PELVIS][0] * theta_p.sin() + force[PELVIS][1] * theta_p.cos();
        let pelvis_mass = self.p.bodies[PELVIS].mass_kg;
        ds[PELVIS_VZ] = (fz + self.cushion_force_n(s, u)) / pelvis_mass - g;
        ds[PELVIS_Z] = s[PELVIS_VZ];
        ds[VEHICLE_X] = u.forward_m_per_s;
        ds[VEHICLE_Z] = u.upward_m_per_s;
        ds[VEHICLE_PITCH] = u.pitch_rate_rad_per_s;
        for (j, l) in loads.iter().enumerate() {
            let q = JOINT_Q + 3 * j;
            ds[q] = l.axial_rate_m_per_s; // eq. 21
            ds[q + 1] = l.shear_rate_m_per_s; // eq. 22
            ds[q + 2] = l.angular_rate_rad_per_s; // eq. 23
        }
        ds[CUSHION_Q] = u.upward_m_per_s - s[PELVIS_VZ];
    }

    /// Total mechanical energy [J]: kinetic, gravitational (from z = 0), and the energy
    /// stored in the compliances, soft tissue and cushion. Conserved without damping and
    /// without vehicle motion.
    pub fn energy_j(&self, s: &[f64]) -> f64 {
        let g = self.p.gravity_m_per_s2;
        let mut e = 0.0;
        for b in 1..BODIES {
            let o = body_offset(b);
            let body = &self.p.bodies[b];
            e += 0.5 * body.mass_kg * (s[o] * s[o] + s[o + 1] * s[o + 1]) + 0.5 * body.inertia_kg_m2 * s[o + 2] * s[o + 2];
            e += body.mass_kg * g * s[o + 4];
            let dtheta = s[o + 5] - self.rest_theta_rad[b] - s[VEHICLE_PITCH];
            e += 0.5 * body.soft_tissue_stiffness_nm_per_rad * dtheta * dtheta;
        }
        let pelvis = &self.p.bodies[PELVIS];
        e += 0.5 * pelvis.mass_kg * s[PELVIS_VZ] * s[PELVIS_VZ] + pelvis.mass_kg * g * s[PELVIS_Z];
        for j in 0..JOINTS {
            let q = JOINT_Q + 3 * j;
            let k = &self.p.joints[j];
            e += 0.5
                * (k.axial_stiffness_n_per_m * s[q] * s[q]
                    + k.shear_stiffness_n_per_m * s[q + 1] * s[q + 1]
                    + k.rotary_stiffness_nm_per_rad * s[q + 2] * s[q + 2]);
        }
        e += 0.5 * self.p.cushion_stiffness_n_per_m * s[CUSHION_Q] * s[CUSHION_Q];
        e
    }

    /// Inertial acceleration of upper body `b` (1 … 7, without gravity), x and z [m/s²],
    /// from the state derivative `ds` at state `s`.
    pub fn body_acceleration(&self, s: &[f64], ds: &[f64], b: usize) -> (f64, f64) {
        let o = body_offset(b);
        let (vt, vn, w, theta) = (s[o], s[o + 1], s[o + 2], s[o + 5]);
        let a_t = ds[o] - w * vn;
        let a_n = ds[o + 1] + w * vt;
        let (sin, cos) = theta.sin_cos();
        (a_t * cos - a_n * sin, a_t * sin + a_n * cos)
    }

    /// The equilibrium state with body `b` given an extra velocity `anterior_m_per_s`
    /// forward along its normal (−e_n, the posteroanterior push of the paper's section 3).
    pub fn with_anterior_velocity(&self, b: usize, anterior_m_per_s: f64) -> [f64; STATE_SIZE] {
        let mut s = self.equilibrium;
        s[body_offset(b) + 1] -= anterior_m_per_s;
        s
    }

    /// A state moving rigidly with the seat at velocities `u` (the equilibrium deflections):
    /// the start for a simulation whose inputs are not zero at t = 0. The rotation `p` turns
    /// the bodies about the seat reference point.
    pub fn with_rigid_motion(&self, u: &VehicleMotion) -> [f64; STATE_SIZE] {
        let mut s = self.equilibrium;
        let p = u.pitch_rate_rad_per_s;
        for b in 1..BODIES {
            let o = body_offset(b);
            let (x, z, theta) = (s[o + 3], s[o + 4], s[o + 5]);
            let vx = u.forward_m_per_s - p * z;
            let vz = u.upward_m_per_s + p * x;
            let (sin, cos) = theta.sin_cos();
            s[o] = vx * cos + vz * sin;
            s[o + 1] = -vx * sin + vz * cos;
            s[o + 2] = p;
        }
        s[PELVIS_VZ] = u.upward_m_per_s;
        s
    }
}

/// Integrates the model from `start` at t = 0 with the adaptive Dormand–Prince method and
/// samples the state every `sample_step_s` up to `duration_s`, under vehicle motion
/// `input(t)`. Returns the sampled states (the start included) and the integrator counters.
pub fn simulate(
    model: &SagittalSpine,
    start: &[f64; STATE_SIZE],
    duration_s: f64,
    sample_step_s: f64,
    tolerances: crate::numerics::dormand_prince::Tolerances,
    input: impl Fn(f64) -> VehicleMotion,
) -> Result<(Vec<[f64; STATE_SIZE]>, crate::numerics::dormand_prince::Statistics), SagittalSpineError> {
    let mut integrator = crate::numerics::dormand_prince::DormandPrince::new(STATE_SIZE, tolerances);
    let samples = (duration_s / sample_step_s).round() as usize;
    let mut y = *start;
    let mut out = Vec::with_capacity(samples + 1);
    out.push(y);
    for k in 0..samples {
        let (t0, t1) = (k as f64 * sample_step_s, (k + 1) as f64 * sample_step_s);
        integrator
            .integrate(|t, y, dy| model.derivatives(y, &input(t), dy), t0, t1, &mut y)
            .map_err(SagittalSpineError::Integration)?;
        out.push(y);
    }
    Ok((out, integrator.statistics))
}
