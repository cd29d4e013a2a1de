//! The 15-DOF five-segment assembly of Govindan et al. on the shared multibody core.
//!
//! Each segment is a rigid body with (x, z, θ) of its centre of gravity — the coordinates q
//! of equation (14) in the paper's order. Joint J_k is a bushing between segments k and
//! k + 1 at the common point J_k of Table 1: translational stiffness k_k in x and z and
//! torsional stiffness kr_k on the relative pitch (equations 7–8, 12), with the viscous
//! c_k, cr_k beside it (equation 13). The tissue under segment i is a bushing between the
//! support surface and the contact point C_i: kv_i vertical, kh_i horizontal (equation 9).
//!
//! The support surface is [`Anchor::Seat`] (the one rigid surface the body lies on; the
//! floor anchor is unused). Rotations follow the multibody convention (pitch about +y, a
//! point at r from the centre of gravity moves by θ·(r_z, −r_x)), which is the paper's
//! rotation matrix R of equation (4).
//!
//! The pitch inertias, rotational stiffnesses and rotational damping enter multiplied by
//! [`super::parameters::LeverArmUnit::rotational_factor`] (10⁻⁶ for the paper's millimetre lever arms).

use super::parameters::{SemiSupineParameters, JOINTS, JOINT_NAMES, SEGMENTS, SEGMENT_NAMES};
use crate::mechanics::multibody::{Anchor, Assembly, Body, BushingGeometry, Damper, Spring};
use nalgebra::Vector2;

/// Indices of the springs and dampers of the assembly (the same index for a spring and the
/// damper beside it).
#[derive(Debug, Clone)]
pub struct Layout {
    /// Body index of each segment.
    pub segments: [usize; SEGMENTS],
    /// Spring/damper index of each joint bushing J1…J4.
    pub joints: [usize; JOINTS],
    /// Spring/damper index of each support contact C1…C5.
    pub contacts: [usize; SEGMENTS],
}

/// Build the assembly: five rigid bodies, four joint bushings, five support contacts.
pub fn build(p: &SemiSupineParameters) -> (Assembly, Layout) {
    let g = &p.geometry;
    let rotational = p.lever_arm_unit.rotational_factor();
    let mut assembly = Assembly::default();
    let segments: [usize; SEGMENTS] = std::array::from_fn(|i| {
        assembly.add_body(Body {
            name: SEGMENT_NAMES[i].to_string(),
            mass_kg: p.segment_mass_kg[i],
            inertia_kg_m2: Some(p.segment_inertia_kg_m2[i] * rotational),
            cog_m: g.cog_m[i],
        })
    });
    let x_axis = Vector2::new(1.0, 0.0);
    let z_axis = Vector2::new(0.0, 1.0);
    let joints: [usize; JOINTS] = std::array::from_fn(|k| {
        let (a, b, point) = (Anchor::Body(segments[k]), Anchor::Body(segments[k + 1]), g.joint_m[k]);
        let translational = (p.joint_translational_stiffness_n_per_m[k], p.joint_translational_damping_n_s_per_m[k]);
        let torsional = (p.joint_rotational_stiffness_nm_per_rad[k] * rotational, p.joint_rotational_damping_nm_s_per_rad[k] * rotational);
        add_bushing(&mut assembly, format!("{}_joint", JOINT_NAMES[k]), a, b, point, x_axis, [translational, translational, torsional])
    });
    // Contact axis z: axial = vertical, perpendicular = (−1, 0), i.e. horizontal.
    let contacts: [usize; SEGMENTS] = std::array::from_fn(|i| {
        let vertical = (p.contact_vertical_stiffness_n_per_m[i], p.contact_vertical_damping_n_s_per_m[i]);
        let horizontal = (p.contact_horizontal_stiffness_n_per_m[i], p.contact_horizontal_damping_n_s_per_m[i]);
        add_bushing(&mut assembly, format!("{}_contact", SEGMENT_NAMES[i]), Anchor::Seat, Anchor::Body(segments[i]), g.contact_m[i], z_axis, [vertical, horizontal, (0.0, 0.0)])
    });
    (assembly, Layout { segments, joints, contacts })
}

/// A spring and the damper beside it at one point of `a` and `b`, with (stiffness, damping)
/// axial, perpendicular and torsional (equations 7–9, 12–13); returns their common index.
fn add_bushing(assembly: &mut Assembly, name: String, a: Anchor, b: Anchor, point: Vector2<f64>, axis: Vector2<f64>, kc: [(f64, f64); 3]) -> usize {
    let (k, c) = (kc.map(|(k, _)| k), kc.map(|(_, c)| c));
    let geometry = BushingGeometry { name, a, point_a_m: point, b, point_b_m: point, axis };
    assembly.springs.push(Spring { geometry: geometry.clone(), axial_n_per_m: k[0], perpendicular_n_per_m: k[1], torsional_nm_per_rad: k[2] });
    assembly.dampers.push(Damper { geometry, axial_n_s_per_m: c[0], perpendicular_n_s_per_m: c[1], torsional_nm_s_per_rad: c[2] });
    assembly.springs.len() - 1
}

/// Names of the 15 coordinates q in order: x1, z1, θ1, …, x5, z5, θ5 (as `head_x`, …).
pub fn coordinate_names() -> Vec<String> {
    SEGMENT_NAMES
        .iter()
        .flat_map(|s| ["x", "z", "pitch"].into_iter().map(move |c| format!("{s}_{c}")))
        .collect()
}
