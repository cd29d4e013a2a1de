//! SuspendedDriver: the 14-mass driver of Gągorowski on a suspension seat
//! (spring k, damper c) on the cab floor, vertical motion.
//!
//! The human is the paper's Tables 1–8: fourteen masses (Table 1) and the 27 springs and
//! 27 dampers of the intervertebral discs (Tables 3, 4), the spinal muscles and ligaments
//! (Tables 5, 6) and the abdominal muscles (Tables 7, 8), each element between the pair of
//! masses its table names. The paper's Figure 2 geometry (attachment points, Cobb angles) is
//! not printed, and no element joins the head, arms or hands to the upper torso, the sacrum
//! to the pelvis, or the shins to anything; so in this vertical model:
//! - head, upper arms, lower arms and hands move vertically with the upper torso (rigid
//!   joints, exactly eliminated) — they carry no springs of their own in the tables;
//! - each abdominal segment 3, 4, 5 moves vertically with its lumbar vertebra L3, L4, L5
//!   ("abdominal segments are connected to the centres of corresponding vertebral bodies");
//! - the sacral spine moves with the pelvis and thigh;
//! - shins and feet rest on the cab floor (a rigid contact: they move with it);
//! - every mass is kept from moving fore-aft (sliders): the x direction and the moments of
//!   inertia of Table 2 need the unprinted geometry and are not modelled.
//!
//! That leaves six vertical degrees of freedom: seat frame, pelvis (with thigh and sacrum),
//! L5, L4, L3 (each with its abdominal segment) and the upper body (upper torso with head
//! and arms). Parallel table elements between the same pair add up; they are kept as
//! separate elements so each table entry is visible in the assembly.
//!
//! The seat: the cab floor carries the suspension spring k and damper c (the paper's
//! adjustable spring, c = 980 N·s/m) under a seat frame mass; the cushion (the paper's M1,
//! values not printed) is a spring and damper between the frame and the pelvis/thigh.
//! The backrest (M2) acts fore-aft and is left out with the x direction.


use crate::mechanics::multibody::{Anchor, Assembly, Body, BushingGeometry, Damper, Joint, Spring, GRAVITY_M_PER_S2};
use crate::mechanics::support_driven::SupportDrivenModel;
use crate::mechanics::MechanicsError;
use crate::numerics::state_space::{Signal, StateSpace};
use nalgebra::{DMatrix, Vector2};

/// Segment names of Table 1, in the paper's order m1 … m14.
pub const SEGMENTS: [&str; 14] = [
    "head", "upper_torso", "upper_arms", "lower_arms", "hands", "abdominal_3", "abdominal_4", "abdominal_5", "L3", "L4", "L5",
    "sacrum", "pelvis_thigh", "shins_feet",
];
pub const HEAD: usize = 0;
pub const UPPER_TORSO: usize = 1;
pub const ABDOMINAL_3: usize = 5;
pub const ABDOMINAL_4: usize = 6;
pub const ABDOMINAL_5: usize = 7;
pub const L3: usize = 8;
pub const L4: usize = 9;
pub const L5: usize = 10;
pub const SACRUM: usize = 11;
pub const PELVIS: usize = 12;
pub const SHINS_FEET: usize = 13;
/// Index of the seat frame body in the assembly (after the 14 human masses).
pub const SEAT_FRAME: usize = 14;

/// Gągorowski, Table 1: masses m1 … m14 [kg] (total 85 kg).
pub const MASSES_KG: [f64; 14] = [5.27, 25.05, 4.76, 2.89, 1.02, 2.38, 2.54, 2.62, 0.12, 0.13, 0.14, 0.3, 28.09, 9.69];

/// Gągorowski, Table 2: moments of inertia I1 … I14 [kg·m²] (not used by the vertical model).
pub const INERTIAS_KG_M2: [f64; 14] =
    [0.022, 0.362, 0.031, 0.016, 8.470e-4, 0.005, 0.005, 0.005, 5.883e-5, 6.304e-5, 7.223e-5, 3.428e-4, 0.584, 0.138];

/// Gągorowski, Tables 3, 5, 7: stiffnesses k1 … k27 [N/m] (discs k1–k8, spinal muscles and
/// ligaments k9–k16, abdominal muscles k17–k27).
pub const STIFFNESSES_N_PER_M: [f64; 27] = [
    86520.0, 86520.0, 92000.0, 92000.0, 70000.0, 70000.0, 55760.0, 55760.0, // Table 3
    106120.0, 72540.0, 40800.0, 33000.0, 35200.0, 24000.0, 35200.0, 33000.0, // Table 5
    54600.0, 89940.0, 89940.0, 38400.0, 42000.0, 42000.0, 22800.0, 67966.0, 67966.0, 28800.0, 58000.0, // Table 7
];

/// Gągorowski, Tables 4, 6, 8: dampings c1 … c27 [N·s/m], same elements as the stiffnesses.
pub const DAMPINGS_N_S_PER_M: [f64; 27] = [
    217.0, 217.0, 102.0, 102.0, 111.0, 111.0, 126.0, 126.0, // Table 4
    70.0, 90.0, 98.0, 64.0, 90.0, 95.0, 93.0, 72.0, // Table 6
    234.0, 275.0, 275.0, 152.0, 154.0, 154.0, 105.0, 150.0, 150.0, 120.0, 240.0, // Table 8
];

/// The pair of masses (lower, upper; 0-based Table 1 indices) each element k_i / c_i joins,
/// as the tables name them.
pub const ELEMENT_ENDS: [(usize, usize); 27] = [
    (L3, UPPER_TORSO), (L3, UPPER_TORSO), // k1, k2: upper torso – L3
    (L4, L3), (L4, L3), // k3, k4: L3 – L4
    (L5, L4), (L5, L4), // k5, k6: L4 – L5
    (SACRUM, L5), (SACRUM, L5), // k7, k8: L5 – sacral vertebra
    (L3, UPPER_TORSO), // k9: upper torso – L3
    (ABDOMINAL_3, UPPER_TORSO), // k10: upper torso – abdominal 3
    (L4, L3), // k11
    (ABDOMINAL_4, ABDOMINAL_3), // k12
    (L5, L4), // k13
    (ABDOMINAL_5, ABDOMINAL_4), // k14
    (SACRUM, L5), // k15
    (PELVIS, ABDOMINAL_5), // k16: abdominal 5 – pelvis
    (ABDOMINAL_3, UPPER_TORSO), (ABDOMINAL_3, UPPER_TORSO), (ABDOMINAL_3, UPPER_TORSO), // k17–k19
    (ABDOMINAL_4, ABDOMINAL_3), (ABDOMINAL_4, ABDOMINAL_3), (ABDOMINAL_4, ABDOMINAL_3), // k20–k22
    (ABDOMINAL_5, ABDOMINAL_4), (ABDOMINAL_5, ABDOMINAL_4), (ABDOMINAL_5, ABDOMINAL_4), // k23–k25
    (PELVIS, ABDOMINAL_5), (PELVIS, ABDOMINAL_5), // k26, k27
];

/// Which mass each Table 1 mass moves with vertically (itself when it has its own degree of
/// freedom; `None` for the shins and feet, which move with the cab floor).
pub const VERTICAL_CARRIER: [Option<usize>; 14] = [
    Some(UPPER_TORSO), Some(UPPER_TORSO), Some(UPPER_TORSO), Some(UPPER_TORSO), Some(UPPER_TORSO), Some(L3), Some(L4), Some(L5),
    Some(L3), Some(L4), Some(L5), Some(PELVIS), Some(PELVIS), None,
];

/// Reference heights of the mass centres above the cab floor [m] for the seated driver;
/// they only place the bodies (vertical springs between point masses: no effect on M, K, C).
const HEIGHTS_M: [f64; 14] = [1.30, 1.05, 1.05, 0.85, 0.75, 0.80, 0.74, 0.68, 0.80, 0.74, 0.68, 0.60, 0.55, 0.25];
const SEAT_FRAME_HEIGHT_M: f64 = 0.40;

/// Why the driver on the seat cannot be built.
#[derive(Debug, Clone)]
pub enum SuspendedDriverError {
    /// A seat or cushion parameter is negative or not finite, or zero where it must be
    /// positive (`positive`).
    Parameter { name: &'static str, value: f64, positive: bool },
    /// The assembly cannot be driven or its state space built (the mechanics' error).
    Mechanics(MechanicsError),
}

impl std::fmt::Display for SuspendedDriverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SuspendedDriverError::Parameter { name, value, positive } => write!(f, "{name} = {}", requirement(*value, *positive)),
            SuspendedDriverError::Mechanics(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SuspendedDriverError {}

/// What a refused parameter value breaks: "`value` must be positive" (or non-negative).
pub fn requirement(value: f64, positive: bool) -> String {
    format!("{value} must be {}", if positive { "positive" } else { "non-negative" })
}

impl From<MechanicsError> for SuspendedDriverError {
    fn from(error: MechanicsError) -> Self {
        SuspendedDriverError::Mechanics(error)
    }
}

/// The seat and the parameters the paper leaves open.
#[derive(Debug, Clone, PartialEq)]
pub struct SuspendedDriverParameters {
    /// Suspension spring k [N/m] (Gągorowski sweeps 7000 … 24000 N/m).
    pub seat_stiffness_n_per_m: f64,
    /// Suspension damper c [N·s/m] (Gągorowski: 980 N·s/m, "optimal", its ref. [13]).
    pub seat_damping_n_s_per_m: f64,
    /// Suspended seat frame mass [kg]: the SeatVehicle default (`SeatVehicleParameters`).
    pub seat_mass_kg: f64,
    /// Cushion (M1) stiffness [N/m]: not printed in Gągorowski; assumed 60 kN/m, which puts
    /// the 75.3 kg seated mass alone on the cushion at 4.5 Hz.
    pub cushion_stiffness_n_per_m: f64,
    /// Cushion damping [N·s/m]: not printed; assumed 850 N·s/m (damping ratio 0.2 of the
    /// seated mass on the cushion).
    pub cushion_damping_n_s_per_m: f64,
}

impl Default for SuspendedDriverParameters {
    fn default() -> Self {
        let seat = crate::models::seat_vehicle::SeatVehicleParameters::default();
        SuspendedDriverParameters {
            seat_stiffness_n_per_m: seat.seat_stiffness,
            seat_damping_n_s_per_m: seat.seat_damping,
            seat_mass_kg: seat.seat_mass,
            cushion_stiffness_n_per_m: 60_000.0,
            cushion_damping_n_s_per_m: 850.0,
        }
    }
}

impl SuspendedDriverParameters {
    pub fn validate(&self) -> Result<(), SuspendedDriverError> {
        for (name, v, positive) in [
            ("seat_stiffness", self.seat_stiffness_n_per_m, true),
            ("seat_damping", self.seat_damping_n_s_per_m, false),
            ("seat_mass", self.seat_mass_kg, true),
            ("cushion_stiffness", self.cushion_stiffness_n_per_m, true),
            ("cushion_damping", self.cushion_damping_n_s_per_m, false),
        ] {
            if !v.is_finite() || v < 0.0 || (positive && v == 0.0) {
                return Err(SuspendedDriverError::Parameter { name, value: v, positive });
            }
        }
        Ok(())
    }
}

/// Total mass of the driver, Table 1 [kg].
pub fn driver_mass_kg() -> f64 {
    MASSES_KG.iter().sum()
}

/// Mass carried by the seat [kg]: the driver without shins and feet.
pub fn seated_mass_kg() -> f64 {
    driver_mass_kg() - MASSES_KG[SHINS_FEET]
}

fn vertical_spring(name: String, a: Anchor, pa: Vector2<f64>, b: Anchor, pb: Vector2<f64>, k: f64) -> Spring {
    Spring { geometry: BushingGeometry::vertical(name, a, pa, b, pb), axial_n_per_m: k, perpendicular_n_per_m: 0.0, torsional_nm_per_rad: 0.0 }
}

fn vertical_damper(name: String, a: Anchor, pa: Vector2<f64>, b: Anchor, pb: Vector2<f64>, c: f64) -> Damper {
    Damper { geometry: BushingGeometry::vertical(name, a, pa, b, pb), axial_n_s_per_m: c, perpendicular_n_s_per_m: 0.0, torsional_nm_s_per_rad: 0.0 }
}

/// Indices in the assembly of the elements whose forces are outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// The cushion spring, in `Assembly::springs`.
    pub cushion_spring: usize,
    /// The cushion damper, in `Assembly::dampers`.
    pub cushion_damper: usize,
}

/// The driver on the seat on the multibody assembly. Bodies 0 … 13 are Table 1's masses,
/// body 14 the seat frame; support [`Anchor::Floor`] is the cab floor.
pub fn assembly(p: &SuspendedDriverParameters) -> Assembly {
    build(p).0
}

/// The assembly of [`assembly`] with the indices of its output elements.
pub fn build(p: &SuspendedDriverParameters) -> (Assembly, Layout) {
    let mut a = Assembly::default();
    let at = |i: usize| Vector2::new(0.0, if i == SEAT_FRAME { SEAT_FRAME_HEIGHT_M } else { HEIGHTS_M[i] });
    let x_axis = Vector2::new(1.0, 0.0);
    let z_axis = Vector2::new(0.0, 1.0);
    for (i, name) in SEGMENTS.iter().enumerate() {
        a.add_body(Body { name: (*name).into(), mass_kg: MASSES_KG[i], inertia_kg_m2: None, cog_m: at(i) });
    }
    a.add_body(Body { name: "seat_frame".into(), mass_kg: p.seat_mass_kg, inertia_kg_m2: None, cog_m: at(SEAT_FRAME) });
    for i in 0..=SEAT_FRAME {
        let name = if i == SEAT_FRAME { "seat_frame" } else { SEGMENTS[i] };
        let carrier = if i == SEAT_FRAME { Some(SEAT_FRAME) } else { VERTICAL_CARRIER[i] };
        match carrier {
            None => a.joints.push(Joint::pin(&format!("{name} on the floor"), Anchor::Floor, Anchor::Body(i), at(i))),
            Some(c) => {
                a.joints.push(Joint { name: format!("{name} slider"), a: Anchor::Floor, b: Anchor::Body(i), point_m: at(i), locked_directions: vec![x_axis], lock_rotation: false });
                if c != i {
                    a.joints.push(Joint { name: format!("{name} with {}", SEGMENTS[c]), a: Anchor::Body(c), b: Anchor::Body(i), point_m: at(i), locked_directions: vec![z_axis], lock_rotation: false });
                }
            }
        }
    }
    for (e, &(lower, upper)) in ELEMENT_ENDS.iter().enumerate() {
        let label = format!("{} – {}", SEGMENTS[lower], SEGMENTS[upper]);
        a.springs.push(vertical_spring(format!("k{} {label}", e + 1), Anchor::Body(lower), at(lower), Anchor::Body(upper), at(upper), STIFFNESSES_N_PER_M[e]));
        a.dampers.push(vertical_damper(format!("c{} {label}", e + 1), Anchor::Body(lower), at(lower), Anchor::Body(upper), at(upper), DAMPINGS_N_S_PER_M[e]));
    }
    let frame = Anchor::Body(SEAT_FRAME);
    a.springs.push(vertical_spring("seat suspension k".into(), Anchor::Floor, Vector2::zeros(), frame, at(SEAT_FRAME), p.seat_stiffness_n_per_m));
    a.dampers.push(vertical_damper("seat suspension c".into(), Anchor::Floor, Vector2::zeros(), frame, at(SEAT_FRAME), p.seat_damping_n_s_per_m));
    let layout = Layout { cushion_spring: a.springs.len(), cushion_damper: a.dampers.len() };
    a.springs.push(vertical_spring("cushion".into(), frame, at(SEAT_FRAME), Anchor::Body(PELVIS), at(PELVIS), p.cushion_stiffness_n_per_m));
    a.dampers.push(vertical_damper("cushion".into(), frame, at(SEAT_FRAME), Anchor::Body(PELVIS), at(PELVIS), p.cushion_damping_n_s_per_m));
    (a, layout)
}

/// The driver and seat as a support-driven model, input: cab floor vertical acceleration.
pub fn support_driven(p: &SuspendedDriverParameters) -> Result<SupportDrivenModel, SuspendedDriverError> {
    Ok(support_driven_with_layout(p)?.0)
}

/// [`support_driven`] with the [`Layout`] of its assembly.
fn support_driven_with_layout(p: &SuspendedDriverParameters) -> Result<(SupportDrivenModel, Layout), SuspendedDriverError> {
    p.validate()?;
    let input_map = DMatrix::from_fn(4, 1, |i, _| if i == 3 { 1.0 } else { 0.0 });
    let (assembly, layout) = build(p);
    Ok((SupportDrivenModel::new(assembly, input_map)?, layout))
}

/// Output names of [`state_space`], in order.
pub const OUTPUTS: [&str; 9] = ["floor_Fz", "cushion_Fz", "seat_deflection", "seat_az", "pelvis_az", "L5_az", "L4_az", "L3_az", "head_az"];

/// The state-space model: input `floor_az` (cab floor, z up, gravity excluded); outputs
/// [`OUTPUTS`]: force from the cab floor on seat and driver (suspension plus the shins and
/// feet resting on the floor; z up, weight included), force from the cushion on the pelvis
/// (z up, static part included), suspension deflection (seat frame relative to the floor
/// about its static position, up positive), absolute vertical accelerations of the seat
/// frame, pelvis, L5, L4, L3 and head.
pub fn state_space(p: &SuspendedDriverParameters) -> Result<StateSpace, SuspendedDriverError> {
    let (model, layout) = support_driven_with_layout(p)?;
    let a = &model.assembly;
    let at = |i: usize| a.bodies[i].cog_m;
    // shins and feet are carried by the floor joint: their weight and inertia m14 (g + a)
    let feet = {
        let mut rows = model.support_force_rows(Anchor::Floor).row(1);
        rows.input[(0, 0)] += MASSES_KG[SHINS_FEET];
        rows.static_value[0] += MASSES_KG[SHINS_FEET] * GRAVITY_M_PER_S2;
        rows
    };
    let cushion_spring = model.spring_force_rows(layout.cushion_spring).row(0);
    let cushion_damper = model.damper_force_rows(layout.cushion_damper).row(0);
    // cushion strain is pelvis relative to frame: its tension pulls the pelvis down, so the
    // force on the pelvis, z up, is minus the axial force
    let cushion = crate::mechanics::support_driven::OutputRows {
        state: -(&cushion_spring.state + &cushion_damper.state),
        input: -(&cushion_spring.input + &cushion_damper.input),
        static_value: -(&cushion_spring.static_value + &cushion_damper.static_value),
    };
    let outputs = vec![
        (Signal::new("floor_Fz", "N", "force from the cab floor on seat and driver, z up"), feet),
        (Signal::new("cushion_Fz", "N", "force from the cushion on the pelvis, z up"), cushion),
        (Signal::new("seat_deflection", "m", "suspension deflection, up positive"), model.point_relative_displacement_rows(SEAT_FRAME, &at(SEAT_FRAME)).row(1)),
        (Signal::new("seat_az", "m/s2", "seat frame acceleration"), model.point_acceleration_rows(SEAT_FRAME, &at(SEAT_FRAME)).row(1)),
        (Signal::new("pelvis_az", "m/s2", "pelvis acceleration"), model.point_acceleration_rows(PELVIS, &at(PELVIS)).row(1)),
        (Signal::new("L5_az", "m/s2", "L5 acceleration"), model.point_acceleration_rows(L5, &at(L5)).row(1)),
        (Signal::new("L4_az", "m/s2", "L4 acceleration"), model.point_acceleration_rows(L4, &at(L4)).row(1)),
        (Signal::new("L3_az", "m/s2", "L3 acceleration"), model.point_acceleration_rows(L3, &at(L3)).row(1)),
        (Signal::new("head_az", "m/s2", "head acceleration"), model.point_acceleration_rows(HEAD, &at(HEAD)).row(1)),
    ];
    Ok(model.state_space(vec![Signal::new("floor_az", "m/s2", "cab floor acceleration, z up")], outputs)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_names_the_cushion_elements() {
        let (a, layout) = build(&SuspendedDriverParameters::default());
        let p = SuspendedDriverParameters::default();
        assert_eq!(a.springs[layout.cushion_spring].geometry.name, "cushion");
        assert_eq!(a.springs[layout.cushion_spring].axial_n_per_m, p.cushion_stiffness_n_per_m);
        assert_eq!(a.dampers[layout.cushion_damper].geometry.name, "cushion");
        assert_eq!(a.dampers[layout.cushion_damper].axial_n_s_per_m, p.cushion_damping_n_s_per_m);
    }

    #[test]
    fn a_bad_seat_parameter_is_named_with_its_value() {
        let p = SuspendedDriverParameters { seat_damping_n_s_per_m: -1.0, ..Default::default() };
        let e = p.validate().unwrap_err();
        assert!(matches!(e, SuspendedDriverError::Parameter { name: "seat_damping", positive: false, .. }), "{e:?}");
        assert_eq!(e.to_string(), "seat_damping = -1 must be non-negative");
    }
}
