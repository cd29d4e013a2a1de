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
use super::{Mode, SeatedHuman, SeatedHumanParameters, INPUTS, OUTPUTS};
use crate::models::PhysicsError;
use crate::mechanics::multibody::{Anchor, GRAVITY_M_PER_S2};
use crate::numerics::feedback::ScalarFeedback;
use crate::numerics::state_space::{Signal, StateSpace};
use nalgebra::{DMatrix, DVector};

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

pub(super) fn build(parameters: &SeatedHumanParameters, geometry: &ReconstructedGeometry) -> Result<SeatedHuman, PhysicsError> {
    let (assembly, layout) = assembly::build(parameters, geometry);
    let reduced = assembly.reduce().map_err(PhysicsError::Failed)?;
    let n = reduced.mass.nrows();
    let nq = reduced.full_size;
    let m = &reduced.mass;
    let k = &reduced.stiffness;

    // Static equilibrium.
    let k_lu = k.clone().lu();
    let eta_static = k_lu.solve(&reduced.load).ok_or_else(|| PhysicsError::Failed("stiffness matrix is singular".into()))?;
    let s = -k_lu.solve(&reduced.stiffness_support).ok_or_else(|| PhysicsError::Failed("stiffness matrix is singular".into()))?;
    let l = m * &s + &reduced.mass_support;

    // Undamped modes: Cholesky of M, symmetric eigenproblem of L⁻¹ K L⁻ᵀ.
    let chol = m.clone().cholesky().ok_or_else(|| PhysicsError::Failed("mass matrix is not positive definite".into()))?;
    let l_inv = chol.l().try_inverse().ok_or_else(|| PhysicsError::Failed("mass matrix is singular".into()))?;
    let a_sym = &l_inv * k * l_inv.transpose();
    let a_sym = (&a_sym + a_sym.transpose()) * 0.5;
    let eig = nalgebra::SymmetricEigen::new(a_sym);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let mut omegas = Vec::with_capacity(n);
    let mut shapes = DMatrix::zeros(n, n);
    for (c, &i) in order.iter().enumerate() {
        let lambda = eig.eigenvalues[i];
        if lambda <= 0.0 {
            return Err(PhysicsError::Failed(format!("mode {} has a non-positive stiffness eigenvalue {lambda}", c + 1)));
        }
        omegas.push(lambda.sqrt());
        let shape = l_inv.transpose() * eig.eigenvectors.column(i);
        shapes.column_mut(c).copy_from(&shape);
    }

    // Mode characters from the kinetic energy of each mode in full coordinates.
    let full_shapes = &reduced.basis * &shapes;
    let mut characters = Vec::with_capacity(n);
    let mut modes = Vec::with_capacity(n);
    for c in 0..n {
        let (character, shares) = classify(&assembly, &reduced.coordinate_offsets, &reduced.full_mass, &layout, &full_shapes.column(c).into_owned());
        characters.push(character);
        let description = describe(character, &shares);
        modes.push(Mode {
            index: c + 1,
            frequency_hz: omegas[c] / (2.0 * std::f64::consts::PI),
            damping_ratio: parameters.damping.higher_modes,
            description,
            kinetic_energy_shares: shares,
        });
    }
    // Assign Table 3 modes by character, in ascending frequency within each character.
    let mut table3_match = [None; 8];
    for (t, (character, occurrence)) in TABLE3_CHARACTERS.iter().enumerate() {
        table3_match[t] = characters.iter().enumerate().filter(|(_, ch)| *ch == character).map(|(i, _)| i).nth(*occurrence);
        if let Some(i) = table3_match[t] {
            modes[i].damping_ratio = parameters.damping.table3[t];
            modes[i].description = format!("Table 3 mode {}: {}", t + 1, modes[i].description);
        }
    }

    // Modal damping C = M Φ diag(2 ζ ω) Φᵀ M.
    let modal = DMatrix::from_diagonal(&DVector::from_iterator(n, (0..n).map(|c| 2.0 * modes[c].damping_ratio * omegas[c])));
    let mphi = m * &shapes;
    let damping = &mphi * modal * mphi.transpose();
    let damping = (&damping + damping.transpose()) * 0.5;

    // Optional discrete disc dampers (Extensions): internal elements, so they enter the
    // equation of motion but, unlike the modal damping, have no reaction on the supports
    // (the seat-force row below keeps the modal damping only).
    let modal_damping = damping.clone();
    let mut damping = damping;
    let c_disc = parameters.extensions.disc_damping_ns_per_m;
    if c_disc > 0.0 {
        let t_full = &reduced.basis;
        let mut discs: Vec<usize> = layout.disc_springs.to_vec();
        if let Some(top) = assembly.springs.iter().position(|sp| sp.name == "torso/L3 disc") {
            discs.push(top);
        }
        for sp in discs {
            let g = assembly.spring_strain(&assembly.springs[sp]).rows;
            let axial = g.view((0, 0), (1, nq)) * t_full; // 1 × n: axial elongation per y
            damping += axial.transpose() * &axial * c_disc;
        }
    }

    // ---- State space ----
    let feet_free = !parameters.feet_on_seat;
    // Optional seat cushion: one more state, the dynamic deflection w of the cushion top
    // relative to the seat pan (z up), after the floor states; with a top mass also its
    // rate ẇ (second order).
    let cushion = parameters.extensions.cushion_stiffness_n_per_m > 0.0;
    let top_mass = cushion && parameters.extensions.cushion_mass_kg > 0.0;
    let iw = 2 * n + if feet_free { 4 } else { 0 };
    let nx = iw + usize::from(cushion) + usize::from(top_mass);
    let nu = INPUTS.len();
    let ny = OUTPUTS.len();
    // Effective support accelerations (seat x, z, floor x, z) from the inputs.
    let mut input_map = DMatrix::zeros(4, nu);
    input_map[(0, 0)] = 1.0;
    input_map[(1, 1)] = 1.0;
    if feet_free {
        input_map[(2, 2)] = 1.0;
        input_map[(3, 3)] = 1.0;
    } else {
        input_map[(2, 0)] = 1.0;
        input_map[(3, 1)] = 1.0;
    }
    let m_inv = chol.inverse();
    let minv_k = &m_inv * k;
    let minv_c = &m_inv * &damping;
    let minv_l = &m_inv * &l * &input_map;

    let mut a = DMatrix::zeros(nx, nx);
    let mut b = DMatrix::zeros(nx, nu);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    a.view_mut((n, 0), (n, n)).copy_from(&(-&minv_k));
    a.view_mut((n, n), (n, n)).copy_from(&(-&minv_c));
    b.view_mut((n, 0), (n, nu)).copy_from(&(-&minv_l));
    if feet_free {
        // d = floor − seat displacement, ḋ.
        for i in 0..2 {
            a[(2 * n + i, 2 * n + 2 + i)] = 1.0;
            b[(2 * n + 2 + i, 2 + i)] = 1.0;
            b[(2 * n + 2 + i, i)] = -1.0;
        }
    }

    // Absolute accelerations of the full coordinates: q̈ = −T M⁻¹(C ẏ + K y) + D_q ü.
    let t = &reduced.basis;
    let accel_y = -(t * &minv_k); // nq × n
    let accel_ydot = -(t * &minv_c);
    let accel_u = (&reduced.support_map - t * &m_inv * &reduced.mass_support) * &input_map; // nq × nu

    let mut c = DMatrix::zeros(ny, nx);
    let mut d = DMatrix::zeros(ny, nu);
    let mut y0 = DVector::zeros(ny);

    // Strain of a spring in y (and d): rows 3 × n, plus static strain.
    let t_aug = {
        let mut x = DMatrix::zeros(nq + 4, n);
        x.view_mut((0, 0), (nq, n)).copy_from(t);
        x
    };
    let influence_aug = {
        // Full [q; u] per unit support displacement, quasi-static: T S + P, and u itself.
        let mut x = DMatrix::zeros(nq + 4, 4);
        x.view_mut((0, 0), (nq, 4)).copy_from(&(t * &s + &reduced.support_map));
        for i in 0..4 {
            x[(nq + i, i)] = 1.0;
        }
        x
    };
    let eta_aug = &t_aug * &eta_static;
    let strain = |spring: usize| {
        let g = assembly.spring_strain(&assembly.springs[spring]).rows;
        let per_y = &g * &t_aug;
        let per_u = &g * &influence_aug; // zero for a common translation of all supports
        let static_strain = &g * &eta_aug;
        (per_y, per_u, static_strain)
    };

    // Disc forces.
    for (j, &sp) in layout.disc_springs.iter().enumerate() {
        let spring = &assembly.springs[sp];
        let (per_y, per_u, st) = strain(sp);
        let (row_c, row_s) = (2 * j, 2 * j + 1);
        // Compression = −k_axial · elongation; anterior shear of the upper body = −k_perp ·
        // (perpendicular displacement, whose direction points backwards).
        for col in 0..n {
            c[(row_c, col)] = -spring.axial_n_per_m * per_y[(0, col)];
            c[(row_s, col)] = -spring.perpendicular_n_per_m * per_y[(1, col)];
        }
        if feet_free {
            for i in 0..2 {
                c[(row_c, 2 * n + i)] = -spring.axial_n_per_m * per_u[(0, 2 + i)];
                c[(row_s, 2 * n + i)] = -spring.perpendicular_n_per_m * per_u[(1, 2 + i)];
            }
        }
        y0[row_c] = -spring.axial_n_per_m * st[(0, 0)];
        y0[row_s] = -spring.perpendicular_n_per_m * st[(1, 0)];
    }

    // Seat force on the body: −(k_a e_a n + k_p e_p n⊥) + damping share −S_seatᵀ C ẏ.
    let seat = &assembly.springs[layout.seat_spring];
    let (per_y, per_u, st) = strain(layout.seat_spring);
    let n_ax = seat.axis;
    let n_perp = nalgebra::Vector2::new(-n_ax.y, n_ax.x);
    // The seat frame carries the pelvis–seat spring and, when present, the support contact
    // (backrest/hands). Their damping reactions are booked with the support each acts on:
    // with K_u = K_u,pan + K_u,contact (the couplings of y to the seat coordinates through
    // either spring), S_seat = S_pan + S_contact, S_contact = −K⁻¹ K_u,contact; the seat pan
    // takes −S_panᵀ C ẏ, the contact's share closes through feet_* like its elastic force.
    let mut s_pan = s.columns(0, 2).into_owned();
    if let Some(contact) = assembly.springs.iter().find(|sp| sp.name == "support contact") {
        let g = assembly.spring_strain(contact).rows;
        let ks = DMatrix::from_diagonal(&DVector::from_vec(vec![contact.axial_n_per_m, contact.perpendicular_n_per_m, contact.torsional_nm_per_rad]));
        let mut p_seat = DMatrix::zeros(nq + 4, 2);
        p_seat.view_mut((0, 0), (nq, 2)).copy_from(&reduced.support_map.columns(0, 2));
        p_seat[(nq, 0)] = 1.0;
        p_seat[(nq + 1, 1)] = 1.0;
        let k_u_contact = (&g * &t_aug).transpose() * &ks * (&g * &p_seat); // n × 2
        let s_contact = -k_lu.solve(&k_u_contact).ok_or_else(|| PhysicsError::Failed("stiffness matrix is singular".into()))?;
        s_pan -= s_contact;
    }
    let seat_damping = -(s_pan.transpose() * &modal_damping); // 2 × n
    // Seat cushion: the pelvis–seat spring's lower end rides on the cushion top, w above the
    // pan. A lift w acts on the body like a seat-z displacement of that spring alone:
    // generalized force −k_w w with k_w = K_u,pan[:, z] (its coupling to the seat's z), and it
    // adds k_a·(w·n)·n to the pan force (axis n of the spring).
    let cushion_coupling = if cushion {
        let g = assembly.spring_strain(seat).rows;
        let ks = DMatrix::from_diagonal(&DVector::from_vec(vec![seat.axial_n_per_m, seat.perpendicular_n_per_m, seat.torsional_nm_per_rad]));
        let mut p_z = DMatrix::zeros(nq + 4, 1);
        p_z.view_mut((0, 0), (nq, 1)).copy_from(&reduced.support_map.columns(1, 1));
        p_z[(nq + 1, 0)] = 1.0;
        let k_w = (&g * &t_aug).transpose() * &ks * (&g * &p_z); // n × 1
        let minv_kw = &m_inv * &k_w;
        for i in 0..n {
            a[(n + i, iw)] = -minv_kw[(i, 0)];
        }
        Some(-(t * &minv_kw)) // nq × 1: absolute accelerations per unit w
    } else {
        None
    };
    let (row_sx, row_sz, row_fx, row_fz) = (6, 7, 8, 9);
    for (row, dir) in [(row_sx, 0usize), (row_sz, 1usize)] {
        let na = n_ax[dir];
        let np = n_perp[dir];
        for col in 0..n {
            c[(row, col)] = -(seat.axial_n_per_m * per_y[(0, col)] * na + seat.perpendicular_n_per_m * per_y[(1, col)] * np);
            c[(row, n + col)] = seat_damping[(dir, col)];
        }
        if feet_free {
            for i in 0..2 {
                c[(row, 2 * n + i)] = -(seat.axial_n_per_m * per_u[(0, 2 + i)] * na + seat.perpendicular_n_per_m * per_u[(1, 2 + i)] * np);
            }
        }
        if cushion {
            c[(row, iw)] = seat.axial_n_per_m * n_ax.y * na;
        }
        y0[row] = -(seat.axial_n_per_m * st[(0, 0)] * na + seat.perpendicular_n_per_m * st[(1, 0)] * np);
    }
    if cushion {
        let pan_force = c.row(row_sz).transpose();
        cushion_top_dynamics(&mut a, &mut b, &pan_force, iw, &parameters.extensions, &input_map);
    }

    // Total inertial force Σ m a (x, z) of the moving bodies, plus the foot with its support.
    let mut total_mass = layout.foot_mass_kg;
    let mut sum_rows = DMatrix::zeros(2, nq);
    for (i, body) in assembly.bodies.iter().enumerate() {
        let o = reduced.coordinate_offsets[i];
        sum_rows[(0, o)] = body.mass_kg;
        sum_rows[(1, o + 1)] = body.mass_kg;
        total_mass += body.mass_kg;
    }
    let total_y = &sum_rows * &accel_y;
    let total_ydot = &sum_rows * &accel_ydot;
    let mut total_u = &sum_rows * &accel_u;
    // Foot: moves with the floor support (seat when the feet are on the seat).
    for dir in 0..2 {
        for col in 0..nu {
            total_u[(dir, col)] += layout.foot_mass_kg * input_map[(2 + dir, col)];
        }
    }
    for (row, seat_row, dir) in [(row_fx, row_sx, 0usize), (row_fz, row_sz, 1usize)] {
        for col in 0..n {
            c[(row, col)] = total_y[(dir, col)] - c[(seat_row, col)];
            c[(row, n + col)] = total_ydot[(dir, col)] - c[(seat_row, n + col)];
        }
        for col in 2 * n..nx {
            c[(row, col)] = -c[(seat_row, col)];
        }
        if let Some(accel_w) = &cushion_coupling {
            c[(row, iw)] += (&sum_rows * accel_w)[(dir, 0)];
        }
        for col in 0..nu {
            d[(row, col)] = total_u[(dir, col)];
        }
        let weight = if dir == 1 { total_mass * GRAVITY_M_PER_S2 } else { 0.0 };
        y0[row] = weight - y0[seat_row];
    }
    if top_mass {
        // With a top mass, the plate under the cushion measures the cushion spring ∥ damper
        // force −k_c w − c_c ẇ = F_pan + m_c (ẅ + a_seat,z), statically F_pan + m_c g (the
        // feet rows above keep the force on the body, F_pan).
        let e = &parameters.extensions;
        c.row_mut(row_sz).fill(0.0);
        c[(row_sz, iw)] = -e.cushion_stiffness_n_per_m;
        c[(row_sz, iw + 1)] = -e.cushion_damping_ns_per_m;
        y0[row_sz] += e.cushion_mass_kg * GRAVITY_M_PER_S2;
    }

    // Absolute accelerations of head (x, z), pelvis (z), torso (z) centres of gravity.
    let acc = |body: usize, dir: usize| reduced.coordinate_offsets[body] + dir;
    for (row, body, dir) in [(10, layout.head, 0), (11, layout.head, 1), (12, layout.pelvis, 1), (13, layout.torso, 1)] {
        let q = acc(body, dir);
        for col in 0..n {
            c[(row, col)] = accel_y[(q, col)];
            c[(row, n + col)] = accel_ydot[(q, col)];
        }
        if let Some(accel_w) = &cushion_coupling {
            c[(row, iw)] = accel_w[(q, 0)];
        }
        for col in 0..nu {
            d[(row, col)] = accel_u[(q, col)];
        }
    }

    // Pelvis–seat tissue law (Extensions::pelvis_tissue_softening_per_m): the deviation φ of
    // the spring's axial tension from its linear value k_a·e acts like the linear tension:
    // generalized force −g_yᵀφ on the body (g_y: the spring's axial elongation per y), −φ·n
    // in the pan force (which the cushion top passes on), and through the body accelerations
    // in the feet force and the acceleration outputs. Sensed: the dynamic axial elongation e
    // (y, the floor states, and the cushion lift w, which shortens the spring by w·n_z).
    let pelvis_tissue = {
        let g_y = per_y.row(0).transpose(); // n
        let minv_g = &m_inv * &g_y;
        let mut state_column = DVector::zeros(nx);
        for i in 0..n {
            state_column[n + i] = -minv_g[i];
        }
        let accel_phi = -(t * &minv_g); // nq: absolute accelerations per unit φ
        let mut output_column = DVector::zeros(ny);
        output_column[row_sx] = -n_ax.x;
        output_column[row_sz] = -n_ax.y;
        // φ enters the top's equation through F_pan (−φ·n_z): ẇ's row when massless, ẅ's
        // with a top mass, whose plate force then does not feel φ directly.
        if top_mass {
            state_column[iw + 1] = n_ax.y / parameters.extensions.cushion_mass_kg;
        } else if cushion {
            state_column[iw] = n_ax.y / parameters.extensions.cushion_damping_ns_per_m;
        }
        let total_phi = &sum_rows * &accel_phi;
        output_column[row_fx] = total_phi[0] - output_column[row_sx];
        output_column[row_fz] = total_phi[1] - output_column[row_sz];
        if top_mass {
            output_column[row_sz] = 0.0;
        }
        for (row, body, dir) in [(10, layout.head, 0), (11, layout.head, 1), (12, layout.pelvis, 1), (13, layout.torso, 1)] {
            output_column[row] = accel_phi[acc(body, dir)];
        }
        let mut sensed_row = DVector::zeros(nx);
        for col in 0..n {
            sensed_row[col] = per_y[(0, col)];
        }
        if feet_free {
            for i in 0..2 {
                sensed_row[2 * n + i] = per_u[(0, 2 + i)];
            }
        }
        if cushion {
            sensed_row[iw] = -n_ax.y;
        }
        super::PelvisTissue {
            coupling: ScalarFeedback { state_column, output_column, sensed_row },
            axial_stiffness_n_per_m: seat.axial_n_per_m,
            softening_per_m: parameters.extensions.pelvis_tissue_softening_per_m,
        }
    };

    let unit_of = |name: &str| if name.ends_with("_ax") || name.ends_with("_az") { "m/s2" } else { "N" };
    let mut states: Vec<Signal> = Vec::with_capacity(nx);
    let coordinate_names = coordinate_names(&assembly, &reduced.basis, &reduced.coordinate_offsets);
    for name in &coordinate_names {
        states.push(Signal { name: format!("{name}"), unit: String::new(), description: "dynamic reduced coordinate (relative to the quasi-static position)".into() });
    }
    for name in &coordinate_names {
        states.push(Signal { name: format!("der({name})"), unit: String::new(), description: "rate of the dynamic reduced coordinate".into() });
    }
    if feet_free {
        for (name, unit) in [("floor_dx", "m"), ("floor_dz", "m"), ("floor_vx", "m/s"), ("floor_vz", "m/s")] {
            states.push(Signal { name: name.into(), unit: unit.into(), description: "floor displacement/velocity relative to the seat".into() });
        }
    }
    if cushion {
        states.push(Signal { name: "cushion_dz".into(), unit: "m".into(), description: "dynamic deflection of the seat cushion top relative to the seat pan (z up)".into() });
    }
    if top_mass {
        states.push(Signal { name: "cushion_vz".into(), unit: "m/s".into(), description: "rate of the seat cushion top's deflection relative to the seat pan (z up)".into() });
    }
    let state_space = StateSpace {
        a,
        b,
        c,
        d,
        output_offset: y0,
        states,
        inputs: INPUTS.iter().map(|n| Signal { name: n.to_string(), unit: "m/s2".into(), description: "absolute support acceleration".into() }).collect(),
        outputs: OUTPUTS.iter().map(|n| Signal { name: n.to_string(), unit: unit_of(n).into(), description: String::new() }).collect(),
    };

    let pitch = |body: usize| {
        let q = &reduced.basis * &eta_static;
        q[reduced.coordinate_offsets[body] + 2]
    };
    let diagnostics = Diagnostics {
        static_torso_pitch_rad: pitch(layout.torso),
        static_pelvis_pitch_rad: pitch(layout.pelvis),
        table3_match,
        characters,
        layout,
    };
    let _ = Anchor::Seat;
    Ok(SeatedHuman {
        parameters: parameters.clone(),
        total_mass_kg: total_mass,
        coordinate_names,
        mass: m.clone(),
        stiffness: k.clone(),
        damping,
        modes,
        state_space,
        pelvis_tissue,
        diagnostics,
    })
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

/// Names of the reduced coordinates: the full coordinate each basis vector moves most.
fn coordinate_names(assembly: &crate::mechanics::multibody::Assembly, basis: &DMatrix<f64>, offsets: &[usize]) -> Vec<String> {
    let mut names = Vec::with_capacity(basis.ncols());
    for c in 0..basis.ncols() {
        let col = basis.column(c);
        let (imax, _) = col.iter().enumerate().fold((0, 0.0), |acc, (i, v)| if v.abs() > acc.1 { (i, v.abs()) } else { acc });
        let body = offsets.iter().rposition(|&o| o <= imax).unwrap_or(0);
        let dof = ["x", "z", "pitch"][imax - offsets[body]];
        names.push(format!("eta{}_{}_{}", c + 1, assembly.bodies[body].name, dof));
    }
    names
}

/// Kinetic-energy shares of a mode per body, and its character.
fn classify(
    assembly: &crate::mechanics::multibody::Assembly,
    offsets: &[usize],
    full_mass: &DMatrix<f64>,
    layout: &Layout,
    shape: &DVector<f64>,
) -> (Character, Vec<(String, f64)>) {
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
    let mut shares: Vec<(String, f64)> = assembly
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| (b.name.clone(), per_body[i].iter().sum::<f64>() / total))
        .collect();
    shares.sort_by(|a, b| b.1.total_cmp(&a.1));
    (character, shares)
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
    let top: Vec<String> = shares.iter().take(3).filter(|(_, s)| *s > 0.05).map(|(n, s)| format!("{n} {:.0} %", s * 100.0)).collect();
    format!("{kind} ({})", top.join(", "))
}
