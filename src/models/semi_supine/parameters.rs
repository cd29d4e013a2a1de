//! Parameters of the semi-supine human model of Govindan et al.: geometry of Table 1 and the
//! optimised masses, inertias, stiffnesses and damping coefficients of Tables 2–4.
//!
//! Segments (index 0…4 here, 1…5 in the paper): head-neck, torso-arms, pelvis, thighs,
//! legs. Joint k (0…3 here, J1…J4 in the paper) connects segment k and k + 1 (neck, lumbar
//! spine at L5, hip, knee). Contact point i is where segment i rests on the support.

use crate::models::PhysicsError;
use nalgebra::Vector2;

/// Number of rigid segments.
pub const SEGMENTS: usize = 5;
/// Number of bushing joints between adjacent segments.
pub const JOINTS: usize = 4;

/// Segment names, as used in output and parameter names.
pub const SEGMENT_NAMES: [&str; SEGMENTS] = ["head", "torso", "pelvis", "thighs", "legs"];
/// Joint names (J1…J4 of Table 1).
pub const JOINT_NAMES: [&str; JOINTS] = ["neck", "lumbar", "hip", "knee"];

/// Table 1 (mm → m): centres of gravity G1…G5, joints J1…J4 and contact points C1…C5 in the
/// sagittal plane (x along the body towards the head, z up, origin at the lumbar joint J2).
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    pub cog_m: [Vector2<f64>; SEGMENTS],
    pub joint_m: [Vector2<f64>; JOINTS],
    pub contact_m: [Vector2<f64>; SEGMENTS],
}

/// How the signs of the Table 1 coordinates are read: the printed table has lost every
/// minus sign, so only the magnitudes are known.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GeometryReading {
    /// Signs from the posture the paper describes (default; FMU enumeration value 1): head
    /// and torso on the +x side of the lumbar joint, pelvis, thighs and legs on the −x
    /// side; the contacts of torso and pelvis below the spine. The reasons for every sign
    /// are in docs/models/semi_supine.md.
    Posture = 1,
    /// Every coordinate positive, as the table is printed (FMU enumeration value 2): the
    /// lower legs then lie over the abdomen and the pelvis contact above its centre of
    /// gravity.
    AllPositive = 2,
}

impl GeometryReading {
    pub fn from_index(index: i32) -> Option<GeometryReading> {
        [GeometryReading::Posture, GeometryReading::AllPositive].into_iter().find(|r| *r as i32 == index)
    }
}

/// Table 1 as printed, in mm: (x, z) of G1…G5, J1…J4, C1…C5.
const TABLE_1_COG_MM: [(f64, f64); SEGMENTS] = [(610.0, 108.0), (391.0, 64.0), (21.0, 49.0), (67.0, 217.0), (241.0, 429.0)];
const TABLE_1_JOINT_MM: [(f64, f64); JOINTS] = [(567.0, 97.0), (0.0, 0.0), (55.0, 67.0), (87.0, 413.0)];
const TABLE_1_CONTACT_MM: [(f64, f64); SEGMENTS] = [(610.0, 18.0), (391.0, 26.0), (21.0, 66.0), (149.0, 217.0), (241.0, 384.0)];

/// Signs of the posture reading, (x, z) per point, in the order of the Table 1 arrays.
/// x: head and torso (G1, G2, J1, C1, C2) towards the head, everything from the pelvis on
/// (G3…G5, J3, J4, C3…C5) on the other side of the lumbar joint J2 at the origin.
/// z: positive except the contacts of torso and pelvis (C2, C3), which lie on the support
/// below the spine.
const POSTURE_COG_SIGNS: [(f64, f64); SEGMENTS] = [(1.0, 1.0), (1.0, 1.0), (-1.0, 1.0), (-1.0, 1.0), (-1.0, 1.0)];
const POSTURE_JOINT_SIGNS: [(f64, f64); JOINTS] = [(1.0, 1.0), (1.0, 1.0), (-1.0, 1.0), (-1.0, 1.0)];
const POSTURE_CONTACT_SIGNS: [(f64, f64); SEGMENTS] = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0), (-1.0, 1.0)];

impl Geometry {
    /// Govindan et al., Table 1 with the signs of `reading`.
    pub fn of_reading(reading: GeometryReading) -> Geometry {
        fn points<const N: usize>(mm: &[(f64, f64); N], signs: &[(f64, f64); N], reading: GeometryReading) -> [Vector2<f64>; N] {
            std::array::from_fn(|i| {
                let (sx, sz) = match reading {
                    GeometryReading::Posture => signs[i],
                    GeometryReading::AllPositive => (1.0, 1.0),
                };
                Vector2::new(sx * mm[i].0 * 1e-3, sz * mm[i].1 * 1e-3)
            })
        }
        Geometry {
            cog_m: points(&TABLE_1_COG_MM, &POSTURE_COG_SIGNS, reading),
            joint_m: points(&TABLE_1_JOINT_MM, &POSTURE_JOINT_SIGNS, reading),
            contact_m: points(&TABLE_1_CONTACT_MM, &POSTURE_CONTACT_SIGNS, reading),
        }
    }
}

impl Default for Geometry {
    /// Govindan et al., Table 1 read with the signs of the posture ([`GeometryReading::Posture`]).
    fn default() -> Self {
        Geometry::of_reading(GeometryReading::Posture)
    }
}

/// The 46 identified parameters Γ of equation (22), optimised values of Tables 2–4, and the
/// geometry of Table 1. Arrays are indexed by segment (contacts) or joint.
#[derive(Debug, Clone, PartialEq)]
pub struct SemiSupineParameters {
    /// Table 2, m1…m5 [kg] (sum 66.398 kg, the median subject mass 66.4 kg).
    pub segment_mass_kg: [f64; SEGMENTS],
    /// Table 2, I1…I5: pitch moments of inertia about the centres of gravity [kg·m²].
    pub segment_inertia_kg_m2: [f64; SEGMENTS],
    /// Table 3, kh1…kh5: horizontal (x) stiffness of the tissue under each segment [N/m].
    pub contact_horizontal_stiffness_n_per_m: [f64; SEGMENTS],
    /// Table 3, kv1…kv5: vertical (z) stiffness of the tissue under each segment [N/m].
    pub contact_vertical_stiffness_n_per_m: [f64; SEGMENTS],
    /// Table 3, k1…k4: translational joint stiffness, the same in x and z [N/m].
    pub joint_translational_stiffness_n_per_m: [f64; JOINTS],
    /// Table 4, kr1…kr4: rotational joint stiffness on the relative pitch [N·m/rad].
    pub joint_rotational_stiffness_nm_per_rad: [f64; JOINTS],
    /// Table 3, ch1…ch5 [N·s/m].
    pub contact_horizontal_damping_n_s_per_m: [f64; SEGMENTS],
    /// Table 3, cv1…cv5 [N·s/m].
    pub contact_vertical_damping_n_s_per_m: [f64; SEGMENTS],
    /// Table 3, c1…c4 [N·s/m].
    pub joint_translational_damping_n_s_per_m: [f64; JOINTS],
    /// Table 4, cr1…cr4 [N·m·s/rad].
    pub joint_rotational_damping_nm_s_per_rad: [f64; JOINTS],
    /// Table 1.
    pub geometry: Geometry,
    /// How the Table 1 lever arms meet the Table 2–4 values (see [`LeverArmUnit`]).
    pub lever_arm_unit: LeverArmUnit,
}

/// The unit in which the lever arms of Table 1 (printed in mm) enter the equations of motion
/// together with the SI masses and stiffnesses of Tables 2–4.
///
/// The paper's printed responses (apparent-mass peak at 7.85 Hz, ten modes within
/// 0.1–20 Hz, the torso's vertical transmissibility peak near 8 Hz, the pelvis/thigh peak
/// at 13–15 Hz, the head's horizontal peaks below 5 Hz and near 10 Hz) are those of the
/// Appendix A matrices evaluated with the lever arms d in millimetres: the parameters were
/// identified that way. In a consistent SI model that is exactly the model with the Table 1
/// lever arms in metres and the pitch inertias I_i, rotational stiffnesses kr_k and rotational
/// damping cr_k multiplied by 10⁻⁶ (the pitch coordinate is then the true rotation in rad).
/// With the lever arms in metres and the tables read as SI, the model is the literal SI
/// reading of the paper, and its apparent-mass peak lies at 8.52 Hz (posture signs; 8.61 Hz
/// all positive) instead.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LeverArmUnit {
    /// As the paper computed its results (default; FMU enumeration value 1).
    Millimetre = 1,
    /// Table values read as SI throughout (FMU enumeration value 2).
    Metre = 2,
}

impl LeverArmUnit {
    pub fn from_index(index: i32) -> Option<LeverArmUnit> {
        [LeverArmUnit::Millimetre, LeverArmUnit::Metre].into_iter().find(|u| *u as i32 == index)
    }

    /// Factor on I_i, kr_k and cr_k that gives the SI-consistent model of this convention.
    pub fn rotational_factor(self) -> f64 {
        match self {
            LeverArmUnit::Millimetre => 1e-6,
            LeverArmUnit::Metre => 1.0,
        }
    }

    /// Lever-arm length unit in metres (10⁻³ for mm), for evaluating Appendix A as printed.
    pub fn length_unit_m(self) -> f64 {
        match self {
            LeverArmUnit::Millimetre => 1e-3,
            LeverArmUnit::Metre => 1.0,
        }
    }
}

impl Default for SemiSupineParameters {
    /// The optimised ("Optimized" columns) values of Tables 2–4 and Table 1.
    fn default() -> Self {
        SemiSupineParameters {
            segment_mass_kg: [5.693, 26.858, 11.302, 18.193, 4.352],
            segment_inertia_kg_m2: [1.352, 1.030, 0.977, 0.926, 0.980],
            contact_horizontal_stiffness_n_per_m: [6790.025, 7863.712, 1864.758, 1619.151, 5223.895],
            contact_vertical_stiffness_n_per_m: [36_381.671, 66_774.301, 158_837.653, 179_134.918, 12_597.343],
            joint_translational_stiffness_n_per_m: [23_859.866, 12_332.309, 11_863.965, 32_093.861],
            joint_rotational_stiffness_nm_per_rad: [101.8995, 107.4917, 378.457, 130.7559],
            contact_horizontal_damping_n_s_per_m: [100.047, 100.257, 3567.244, 688.992, 780.596],
            contact_vertical_damping_n_s_per_m: [3996.853, 676.217, 1515.299, 1723.840, 3998.378],
            joint_translational_damping_n_s_per_m: [102.387, 215.739, 2362.078, 3999.625],
            joint_rotational_damping_nm_s_per_rad: [431.852, 305.533, 675.375, 369.707],
            geometry: Geometry::default(),
            lever_arm_unit: LeverArmUnit::Millimetre,
        }
    }
}

/// Kind of an identified parameter (the letter groups of equation (22)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ParameterKind {
    /// m_i [kg]
    Mass,
    /// I_i [kg·m²]
    Inertia,
    /// kh_i [N/m]
    ContactHorizontalStiffness,
    /// kv_i [N/m]
    ContactVerticalStiffness,
    /// k_k [N/m]
    JointStiffness,
    /// kr_k [N·m/rad]
    JointRotationalStiffness,
    /// ch_i [N·s/m]
    ContactHorizontalDamping,
    /// cv_i [N·s/m]
    ContactVerticalDamping,
    /// c_k [N·s/m]
    JointDamping,
    /// cr_k [N·m·s/rad]
    JointRotationalDamping,
}

impl ParameterKind {
    /// The paper's symbol without index: m, I, kh, kv, k, kr, ch, cv, c, cr.
    pub fn symbol(self) -> &'static str {
        match self {
            ParameterKind::Mass => "m",
            ParameterKind::Inertia => "I",
            ParameterKind::ContactHorizontalStiffness => "kh",
            ParameterKind::ContactVerticalStiffness => "kv",
            ParameterKind::JointStiffness => "k",
            ParameterKind::JointRotationalStiffness => "kr",
            ParameterKind::ContactHorizontalDamping => "ch",
            ParameterKind::ContactVerticalDamping => "cv",
            ParameterKind::JointDamping => "c",
            ParameterKind::JointRotationalDamping => "cr",
        }
    }

    /// Number of parameters of this kind (5 per segment, 4 per joint).
    pub fn count(self) -> usize {
        match self {
            ParameterKind::Mass
            | ParameterKind::Inertia
            | ParameterKind::ContactHorizontalStiffness
            | ParameterKind::ContactVerticalStiffness
            | ParameterKind::ContactHorizontalDamping
            | ParameterKind::ContactVerticalDamping => SEGMENTS,
            _ => JOINTS,
        }
    }

    /// Name stem of the FMU parameters, e.g. `contact_vertical_stiffness` (+ `_torso`).
    pub fn variable_stem(self) -> &'static str {
        match self {
            ParameterKind::Mass => "mass",
            ParameterKind::Inertia => "inertia",
            ParameterKind::ContactHorizontalStiffness => "contact_horizontal_stiffness",
            ParameterKind::ContactVerticalStiffness => "contact_vertical_stiffness",
            ParameterKind::JointStiffness => "joint_stiffness",
            ParameterKind::JointRotationalStiffness => "joint_rotational_stiffness",
            ParameterKind::ContactHorizontalDamping => "contact_horizontal_damping",
            ParameterKind::ContactVerticalDamping => "contact_vertical_damping",
            ParameterKind::JointDamping => "joint_damping",
            ParameterKind::JointRotationalDamping => "joint_rotational_damping",
        }
    }

    pub fn is_joint(self) -> bool {
        self.count() == JOINTS
    }
}

/// One identified parameter: kind and 0-based segment/joint index (`kv2` = vertical contact
/// stiffness of segment index 1, the torso).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct ParameterId {
    pub kind: ParameterKind,
    pub index: usize,
}

impl ParameterId {
    /// The paper's symbol, e.g. `kv2`, `m1`, `cr4`.
    pub fn symbol(&self) -> String {
        format!("{}{}", self.kind.symbol(), self.index + 1)
    }

    /// The FMU parameter name, e.g. `contact_vertical_stiffness_torso`, `joint_stiffness_hip`.
    pub fn variable_name(&self) -> String {
        let place = if self.kind.is_joint() { JOINT_NAMES[self.index] } else { SEGMENT_NAMES[self.index] };
        format!("{}_{}", self.kind.variable_stem(), place)
    }

    /// Parse the paper's symbol (`kv2`, `I3`, `cr1`).
    pub fn from_symbol(symbol: &str) -> Option<ParameterId> {
        all_parameters().into_iter().find(|p| p.symbol() == symbol)
    }
}

const KINDS: [ParameterKind; 10] = [
    ParameterKind::Mass,
    ParameterKind::Inertia,
    ParameterKind::ContactHorizontalStiffness,
    ParameterKind::ContactVerticalStiffness,
    ParameterKind::JointStiffness,
    ParameterKind::JointRotationalStiffness,
    ParameterKind::ContactHorizontalDamping,
    ParameterKind::ContactVerticalDamping,
    ParameterKind::JointDamping,
    ParameterKind::JointRotationalDamping,
];

/// All 46 parameters of Γ, equation (22), grouped by kind (m, I, kh, kv, k, kr, ch, cv, c, cr).
pub fn all_parameters() -> Vec<ParameterId> {
    KINDS.iter().flat_map(|&kind| (0..kind.count()).map(move |index| ParameterId { kind, index })).collect()
}

/// The 41 parameters χ of the sensitivity analysis, equation (28): Γ without the inertias.
pub fn sensitivity_parameters() -> Vec<ParameterId> {
    all_parameters().into_iter().filter(|p| p.kind != ParameterKind::Inertia).collect()
}

impl SemiSupineParameters {
    fn slot(&self, kind: ParameterKind) -> &[f64] {
        match kind {
            ParameterKind::Mass => &self.segment_mass_kg,
            ParameterKind::Inertia => &self.segment_inertia_kg_m2,
            ParameterKind::ContactHorizontalStiffness => &self.contact_horizontal_stiffness_n_per_m,
            ParameterKind::ContactVerticalStiffness => &self.contact_vertical_stiffness_n_per_m,
            ParameterKind::JointStiffness => &self.joint_translational_stiffness_n_per_m,
            ParameterKind::JointRotationalStiffness => &self.joint_rotational_stiffness_nm_per_rad,
            ParameterKind::ContactHorizontalDamping => &self.contact_horizontal_damping_n_s_per_m,
            ParameterKind::ContactVerticalDamping => &self.contact_vertical_damping_n_s_per_m,
            ParameterKind::JointDamping => &self.joint_translational_damping_n_s_per_m,
            ParameterKind::JointRotationalDamping => &self.joint_rotational_damping_nm_s_per_rad,
        }
    }

    fn slot_mut(&mut self, kind: ParameterKind) -> &mut [f64] {
        match kind {
            ParameterKind::Mass => &mut self.segment_mass_kg,
            ParameterKind::Inertia => &mut self.segment_inertia_kg_m2,
            ParameterKind::ContactHorizontalStiffness => &mut self.contact_horizontal_stiffness_n_per_m,
            ParameterKind::ContactVerticalStiffness => &mut self.contact_vertical_stiffness_n_per_m,
            ParameterKind::JointStiffness => &mut self.joint_translational_stiffness_n_per_m,
            ParameterKind::JointRotationalStiffness => &mut self.joint_rotational_stiffness_nm_per_rad,
            ParameterKind::ContactHorizontalDamping => &mut self.contact_horizontal_damping_n_s_per_m,
            ParameterKind::ContactVerticalDamping => &mut self.contact_vertical_damping_n_s_per_m,
            ParameterKind::JointDamping => &mut self.joint_translational_damping_n_s_per_m,
            ParameterKind::JointRotationalDamping => &mut self.joint_rotational_damping_nm_s_per_rad,
        }
    }

    pub fn get(&self, id: ParameterId) -> f64 {
        self.slot(id.kind)[id.index]
    }

    pub fn set(&mut self, id: ParameterId, value: f64) {
        self.slot_mut(id.kind)[id.index] = value;
    }

    /// Total body mass Σ m_i [kg].
    pub fn total_mass_kg(&self) -> f64 {
        self.segment_mass_kg.iter().sum()
    }

    /// Masses and inertias must be positive, stiffnesses and damping coefficients finite and
    /// non-negative (the translational contact stiffness kv_i positive so the body is held),
    /// geometry finite.
    pub fn validate(&self) -> Result<(), PhysicsError> {
        for id in all_parameters() {
            let v = self.get(id);
            let positive = matches!(
                id.kind,
                ParameterKind::Mass | ParameterKind::Inertia | ParameterKind::ContactVerticalStiffness
            );
            let ok = v.is_finite() && v <= 1.0e9 && if positive { v > 0.0 } else { v >= 0.0 };
            if !ok {
                let rule = if positive { "finite, positive and at most 1e9" } else { "finite, non-negative and at most 1e9" };
                return Err(PhysicsError::InvalidValue {
                    variable: id.variable_name(),
                    message: format!("{} = {v} must be {rule}", id.symbol()),
                });
            }
        }
        let g = &self.geometry;
        if g.cog_m.iter().chain(&g.joint_m).chain(&g.contact_m).any(|p| !(p.x.is_finite() && p.y.is_finite())) {
            return Err(PhysicsError::Failed("semi-supine geometry contains a non-finite coordinate".into()));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn there_are_46_identified_and_41_sensitivity_parameters_with_unique_symbols() {
        let all = all_parameters();
        assert_eq!(all.len(), 46);
        assert_eq!(sensitivity_parameters().len(), 41);
        let mut symbols: Vec<String> = all.iter().map(|p| p.symbol()).collect();
        symbols.sort();
        symbols.dedup();
        assert_eq!(symbols.len(), 46);
        assert_eq!(ParameterId::from_symbol("kv2").map(|p| p.variable_name()).as_deref(), Some("contact_vertical_stiffness_torso"));
    }

    #[test]
    fn table_2_masses_add_up_to_the_median_subject_mass() {
        // Section 3: masses constrained to the median mass 66.4 kg.
        let m = SemiSupineParameters::default().total_mass_kg();
        assert!((m - 66.4).abs() < 0.01, "{m}");
    }

    #[test]
    fn validation_names_the_offending_parameter() {
        let mut p = SemiSupineParameters::default();
        p.set(ParameterId::from_symbol("m3").unwrap(), 0.0);
        match p.validate() {
            Err(PhysicsError::InvalidValue { variable, .. }) => assert_eq!(variable, "mass_pelvis"),
            other => panic!("{other:?}"),
        }
    }
}
