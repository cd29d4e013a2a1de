//! Govindan et al., Appendix A: the mass, stiffness and damping matrices and the support coefficient
//! vectors f_k, f_c of equation (14), written out entry by entry as printed and compared
//! element-wise with the matrices the multibody assembly produces.
//!
//! Signs: the extracted text of the appendix loses minus signs; they are restored from the
//! rotation matrix of equation (4), R = [0 θ; −θ 0] (a point at d from G moves by
//! (θ d_z, −θ d_x)), which is the only reading under which all entries but one agree with
//! each other. The one exception is K1,3 (and C1,3), printed as k1 dJ11z − kh1 dC1z: with
//! either sign of the rotation both terms of that entry must carry the same sign (they are
//! the x-θ coupling of two points of the same body), as in K4,6, K7,9, K10,12, K13,15. The
//! test uses the consistent form k1 dJ11z + kh1 dC1z.
//!
//! Units: the appendix is evaluated with the lever arms d in the unit the model's
//! [`LeverArmUnit`] says (mm as the paper computed, or m). The model's pitch coordinate is
//! the true rotation ψ, the paper's θ = ψ · (length unit / m), so the model's matrices are
//! compared after the congruence Tᵀ K T with T = diag(1, 1, m / length unit, …).

use nalgebra::{DMatrix, DVector, Vector2};
use seated_human::models::semi_supine::{Geometry, GeometryReading, LeverArmUnit, SemiSupineHuman, SemiSupineParameters};

/// Appendix A, A1.1–A1.4 for one set of coefficients with the lever arms in the appendix unit
/// `unit_m` [m] (see [`appendix_a_with`]).
fn appendix_a(p: &SemiSupineParameters, unit_m: f64, horizontal: &[f64; 5], vertical: &[f64; 5], joint: &[f64; 4], rotational: &[f64; 4]) -> (DMatrix<f64>, DVector<f64>) {
    let g = &p.geometry;
    // d vectors in the appendix unit: dJ(i, k) from G_i to J_k, dC(i) from G_i to C_i (1-based)
    let dj = |i: usize, k: usize| (g.joint_m[k - 1] - g.cog_m[i - 1]) / unit_m;
    let dc = |i: usize| (g.contact_m[i - 1] - g.cog_m[i - 1]) / unit_m;
    appendix_a_with(dj, dc, horizontal, vertical, joint, rotational)
}

/// Appendix A, A1.1–A1.4 for one set of coefficients: (horizontal, vertical, joint,
/// rotational) stand for (kh, kv, k, kr) of the stiffness matrix or (ch, cv, c, cr) of the
/// damping matrix; `dj(i, k)` is the lever arm from G_i to J_k, `dc(i)` from G_i to C_i
/// (1-based, in the appendix unit). Returns the 15 × 15 matrix and the support vector (f_k
/// or f_c). The example `semi_supine_unit_readings` evaluates it with its own lever arms.
pub fn appendix_a_with(dj: impl Fn(usize, usize) -> Vector2<f64>, dc: impl Fn(usize) -> Vector2<f64>, horizontal: &[f64; 5], vertical: &[f64; 5], joint: &[f64; 4], rotational: &[f64; 4]) -> (DMatrix<f64>, DVector<f64>) {
    let (kh, kv, k, kr) = (|i: usize| horizontal[i - 1], |i: usize| vertical[i - 1], |i: usize| joint[i - 1], |i: usize| rotational[i - 1]);
    let sq = |v: nalgebra::Vector2<f64>| v.x * v.x + v.y * v.y;
    let dot = |a: nalgebra::Vector2<f64>, b: nalgebra::Vector2<f64>| a.x * b.x + a.y * b.y;
    let mut m = DMatrix::<f64>::zeros(15, 15);
    let mut set = |r: usize, c: usize, v: f64| {
        m[(r - 1, c - 1)] = v;
        m[(c - 1, r - 1)] = v;
    };
    // segment 1: head-neck
    set(1, 1, k(1) + kh(1));
    set(1, 3, k(1) * dj(1, 1).y + kh(1) * dc(1).y);
    set(1, 4, -k(1));
    set(1, 6, -k(1) * dj(2, 1).y);
    set(2, 2, k(1) + kv(1));
    set(2, 3, -k(1) * dj(1, 1).x - kv(1) * dc(1).x);
    set(2, 5, -k(1));
    set(2, 6, k(1) * dj(2, 1).x);
    set(3, 3, k(1) * sq(dj(1, 1)) + kv(1) * dc(1).x.powi(2) + kh(1) * dc(1).y.powi(2) + kr(1));
    set(3, 4, -k(1) * dj(1, 1).y);
    set(3, 5, k(1) * dj(1, 1).x);
    set(3, 6, -k(1) * dot(dj(1, 1), dj(2, 1)) - kr(1));
    // segment 2: torso-arms
    set(4, 4, k(1) + k(2) + kh(2));
    set(4, 6, k(1) * dj(2, 1).y + k(2) * dj(2, 2).y + kh(2) * dc(2).y);
    set(4, 7, -k(2));
    set(4, 9, -k(2) * dj(3, 2).y);
    set(5, 5, k(1) + k(2) + kv(2));
    set(5, 6, -k(1) * dj(2, 1).x - k(2) * dj(2, 2).x - kv(2) * dc(2).x);
    set(5, 8, -k(2));
    set(5, 9, k(2) * dj(3, 2).x);
    set(6, 6, k(1) * sq(dj(2, 1)) + k(2) * sq(dj(2, 2)) + kv(2) * dc(2).x.powi(2) + kh(2) * dc(2).y.powi(2) + kr(1) + kr(2));
    set(6, 7, -k(2) * dj(2, 2).y);
    set(6, 8, k(2) * dj(2, 2).x);
    set(6, 9, -k(2) * dot(dj(2, 2), dj(3, 2)) - kr(2));
    // segment 3: pelvis
    set(7, 7, k(2) + k(3) + kh(3));
    set(7, 9, k(2) * dj(3, 2).y + k(3) * dj(3, 3).y + kh(3) * dc(3).y);
    set(7, 10, -k(3));
    set(7, 12, -k(3) * dj(4, 3).y);
    set(8, 8, k(2) + k(3) + kv(3));
    set(8, 9, -k(2) * dj(3, 2).x - k(3) * dj(3, 3).x - kv(3) * dc(3).x);
    set(8, 11, -k(3));
    set(8, 12, k(3) * dj(4, 3).x);
    set(9, 9, k(2) * sq(dj(3, 2)) + k(3) * sq(dj(3, 3)) + kv(3) * dc(3).x.powi(2) + kh(3) * dc(3).y.powi(2) + kr(2) + kr(3));
    set(9, 10, -k(3) * dj(3, 3).y);
    set(9, 11, k(3) * dj(3, 3).x);
    set(9, 12, -k(3) * dot(dj(3, 3), dj(4, 3)) - kr(3));
    // segment 4: thighs
    set(10, 10, k(3) + k(4) + kh(4));
    set(10, 12, k(3) * dj(4, 3).y + k(4) * dj(4, 4).y + kh(4) * dc(4).y);
    set(10, 13, -k(4));
    set(10, 15, -k(4) * dj(5, 4).y);
    set(11, 11, k(3) + k(4) + kv(4));
    set(11, 12, -k(3) * dj(4, 3).x - k(4) * dj(4, 4).x - kv(4) * dc(4).x);
    set(11, 14, -k(4));
    set(11, 15, k(4) * dj(5, 4).x);
    set(12, 12, k(3) * sq(dj(4, 3)) + k(4) * sq(dj(4, 4)) + kv(4) * dc(4).x.powi(2) + kh(4) * dc(4).y.powi(2) + kr(3) + kr(4));
    set(12, 13, -k(4) * dj(4, 4).y);
    set(12, 14, k(4) * dj(4, 4).x);
    set(12, 15, -k(4) * dot(dj(4, 4), dj(5, 4)) - kr(4));
    // segment 5: legs
    set(13, 13, k(4) + kh(5));
    set(13, 15, k(4) * dj(5, 4).y + kh(5) * dc(5).y);
    set(14, 14, k(4) + kv(5));
    set(14, 15, -k(4) * dj(5, 4).x - kv(5) * dc(5).x);
    set(15, 15, k(4) * sq(dj(5, 4)) + kv(5) * dc(5).x.powi(2) + kh(5) * dc(5).y.powi(2) + kr(4));
    // A1.4: f = (0, kv_i, −kv_i dC_i x) per segment
    let mut f = DVector::zeros(15);
    for i in 1..=5 {
        f[3 * i - 2] = kv(i);
        f[3 * i - 1] = -kv(i) * dc(i).x;
    }
    (m, f)
}

fn congruence(unit_m: f64) -> DMatrix<f64> {
    DMatrix::from_diagonal(&DVector::from_fn(15, |i, _| if i % 3 == 2 { 1.0 / unit_m } else { 1.0 }))
}

/// Largest element-wise difference relative to the largest entry of the reference.
fn relative_difference(model: &DMatrix<f64>, reference: &DMatrix<f64>) -> f64 {
    (model - reference).amax() / reference.amax()
}

fn check(unit: LeverArmUnit) {
    for reading in [GeometryReading::Posture, GeometryReading::AllPositive] {
        check_reading(unit, reading);
    }
}

fn check_reading(unit: LeverArmUnit, reading: GeometryReading) {
    let p = SemiSupineParameters { lever_arm_unit: unit, geometry: Geometry::of_reading(reading), ..SemiSupineParameters::default() };
    let model = SemiSupineHuman::new(&p).unwrap();
    let unit_m = unit.length_unit_m();
    let t = congruence(unit_m);
    let tol = 1e-12;

    // A1.1 mass: diag(m1, m1, I1, …)
    let mass = DMatrix::from_diagonal(&DVector::from_fn(15, |i, _| {
        let s = i / 3;
        if i % 3 == 2 {
            p.segment_inertia_kg_m2[s]
        } else {
            p.segment_mass_kg[s]
        }
    }));
    let e = relative_difference(&(&t * model.mass() * &t), &mass);
    assert!(e < tol, "{unit:?}: mass matrix differs by {e:e}");

    // A1.2 stiffness and f_k
    let (k, fk) = appendix_a(&p, unit_m, &p.contact_horizontal_stiffness_n_per_m, &p.contact_vertical_stiffness_n_per_m, &p.joint_translational_stiffness_n_per_m, &p.joint_rotational_stiffness_nm_per_rad);
    let k_model = &t * model.stiffness() * &t;
    let e = relative_difference(&k_model, &k);
    assert!(e < tol, "{unit:?}: stiffness matrix differs by {e:e}\nmodel {k_model:.1}\nappendix {k:.1}");
    // equation (14): M q̈ + C q̇ + K q = f_k z0 + f_c ż0, i.e. f_k = −K_u (support z column)
    let fk_model = -(&t * model.model.reduced.stiffness_support.column(1));
    let e = (&fk_model - &fk).amax() / fk.amax();
    assert!(e < tol, "{unit:?}: f_k differs by {e:e}: {fk_model} vs {fk}");

    // A1.3 damping and f_c
    let (c, fc) = appendix_a(&p, unit_m, &p.contact_horizontal_damping_n_s_per_m, &p.contact_vertical_damping_n_s_per_m, &p.joint_translational_damping_n_s_per_m, &p.joint_rotational_damping_nm_s_per_rad);
    let e = relative_difference(&(&t * model.damping() * &t), &c);
    assert!(e < tol, "{unit:?}: damping matrix differs by {e:e}");
    let fc_model = -(&t * model.model.reduced.damping_support.column(1));
    let e = (&fc_model - &fc).amax() / fc.amax();
    assert!(e < tol, "{unit:?}: f_c differs by {e:e}");
}

#[test]
fn matrices_equal_appendix_a_with_lever_arms_in_millimetres() {
    check(LeverArmUnit::Millimetre);
}

#[test]
fn matrices_equal_appendix_a_with_lever_arms_in_metres() {
    check(LeverArmUnit::Metre);
}

/// The comparison can fail: one stiffness changed in the model only is detected.
#[test]
fn a_changed_stiffness_is_detected() {
    let p = SemiSupineParameters::default();
    let mut changed = p.clone();
    changed.joint_translational_stiffness_n_per_m[2] *= 1.01;
    let model = SemiSupineHuman::new(&changed).unwrap();
    let unit_m = p.lever_arm_unit.length_unit_m();
    let t = congruence(unit_m);
    let (k, _) = appendix_a(&p, unit_m, &p.contact_horizontal_stiffness_n_per_m, &p.contact_vertical_stiffness_n_per_m, &p.joint_translational_stiffness_n_per_m, &p.joint_rotational_stiffness_nm_per_rad);
    assert!(relative_difference(&(&t * model.stiffness() * &t), &k) > 1e-4);
}
