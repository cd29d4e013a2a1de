//! From the assembly to the linear model: static equilibrium under gravity, F and M;
//! undamped modes; modal damping assigned by mode character (Table 3); state-space form
//! with support accelerations as inputs and disc forces, support forces and accelerations
//! as outputs.
//!
//! Coordinates. With reduced coordinates η (q = Tη + Pu) and support displacements u, the
//! quasi-static response to a support displacement is η = S u (S = −K⁻¹K_u). The model is
//! written in the dynamic coordinate y = η − η_static − S u, the motion relative to the
//! quasi-static position the supports impose:
//!   M ÿ + C ẏ + K y = −(M S + M_u) ü.
//! Modal damping acts on ẏ, i.e. on motion relative to the supports; a rigid motion of
//! all supports dissipates nothing. Inputs are absolute accelerations only, so no drift
//! of a double integration enters the body's response.
//!
//! Interface forces. The seat force is the force of the pelvis–seat spring plus the seat's
//! share of the damping reaction: the damping forces C ẏ react on the supports through the
//! quasi-static influence S, the seat pan's share being −S_panᵀ C ẏ (the generalized damping
//! force on the seat coordinates through the pelvis–seat spring; a support contact's share
//! goes with that contact). The feet force closes Newton's law for the whole body:
//! feet = Σ m (a + g) − seat, with the foot moving with its support; so seat + feet equals
//! the total inertial force plus weight exactly.

use super::assembly::{self, Layout};
use super::geometry::ReconstructedGeometry;
use super::outputs::{Output, DISC_OUTPUTS, OUTPUT_TABLE};
use super::{Extensions, LinearSubject, Mode, SeatedHuman, SeatedHumanParameters, INPUTS};
use crate::mechanics::kinematics::{CoordinateNames, Kinematics};
use crate::mechanics::multibody::GRAVITY_M_PER_S2;
use crate::mechanics::support_driven::{CoordinateAccelerations, ElementStrain, SupportDrivenModel, SupportMotion, FLOOR_STATE_DESCRIPTION, FLOOR_STATE_SIGNALS};
use crate::models::PhysicsError;
use crate::numerics::feedback::ScalarFeedback;
use crate::numerics::modal::{self, UndampedModes};
use crate::numerics::state_space::{Signal, StateSpace};
use crate::numerics::second_order_form::SecondOrderModes;
use nalgebra::{DMatrix, DVector, Vector2};
use std::sync::Arc;

/// Mode characters of Table 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Character {
    SpinalBending,
    Vertical,
    Shoulder,
    VisceraVertical,
    VisceraHorizontal,
    /// Head/neck, vertebrae or leg local modes: above Table 3.
    Local,
}

/// Table 3 mode k (0-based) → (character, occurrence of that character).
pub const TABLE3_CHARACTERS: [(Character, usize); 8] = [
    (Character::SpinalBending, 0),
    (Character::SpinalBending, 1),
    (Character::Vertical, 0),
    (Character::SpinalBending, 2),
    (Character::Shoulder, 0),
    (Character::VisceraVertical, 0),
    (Character::VisceraHorizontal, 0),
    (Character::Vertical, 1),
];

/// Table 3 of Pankoke et al. natural frequencies [Hz] (person 176, 82.0 kg, standard posture).
pub const TABLE3_FREQUENCIES_HZ: [f64; 8] = [0.594, 2.747, 4.681, 7.775, 11.420, 14.341, 15.392, 18.376];

/// Diagnostics of the assembled model, for reports and tests.
#[derive(Debug, Clone)]
pub struct Diagnostics {
    /// Static pitch of torso and pelvis under gravity, F and M [rad] (the paper's F and M
    /// keep the torso erect: both should be small).
    pub static_torso_pitch_rad: f64,
    pub static_pelvis_pitch_rad: f64,
    /// Index (0-based, into `modes`) of the mode matched to each Table 3 mode.
    pub table3_match: [Option<usize>; 8],
    pub characters: Vec<Character>,
    pub layout: Layout,
}

/// How much the model says of its modes: all (descriptions and kinetic-energy shares, for
/// reports), or frequencies, ratios and characters only (a simulator or a fit that rebuilds
/// the model often; the numbers are the same).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeDetail {
    Described,
    FrequenciesOnly,
}

/// The model of `parameters`, with the kinematics of `previous` where they still fit (a
/// retune of stiffnesses, damping ratios or static loads).
pub(super) fn build(parameters: &SeatedHumanParameters, geometry: &ReconstructedGeometry, previous: Option<&Arc<Kinematics>>, detail: ModeDetail) -> Result<SeatedHuman, PhysicsError> {
    let (assembly, layout) = assembly::build(parameters, geometry);
    let feet_free = !parameters.feet_on_seat;
    let support_motion = if feet_free { SupportMotion::FloorRelativeToSeat } else { SupportMotion::Rigid };
    let mut model = SupportDrivenModel::reusing(assembly, input_map(feet_free), support_motion, previous)?;
    let damped_by_elements = model.damping.amax() > 0.0;
    let ModalDamping { modes, characters, table3_match, matrix: modal_damping, undamped, mass_shapes, ratios } = add_modal_damping(&mut model, &layout, parameters, detail)?;
    add_disc_dampers(&mut model, &layout, parameters.extensions.disc_damping_ns_per_m);

    let mut rows = OutputBuilder::new(&model, &layout, parameters);
    rows.disc_forces();
    let seat = rows.seat_force(&modal_damping)?;
    rows.feet_force();
    if rows.cushion.top_mass {
        rows.cushion_plate_force();
    }
    rows.body_accelerations();
    let pelvis_tissue = rows.pelvis_tissue(&seat);
    let total_mass_kg = rows.total_mass_kg;
    let names = model.reduced.kinematics.coordinate_names();
    let coordinate_names = names.coordinates.clone();
    let state_space = rows.into_state_space(names);
    // Classically damped (modal damping only, the body's states only): the stepper takes
    // its modal form from these modes instead of a Schur decomposition.
    let classical = !damped_by_elements && parameters.extensions.disc_damping_ns_per_m <= 0.0 && state_space.state_count() == 2 * model.dof();
    let second_order_modes = if classical {
        // ΦᵀM = (MΦ)ᵀ: the reduced mass is symmetric (symmetrised when formed).
        let modes = SecondOrderModes::with_projection(undamped.shapes, mass_shapes.transpose(), undamped.angular_frequencies_rad_s, ratios);
        Some(modes.map_err(|e| PhysicsError::Failed(e.to_string()))?)
    } else {
        None
    };

    let diagnostics = diagnostics(&model, table3_match, characters, layout);
    let kinematics = Arc::clone(&model.reduced.kinematics);
    let linear = LinearSubject {
        parameters: parameters.clone(),
        total_mass_kg,
        coordinate_names,
        mass: model.reduced.kinematics.mass.clone(),
        // The model is not used after this: its matrices move.
        stiffness: std::mem::take(&mut model.reduced.stiffness),
        damping: std::mem::take(&mut model.damping),
        modes,
        state_space,
    };
    Ok(SeatedHuman {
        linear,
        second_order_modes,
        pelvis_tissue,
        diagnostics,
        kinematics,
    })
}

/// Effective support accelerations (seat x, z, floor x, z) per input: the floor follows its
/// own inputs when the feet are free, the seat's when they rest on the seat.
fn input_map(feet_free: bool) -> DMatrix<f64> {
    let mut map = DMatrix::zeros(4, INPUTS.len());
    map[(0, 0)] = 1.0;
    map[(1, 1)] = 1.0;
    if feet_free {
        map[(2, 2)] = 1.0;
        map[(3, 3)] = 1.0;
    } else {
        map[(2, 0)] = 1.0;
        map[(3, 1)] = 1.0;
    }
    map
}

/// The undamped modes with their Table 3 damping, and the modal damping matrix added to the model.
struct ModalDamping {
    modes: Vec<Mode>,
    characters: Vec<Character>,
    table3_match: [Option<usize>; 8],
    matrix: DMatrix<f64>,
    /// The undamped modes, MΦ and their ratios (for a stepper of the classically damped model).
    undamped: UndampedModes,
    mass_shapes: DMatrix<f64>,
    ratios: Vec<f64>,
}

/// Modal damping C = M Φ diag(2 ζ ω) Φᵀ M (Table 3): each undamped mode gets the ratio of the
/// Table 3 mode of its character (in ascending frequency within a character), the others
/// `damping.higher_modes`. The modes are solved with the explicit inverse factor, the form
/// the reference outputs were computed with.
fn add_modal_damping(model: &mut SupportDrivenModel, layout: &Layout, parameters: &SeatedHumanParameters, detail: ModeDetail) -> Result<ModalDamping, PhysicsError> {
    // Reduction::ExplicitInverseFactor with the factor the kinematics hold (the modes kept
    // there when the stiffness is the one last solved).
    let undamped = model.reduced.kinematics.undamped_modes(&model.reduced.stiffness).map_err(|e| PhysicsError::Failed(e.to_string()))?;
    if let Some(i) = undamped.angular_frequencies_rad_s.iter().position(|w| *w <= 0.0) {
        return Err(PhysicsError::Failed(format!("mode {} has a non-positive stiffness eigenvalue 0", i + 1)));
    }
    let full_shapes = &model.reduced.kinematics.basis * &undamped.shapes;
    let mut characters = Vec::with_capacity(undamped.len());
    let mut modes = Vec::with_capacity(undamped.len());
    for (c, omega) in undamped.angular_frequencies_rad_s.iter().enumerate() {
        let shape = &full_shapes.as_slice()[c * full_shapes.nrows()..(c + 1) * full_shapes.nrows()];
        let (character, fractions) = classify(&model.assembly, &model.reduced.kinematics.coordinate_offsets, &model.reduced.kinematics.full_mass, layout, shape);
        characters.push(character);
        let (description, shares) = match detail {
            ModeDetail::Described => {
                let shares = kinetic_energy_shares(&model.assembly, &fractions);
                (describe(character, &shares), shares)
            }
            ModeDetail::FrequenciesOnly => (String::new(), Vec::new()),
        };
        let frequency_hz = omega / (2.0 * std::f64::consts::PI);
        modes.push(Mode { index: c + 1, frequency_hz, damping_ratio: parameters.damping.higher_modes, description, kinetic_energy_shares: shares });
    }
    let mut table3_match = [None; 8];
    for (t, (character, occurrence)) in TABLE3_CHARACTERS.iter().enumerate() {
        table3_match[t] = characters.iter().enumerate().filter(|(_, ch)| *ch == character).map(|(i, _)| i).nth(*occurrence);
        if let Some(i) = table3_match[t] {
            modes[i].damping_ratio = parameters.damping.table3[t];
            if detail == ModeDetail::Described {
                modes[i].description = format!("Table 3 mode {}: {}", t + 1, modes[i].description);
            }
        }
    }
    let ratios: Vec<f64> = modes.iter().map(|m| m.damping_ratio).collect();
    let mass_shapes = &model.reduced.kinematics.mass * &undamped.shapes;
    let matrix = modal::modal_damping_of_mass_shapes(&mass_shapes, &undamped.angular_frequencies_rad_s, &ratios).map_err(|e| PhysicsError::Failed(e.to_string()))?;
    model.add_damping(&matrix)?;
    Ok(ModalDamping { modes, characters, table3_match, matrix, undamped, mass_shapes, ratios })
}

/// Optional discrete disc dampers (Extensions) on the axial elongation rate of the lumbar
/// discs and the torso/L3 disc: internal elements, so they enter the equation of motion but,
/// unlike the modal damping, have no reaction on the supports (the seat force keeps the
/// modal damping only).
fn add_disc_dampers(model: &mut SupportDrivenModel, layout: &Layout, damping_ns_per_m: f64) {
    if damping_ns_per_m <= 0.0 {
        return;
    }
    let nq = model.reduced.kinematics.full_size;
    let discs = layout.disc_springs.iter().chain(std::iter::once(&layout.torso_l3_disc_spring));
    for &spring in discs {
        let g = model.assembly.spring_strain(&model.assembly.springs[spring]).rows;
        let axial = g.view((0, 0), (1, nq)) * &model.reduced.kinematics.basis; // 1 × n: axial elongation per y
        let added = axial.transpose() * &axial * damping_ns_per_m;
        model.damping += added;
    }
}

/// Where the optional seat cushion's states sit: the dynamic deflection w of the cushion top
/// relative to the seat pan (z up) after the floor states, with a top mass also its rate ẇ.
#[derive(Debug, Clone, Copy)]
struct CushionStates {
    present: bool,
    top_mass: bool,
    /// Index of w in the state vector.
    deflection: usize,
}

/// The pelvis–seat spring's strain and axis, which the seat force, the cushion and the
/// tissue law share.
struct SeatSpring {
    strain: ElementStrain,
    axis: Vector2<f64>,
    axial_n_per_m: f64,
}

/// The moving bodies' masses and where their x, z coordinates are among the nq full ones.
struct BodyInertia {
    full_size: usize,
    /// (offset of x, mass [kg]), ascending in offset.
    bodies: Vec<(usize, f64)>,
}

impl BodyInertia {
    /// Σ m (ẍ, z̈) over the bodies for each column of full-coordinate accelerations `values`
    /// (nq × columns, by columns): the 2 × columns inertial forces [N]. The product of the
    /// 2 × nq mass rows with the accelerations over their nonzero entries only, the terms
    /// added in the order of the coordinates.
    fn forces(&self, values: &[f64]) -> DMatrix<f64> {
        let columns = values.len() / self.full_size;
        let mut total = DMatrix::zeros(2, columns);
        for (column, sums) in values.chunks_exact(self.full_size).zip(total.as_mut_slice().chunks_exact_mut(2)) {
            for &(offset, mass_kg) in &self.bodies {
                sums[0] += mass_kg * column[offset];
                sums[1] += mass_kg * column[offset + 1];
            }
        }
        total
    }
}

/// The state space under construction: A and B of the support-driven model (widened by the
/// cushion states) and the output rows C, D, y₀, addressed by [`Output`].
struct OutputBuilder<'a> {
    model: &'a SupportDrivenModel,
    layout: &'a Layout,
    extensions: &'a Extensions,
    dof: usize,
    feet_free: bool,
    cushion: CushionStates,
    accelerations: CoordinateAccelerations,
    /// Absolute accelerations of the full coordinates per unit cushion lift w (nq × 1).
    cushion_accelerations: Option<DMatrix<f64>>,
    /// The moving bodies' masses at their x coordinates (z is the next one).
    inertia: BodyInertia,
    total_mass_kg: f64,
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
    y0: DVector<f64>,
}

impl<'a> OutputBuilder<'a> {
    /// A and B from the model with room for the cushion states; empty output rows; the
    /// bodies' masses for the feet force (the foot moves with its support and counts in the
    /// total mass).
    fn new(model: &'a SupportDrivenModel, layout: &'a Layout, parameters: &'a SeatedHumanParameters) -> Self {
        let present = parameters.extensions.cushion_stiffness_n_per_m > 0.0;
        let top_mass = present && parameters.extensions.cushion_mass_kg > 0.0;
        let cushion = CushionStates { present, top_mass, deflection: model.state_count() };
        let nx = model.state_count() + usize::from(present) + usize::from(top_mass);
        let normalised = model.mass_normalised();
        let (a_model, b_model) = model.state_matrices_with(&normalised);
        // Widened by zero rows and columns for the cushion states (as they are without).
        let a = if a_model.shape() == (nx, nx) { a_model } else { a_model.resize(nx, nx, 0.0) };
        let b = if b_model.shape() == (nx, INPUTS.len()) { b_model } else { b_model.resize(nx, INPUTS.len(), 0.0) };
        let nq = model.reduced.kinematics.full_size;
        let mut total_mass_kg = layout.foot_mass_kg;
        let mut inertia = BodyInertia { full_size: nq, bodies: Vec::with_capacity(model.assembly.bodies.len()) };
        for (i, body) in model.assembly.bodies.iter().enumerate() {
            inertia.bodies.push((model.reduced.kinematics.coordinate_offsets[i], body.mass_kg));
            total_mass_kg += body.mass_kg;
        }
        // In the order of the coordinates, as the sum over all of them adds the terms.
        inertia.bodies.sort_by_key(|&(offset, _)| offset);
        let ny = OUTPUT_TABLE.len();
        OutputBuilder {
            model,
            layout,
            extensions: &parameters.extensions,
            dof: model.dof(),
            feet_free: !parameters.feet_on_seat,
            cushion,
            accelerations: model.coordinate_accelerations_with(&normalised),
            cushion_accelerations: None,
            inertia,
            total_mass_kg,
            a,
            b,
            c: DMatrix::zeros(ny, nx),
            d: DMatrix::zeros(ny, INPUTS.len()),
            y0: DVector::zeros(ny),
        }
    }

    /// Disc forces (Table 2 disc springs L3/L4, L4/L5, L5/S1): compression = −k_axial ·
    /// elongation; anterior shear of the upper body = −k_perp · (perpendicular displacement,
    /// whose direction points backwards); the relative floor displacement strains them too.
    fn disc_forces(&mut self) {
        let n = self.dof;
        for (&spring_index, (compression, shear)) in self.layout.disc_springs.iter().zip(DISC_OUTPUTS) {
            let spring = &self.model.assembly.springs[spring_index];
            let strain = self.model.spring_strain(spring_index);
            for (output, k, r) in [(compression, spring.axial_n_per_m, 0), (shear, spring.perpendicular_n_per_m, 1)] {
                let row = output.row();
                for col in 0..n {
                    self.c[(row, col)] = -k * strain.per_coordinate[(r, col)];
                }
                if self.feet_free {
                    for i in 0..2 {
                        self.c[(row, 2 * n + i)] = -k * strain.per_support[(r, 2 + i)];
                    }
                }
                self.y0[row] = -k * strain.static_value[(r, 0)];
            }
        }
    }

    /// The seat pan's share of the modal damping reaction −S_panᵀ C ẏ (2 × n). The seat frame
    /// carries the pelvis–seat spring and, when present, the support contact (backrest/hands);
    /// with K_u = K_u,pan + K_u,contact, S_seat = S_pan + S_contact, S_contact = −K⁻¹ K_u,contact:
    /// the contact's share closes through feet_* like its elastic force.
    fn seat_damping_reaction(&self, modal_damping: &DMatrix<f64>) -> Result<DMatrix<f64>, PhysicsError> {
        let mut s_pan = self.model.influence.columns(0, 2).into_owned();
        if let Some(contact) = self.layout.support_contact_spring {
            let k_u_contact = self.model.spring_support_coupling(contact, &[0, 1]); // n × 2
            let s_contact = -self.model.solve_stiffness(&k_u_contact)?;
            s_pan -= s_contact;
        }
        Ok(-(s_pan.transpose() * modal_damping))
    }

    /// Seat cushion (Extensions): the pelvis–seat spring's lower end rides on the cushion
    /// top, w above the pan. A lift w acts on the body like a seat-z displacement of that
    /// spring alone: generalized force −k_w w with k_w = K_u,pan[:, z].
    fn couple_cushion(&mut self) {
        let n = self.dof;
        let k_w = self.model.spring_support_coupling(self.layout.seat_spring, &[1]); // n × 1
        let minv_kw = self.model.mass_inverse() * &k_w;
        for i in 0..n {
            self.a[(n + i, self.cushion.deflection)] = -minv_kw[(i, 0)];
        }
        self.cushion_accelerations = Some(-(&self.model.reduced.kinematics.basis * &minv_kw));
    }

    /// Seat force on the body: −(k_a e_a n + k_p e_p n⊥) of the pelvis–seat spring plus the
    /// damping reaction (see [`OutputBuilder::seat_damping_reaction`]); a cushion lift w adds
    /// k_a·(w·n)·n, and the cushion top passes the pan force on.
    fn seat_force(&mut self, modal_damping: &DMatrix<f64>) -> Result<SeatSpring, PhysicsError> {
        let n = self.dof;
        let spring = &self.model.assembly.springs[self.layout.seat_spring];
        let strain = self.model.spring_strain(self.layout.seat_spring);
        let (axis, k_a, k_p) = (spring.geometry.axis, spring.axial_n_per_m, spring.perpendicular_n_per_m);
        let perpendicular = Vector2::new(-axis.y, axis.x);
        let damping_reaction = self.seat_damping_reaction(modal_damping)?;
        if self.cushion.present {
            self.couple_cushion();
        }
        let elastic = |axial: f64, perpendicular_strain: f64, na: f64, np: f64| -(k_a * axial * na + k_p * perpendicular_strain * np);
        for (output, dir) in [(Output::SeatForceX, 0usize), (Output::SeatForceZ, 1usize)] {
            let (row, na, np) = (output.row(), axis[dir], perpendicular[dir]);
            for col in 0..n {
                self.c[(row, col)] = elastic(strain.per_coordinate[(0, col)], strain.per_coordinate[(1, col)], na, np);
                self.c[(row, n + col)] = damping_reaction[(dir, col)];
            }
            if self.feet_free {
                for i in 0..2 {
                    self.c[(row, 2 * n + i)] = elastic(strain.per_support[(0, 2 + i)], strain.per_support[(1, 2 + i)], na, np);
                }
            }
            if self.cushion.present {
                self.c[(row, self.cushion.deflection)] = k_a * axis.y * na;
            }
            self.y0[row] = elastic(strain.static_value[0], strain.static_value[1], na, np);
        }
        if self.cushion.present {
            let pan_force = self.c.row(Output::SeatForceZ.row()).transpose();
            cushion_top_dynamics(&mut self.a, &mut self.b, &pan_force, self.cushion.deflection, self.extensions, &self.model.input_map);
        }
        Ok(SeatSpring { strain, axis, axial_n_per_m: k_a })
    }

    /// Feet force: Newton's law for the whole body closed with the seat force,
    /// feet = Σ m (a + g) − seat, the foot moving with its support (the floor, or the seat
    /// when the feet rest on it); so seat + feet equals the total inertial force plus weight.
    fn feet_force(&mut self) {
        let n = self.dof;
        let nx = self.c.ncols();
        let total_y = self.inertia.forces(self.accelerations.per_coordinate.as_slice());
        let total_ydot = self.inertia.forces(self.accelerations.per_rate.as_slice());
        let mut total_u = self.inertia.forces(self.accelerations.per_input.as_slice());
        for dir in 0..2 {
            for col in 0..INPUTS.len() {
                total_u[(dir, col)] += self.layout.foot_mass_kg * self.model.input_map[(2 + dir, col)];
            }
        }
        // Σ m (ẍ, z̈) per unit cushion lift, for both directions at once.
        let total_w = self.cushion_accelerations.as_ref().map(|accel_w| self.inertia.forces(accel_w.as_slice()));
        let pairs = [(Output::FeetForceX, Output::SeatForceX, 0usize), (Output::FeetForceZ, Output::SeatForceZ, 1usize)];
        for (feet, seat, dir) in pairs {
            let (row, seat_row) = (feet.row(), seat.row());
            for col in 0..n {
                self.c[(row, col)] = total_y[(dir, col)] - self.c[(seat_row, col)];
                self.c[(row, n + col)] = total_ydot[(dir, col)] - self.c[(seat_row, n + col)];
            }
            for col in 2 * n..nx {
                self.c[(row, col)] = -self.c[(seat_row, col)];
            }
            if let Some(total_w) = &total_w {
                self.c[(row, self.cushion.deflection)] += total_w[(dir, 0)];
            }
            for col in 0..INPUTS.len() {
                self.d[(row, col)] = total_u[(dir, col)];
            }
            let weight = if dir == 1 { self.total_mass_kg * GRAVITY_M_PER_S2 } else { 0.0 };
            self.y0[row] = weight - self.y0[seat_row];
        }
    }

    /// With a cushion top mass, the plate under the cushion measures the cushion spring ∥
    /// damper force −k_c w − c_c ẇ = F_pan + m_c (ẅ + a_seat,z), statically F_pan + m_c g
    /// (the feet rows keep the force on the body, F_pan).
    fn cushion_plate_force(&mut self) {
        let (e, row, iw) = (self.extensions, Output::SeatForceZ.row(), self.cushion.deflection);
        self.c.row_mut(row).fill(0.0);
        self.c[(row, iw)] = -e.cushion_stiffness_n_per_m;
        self.c[(row, iw + 1)] = -e.cushion_damping_ns_per_m;
        self.y0[row] += e.cushion_mass_kg * GRAVITY_M_PER_S2;
    }

    /// Full coordinate (and the output) of each body acceleration output: head x, z, pelvis
    /// z, torso z of the centres of gravity.
    fn acceleration_coordinates(&self) -> [(Output, usize); 4] {
        let at = |body: usize, dir: usize| self.model.reduced.kinematics.coordinate_offsets[body] + dir;
        let l = self.layout;
        [
            (Output::HeadAccelerationX, at(l.head, 0)),
            (Output::HeadAccelerationZ, at(l.head, 1)),
            (Output::PelvisAccelerationZ, at(l.pelvis, 1)),
            (Output::TorsoAccelerationZ, at(l.torso, 1)),
        ]
    }

    /// Absolute accelerations q̈ = −T M⁻¹(C ẏ + K y) + D_q ü of the centres of gravity.
    fn body_accelerations(&mut self) {
        let n = self.dof;
        for (output, q) in self.acceleration_coordinates() {
            let row = output.row();
            for col in 0..n {
                self.c[(row, col)] = self.accelerations.per_coordinate[(q, col)];
                self.c[(row, n + col)] = self.accelerations.per_rate[(q, col)];
            }
            if let Some(accel_w) = &self.cushion_accelerations {
                self.c[(row, self.cushion.deflection)] = accel_w[(q, 0)];
            }
            for col in 0..INPUTS.len() {
                self.d[(row, col)] = self.accelerations.per_input[(q, col)];
            }
        }
    }
}

impl OutputBuilder<'_> {
    /// Pelvis–seat tissue law (Extensions::pelvis_tissue_softening_per_m): the deviation φ of
    /// the spring's axial tension from its linear value k_a·e acts like the linear tension:
    /// generalized force −g_yᵀφ on the body (g_y: the spring's axial elongation per y), −φ·n
    /// in the pan force (which the cushion top passes on), and through the body accelerations
    /// in the feet force and the acceleration outputs. Sensed: the dynamic axial elongation e
    /// (y, the floor states, and the cushion lift w, which shortens the spring by w·n_z).
    fn pelvis_tissue(&self, seat: &SeatSpring) -> super::PelvisTissue {
        let n = self.dof;
        let (nx, ny) = (self.c.ncols(), self.c.nrows());
        let (axis, per_y, per_u) = (seat.axis, &seat.strain.per_coordinate, &seat.strain.per_support);
        let g_y = per_y.row(0).transpose(); // n
        let minv_g = self.model.mass_inverse() * &g_y;
        let mut state_column = DVector::zeros(nx);
        for i in 0..n {
            state_column[n + i] = -minv_g[i];
        }
        let accel_phi = -(&self.model.reduced.kinematics.basis * &minv_g); // nq: absolute accelerations per unit φ
        let mut output_column = DVector::zeros(ny);
        let (sx, sz) = (Output::SeatForceX.row(), Output::SeatForceZ.row());
        output_column[sx] = -axis.x;
        output_column[sz] = -axis.y;
        // φ enters the top's equation through F_pan (−φ·n_z): ẇ's row when massless, ẅ's
        // with a top mass, whose plate force then does not feel φ directly.
        let iw = self.cushion.deflection;
        if self.cushion.top_mass {
            state_column[iw + 1] = axis.y / self.extensions.cushion_mass_kg;
        } else if self.cushion.present {
            state_column[iw] = axis.y / self.extensions.cushion_damping_ns_per_m;
        }
        let total_phi = self.inertia.forces(accel_phi.as_slice());
        output_column[Output::FeetForceX.row()] = total_phi[0] - output_column[sx];
        output_column[Output::FeetForceZ.row()] = total_phi[1] - output_column[sz];
        if self.cushion.top_mass {
            output_column[sz] = 0.0;
        }
        for (output, q) in self.acceleration_coordinates() {
            output_column[output.row()] = accel_phi[q];
        }
        let mut sensed_row = DVector::zeros(nx);
        for col in 0..n {
            sensed_row[col] = per_y[(0, col)];
        }
        if self.feet_free {
            for i in 0..2 {
                sensed_row[2 * n + i] = per_u[(0, 2 + i)];
            }
        }
        if self.cushion.present {
            sensed_row[iw] = -axis.y;
        }
        super::PelvisTissue {
            coupling: ScalarFeedback { state_column, output_column, sensed_row },
            axial_stiffness_n_per_m: seat.axial_n_per_m,
            softening_per_m: self.extensions.pelvis_tissue_softening_per_m,
        }
    }

    /// The state space with its signals: the dynamic reduced coordinates and their rates,
    /// the relative floor states, the cushion states; inputs [`INPUTS`]; outputs from
    /// [`OUTPUT_TABLE`] (names and units).
    fn into_state_space(self, names: &CoordinateNames) -> StateSpace {
        let nx = self.a.nrows();
        let mut states: Vec<Signal> = Vec::with_capacity(nx);
        for name in &names.coordinates {
            states.push(Signal { name: name.clone(), unit: String::new(), description: "dynamic reduced coordinate (relative to the quasi-static position)".into() });
        }
        for name in &names.rates {
            states.push(Signal { name: name.clone(), unit: String::new(), description: "rate of the dynamic reduced coordinate".into() });
        }
        for (name, unit) in FLOOR_STATE_SIGNALS.iter().take(self.model.floor_state_count()) {
            states.push(Signal { name: name.to_string(), unit: unit.to_string(), description: FLOOR_STATE_DESCRIPTION.into() });
        }
        if self.cushion.present {
            states.push(Signal { name: "cushion_dz".into(), unit: "m".into(), description: "dynamic deflection of the seat cushion top relative to the seat pan (z up)".into() });
        }
        if self.cushion.top_mass {
            states.push(Signal { name: "cushion_vz".into(), unit: "m/s".into(), description: "rate of the seat cushion top's deflection relative to the seat pan (z up)".into() });
        }
        StateSpace {
            a: self.a,
            b: self.b,
            c: self.c,
            d: self.d,
            output_offset: self.y0,
            states,
            inputs: INPUTS.iter().map(|n| Signal { name: n.to_string(), unit: "m/s2".into(), description: "absolute support acceleration".into() }).collect(),
            outputs: OUTPUT_TABLE.iter().map(|o| Signal { name: o.name.to_string(), unit: o.unit.to_string(), description: String::new() }).collect(),
        }
    }
}

/// Static pitches of torso and pelvis under gravity, F and M (equations 3–4: both should
/// be small, the paper's F and M keep the torso erect), with the Table 3 match.
fn diagnostics(model: &SupportDrivenModel, table3_match: [Option<usize>; 8], characters: Vec<Character>, layout: Layout) -> Diagnostics {
    let q = &model.reduced.kinematics.basis * &model.eta_static;
    let pitch = |body: usize| q[model.reduced.kinematics.coordinate_offsets[body] + 2];
    Diagnostics { static_torso_pitch_rad: pitch(layout.torso), static_pelvis_pitch_rad: pitch(layout.pelvis), table3_match, characters, layout }
}

/// The cushion top's rows of A and B (state w at `iw`, with a top mass ẇ at `iw + 1`), from
/// the dynamic pan force on the body F_pan = `pan_force`·x, which the top passes on.
/// Massless: k_c w + c_c ẇ + F_pan = 0, so ẇ = −(k_c w + F_pan)/c_c. With mass m_c (the top
/// moves absolutely with ẅ + a_seat,z): m_c (ẅ + a_seat,z) = −k_c w − c_c ẇ − F_pan.
fn cushion_top_dynamics(a: &mut DMatrix<f64>, b: &mut DMatrix<f64>, pan_force: &DVector<f64>, iw: usize, e: &super::Extensions, input_map: &DMatrix<f64>) {
    let (kc, cc, mc) = (e.cushion_stiffness_n_per_m, e.cushion_damping_ns_per_m, e.cushion_mass_kg);
    if mc > 0.0 {
        let iv = iw + 1;
        a[(iw, iv)] = 1.0;
        for col in 0..a.ncols() {
            a[(iv, col)] = -pan_force[col] / mc;
        }
        a[(iv, iw)] -= kc / mc;
        a[(iv, iv)] -= cc / mc;
        // The seat pan's z acceleration (effective support input 1).
        for col in 0..b.ncols() {
            b[(iv, col)] = -input_map[(1, col)];
        }
    } else {
        for col in 0..a.ncols() {
            a[(iw, col)] = -pan_force[col] / cc;
        }
        a[(iw, iw)] -= kc / cc;
    }
}

/// A mode's character, and the fraction of its kinetic energy in each body (by index).
fn classify(
    assembly: &crate::mechanics::multibody::Assembly,
    offsets: &[usize],
    full_mass: &DMatrix<f64>,
    layout: &Layout,
    shape: &[f64],
) -> (Character, Vec<f64>) {
    let mut total = 0.0;
    let mut per_body = vec![[0.0f64; 3]; assembly.bodies.len()];
    for (i, b) in assembly.bodies.iter().enumerate() {
        let o = offsets[i];
        let dofs = if b.inertia_kg_m2.is_some() { 3 } else { 2 };
        for d in 0..dofs {
            let e = full_mass[(o + d, o + d)] * shape[o + d] * shape[o + d];
            per_body[i][d] = e;
            total += e;
        }
    }
    let share = |bodies: &[usize]| bodies.iter().map(|&i| per_body[i].iter().sum::<f64>()).sum::<f64>() / total;
    let arm = share(&[layout.upper_arm, layout.forearm]);
    let viscera = share(&layout.viscera);
    let vertebrae = share(&layout.vertebrae);
    let head_neck = share(&[layout.head, layout.neck]);
    let legs = share(&[layout.thigh, layout.lower_leg]);
    let vertical: f64 = per_body.iter().map(|e| e[1]).sum::<f64>() / total;
    let viscera_vertical: f64 = layout.viscera.iter().map(|&i| per_body[i][1]).sum::<f64>();
    let viscera_horizontal: f64 = layout.viscera.iter().map(|&i| per_body[i][0]).sum::<f64>();
    // The largest group decides a local mode (arm, viscera); at least 40 % of the kinetic
    // energy must sit there, so that coupled trunk modes stay trunk modes.
    let upper_trunk = share(&[layout.head, layout.neck, layout.torso]);
    let lower_trunk = share(&[layout.pelvis, layout.thigh, layout.lower_leg]);
    let largest = [arm, viscera, vertebrae, upper_trunk, lower_trunk].into_iter().fold(0.0, f64::max);
    let character = if arm >= 0.4 && arm == largest {
        Character::Shoulder
    } else if viscera >= 0.4 && viscera == largest {
        if viscera_vertical >= viscera_horizontal { Character::VisceraVertical } else { Character::VisceraHorizontal }
    } else if vertebrae > 0.3 || head_neck > 0.6 || legs > 0.6 {
        Character::Local
    } else if vertical > 0.5 {
        Character::Vertical
    } else {
        Character::SpinalBending
    };
    (character, per_body.iter().map(|e| e.iter().sum::<f64>() / total).collect())
}

/// The bodies' names with their fractions of a mode's kinetic energy, largest first.
fn kinetic_energy_shares(assembly: &crate::mechanics::multibody::Assembly, fractions: &[f64]) -> Vec<(String, f64)> {
    let mut shares: Vec<(String, f64)> = assembly.bodies.iter().zip(fractions).map(|(b, &f)| (b.name.clone(), f)).collect();
    shares.sort_by(|a, b| b.1.total_cmp(&a.1));
    shares
}

fn describe(character: Character, shares: &[(String, f64)]) -> String {
    let kind = match character {
        Character::SpinalBending => "spinal bending",
        Character::Vertical => "vertical",
        Character::Shoulder => "local mode, shoulder",
        Character::VisceraVertical => "local mode, viscera, vertical",
        Character::VisceraHorizontal => "local mode, viscera, horizontal",
        Character::Local => "local mode",
    };
    // One string written in place (a retune describes every mode anew).
    use std::fmt::Write;
    let mut text = format!("{kind} (");
    for (i, (name, share)) in shares.iter().take(3).filter(|(_, s)| *s > 0.05).enumerate() {
        let _ = write!(text, "{}{name} {:.0} %", if i > 0 { ", " } else { "" }, share * 100.0);
    }
    text.push(')');
    text
}
