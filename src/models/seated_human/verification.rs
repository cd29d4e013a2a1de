//! Static verification of a spinal segment, Table 5 of Pankoke et al.: the L4/L5 segment of the
//! model (disc spring between endplate midpoints, posterior spring between spinous tips,
//! with the Table 2 lumbar stiffnesses), L5 held fixed, loads on L4 as in the in-vitro
//! tests the paper compares with.
//!
//! Loads (the maxima of the cited protocols): compression 400 N and anterior shear 150 N
//! (Berkson et al. 1979), flexion moment 4.7 N·m (Schultz et al. 1979). The forces act on
//! the upper vertebra along and across the disc axis through the disc centre (the loading
//! frame's line of action in those tests); the moment is a pure couple. The response is the
//! motion of the upper vertebral body centre in the segment frame (z along the disc axis,
//! x anterior) and its pitch.

use super::assembly;
use super::geometry::ReconstructedGeometry;
use super::parameters::SeatedHumanParameters;
use crate::mechanics::multibody::{Anchor, Assembly, Body, Load};
use nalgebra::{DVector, Vector2};

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LoadCase {
    Compression,
    AnteriorShear,
    Flexion,
}

/// One row of Table 5: measured (in vitro) and the paper's own model result.
#[derive(Debug, Clone, Copy)]
pub struct Table5Row {
    pub case: LoadCase,
    pub source: &'static str,
    /// (z [mm], x [mm], pitch [°]) measured.
    pub measured: (f64, f64, f64),
    /// (z, x, pitch) of the paper's model.
    pub seed_model: (f64, f64, f64),
    /// Which component is the main movement: 0 = z, 1 = x, 2 = pitch.
    pub main: usize,
}

pub const TABLE5: [Table5Row; 3] = [
    Table5Row { case: LoadCase::Compression, source: "Berkson et al. 1979", measured: (-0.5, 0.0, 0.0), seed_model: (-0.5, 0.05, 0.25), main: 0 },
    Table5Row { case: LoadCase::AnteriorShear, source: "Berkson et al. 1979", measured: (0.05, 0.6, 1.0), seed_model: (-0.01, 0.6, 0.67), main: 1 },
    Table5Row { case: LoadCase::Flexion, source: "Schultz et al. 1979", measured: (-0.02, 1.7, 5.5), seed_model: (-0.12, 1.42, 5.65), main: 2 },
];

pub const COMPRESSION_N: f64 = 400.0;
pub const ANTERIOR_SHEAR_N: f64 = 150.0;
pub const FLEXION_NM: f64 = 4.7;

/// Response (z [mm], x [mm], pitch [°]) of the L4/L5 segment of the 50th-percentile model.
pub fn segment_response(case: LoadCase, parameters: &SeatedHumanParameters, geometry: &ReconstructedGeometry) -> (f64, f64, f64) {
    let (full, layout) = assembly::build(parameters, geometry);
    let l5 = layout.vertebrae[2];
    let l4 = layout.vertebrae[1];
    let mut segment = Assembly::default();
    let upper = segment.add_body(Body { ..full.bodies[l4].clone() });
    for s in &full.springs {
        if s.geometry.b == Anchor::Body(l4) && s.geometry.a == Anchor::Body(l5) {
            let mut s = s.clone();
            s.geometry.a = Anchor::Seat;
            s.geometry.b = Anchor::Body(upper);
            segment.springs.push(s);
        }
    }
    assert_eq!(segment.springs.len(), 2, "L4/L5 has a disc and a posterior spring");
    let disc = segment.springs.iter().find(|s| s.perpendicular_n_per_m > 0.0).expect("disc spring").clone();
    let axis = disc.geometry.axis;
    let anterior = Vector2::new(axis.y, -axis.x);
    let disc_centre = (disc.geometry.point_a_m + disc.geometry.point_b_m) / 2.0;
    let load = match case {
        LoadCase::Compression => Load { body: upper, point_m: disc_centre, force_n: -axis * COMPRESSION_N, moment_nm: 0.0 },
        LoadCase::AnteriorShear => Load { body: upper, point_m: disc_centre, force_n: anterior * ANTERIOR_SHEAR_N, moment_nm: 0.0 },
        LoadCase::Flexion => Load { body: upper, point_m: disc_centre, force_n: Vector2::zeros(), moment_nm: FLEXION_NM },
    };
    segment.loads.push(load);
    // Without gravity: the in-vitro tests load the segment alone.
    let mass = segment.bodies[upper].mass_kg;
    segment.loads.push(Load { body: upper, point_m: segment.bodies[upper].cog_m, force_n: Vector2::new(0.0, mass * crate::mechanics::multibody::GRAVITY_M_PER_S2), moment_nm: 0.0 });
    let reduced = segment.reduce().expect("segment assembly");
    let eta = reduced.stiffness.clone().lu().solve(&reduced.load).expect("segment stiffness is regular");
    let q: DVector<f64> = &reduced.kinematics.basis * eta;
    let displacement = Vector2::new(q[0], q[1]);
    (axis.dot(&displacement) * 1e3, anterior.dot(&displacement) * 1e3, q[2].to_degrees())
}
