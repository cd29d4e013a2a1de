//! Parameters of the SagittalSpine model (the bond-graph sagittal-spine paper). The paper prints no numbers: it names
//! the literature it takes them from (section 2.7 and 2.6). Each value below states the
//! source used and, where the paper's sources disagree, the range they span.
//!
//! Conventions: x forward, z up, angles counter-clockwise seen from the subject's right
//! (x towards z), 90° = vertical. Body order bottom to top: pelvis, L5, L4, L3, L2, L1,
//! thorax (rigid thoracic spine with ribcage and arms), head (with the cervical spine's
//! mass). Joint `j` connects body `j` (bottom) with body `j + 1` (top).

/// Number of bodies: pelvis, L5 … L1, thorax, head.
pub const BODIES: usize = 8;
/// Number of all-DOF compliances: L5/S1, L4/L5, L3/L4, L2/L3, L1/L2, T12/L1, neck.
pub const JOINTS: usize = 7;
pub const BODY_NAMES: [&str; BODIES] = ["pelvis", "L5", "L4", "L3", "L2", "L1", "thorax", "head"];
pub const JOINT_NAMES: [&str; JOINTS] = ["L5S1", "L4L5", "L3L4", "L2L3", "L1L2", "T12L1", "neck"];
pub const PELVIS: usize = 0;
pub const L3: usize = 3;
pub const THORAX: usize = 6;
pub const HEAD: usize = 7;
/// Joint index of the L3/L4 motion segment (bottom body L4).
pub const L3L4: usize = 2;
pub const L4L5: usize = 1;
pub const L5S1: usize = 0;

/// De Leva (1996), table 4, male segment masses as fractions of body mass.
pub mod de_leva_male {
    pub const HEAD_NECK: f64 = 0.0694;
    pub const UPPER_TRUNK: f64 = 0.1596;
    pub const MIDDLE_TRUNK: f64 = 0.1633;
    pub const LOWER_TRUNK: f64 = 0.1117;
    pub const UPPER_ARM: f64 = 0.0271;
    pub const FOREARM: f64 = 0.0162;
    pub const HAND: f64 = 0.0061;
    /// Mean body mass of de Leva's male sample [kg].
    pub const BODY_MASS_KG: f64 = 73.0;
}

/// Stiffness and damping of one all-DOF compliance (fig. 4 of the bond-graph spine paper, eqs. 18–20).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointParameters {
    /// Axial (compression) stiffness k_a [N/m].
    pub axial_stiffness_n_per_m: f64,
    /// Shear stiffness k_s [N/m].
    pub shear_stiffness_n_per_m: f64,
    /// Rotary (flexion/extension) stiffness k_r [N·m/rad].
    pub rotary_stiffness_nm_per_rad: f64,
    /// Axial damping b_a [N·s/m].
    pub axial_damping_ns_per_m: f64,
    /// Shear damping b_s [N·s/m].
    pub shear_damping_ns_per_m: f64,
    /// Rotary damping b_r [N·m·s/rad].
    pub rotary_damping_nms_per_rad: f64,
}

impl JointParameters {
    /// Damping proportional to stiffness with one time constant τ = b/k for all three DOFs.
    pub fn stiffness_proportional(axial_n_per_m: f64, shear_n_per_m: f64, rotary_nm_per_rad: f64, time_constant_s: f64) -> Self {
        JointParameters {
            axial_stiffness_n_per_m: axial_n_per_m,
            shear_stiffness_n_per_m: shear_n_per_m,
            rotary_stiffness_nm_per_rad: rotary_nm_per_rad,
            axial_damping_ns_per_m: time_constant_s * axial_n_per_m,
            shear_damping_ns_per_m: time_constant_s * shear_n_per_m,
            rotary_damping_nms_per_rad: time_constant_s * rotary_nm_per_rad,
        }
    }

    pub fn without_damping(mut self) -> Self {
        self.axial_damping_ns_per_m = 0.0;
        self.shear_damping_ns_per_m = 0.0;
        self.rotary_damping_nms_per_rad = 0.0;
        self
    }
}

/// Mass, inertia, shape and soft-tissue restraint of one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyParameters {
    pub mass_kg: f64,
    /// Sagittal moment of inertia J about the centre of mass [kg·m²].
    pub inertia_kg_m2: f64,
    /// Distance along the tangent from the centre of mass down to the lower disc interface
    /// (D_T of the joint below; eq. 7 of the bond-graph spine paper) [m].
    pub half_thickness_below_m: f64,
    /// Distance along the tangent from the centre of mass up to the upper disc interface
    /// (D_B of the joint above; eq. 6 of the bond-graph spine paper) [m].
    pub half_thickness_above_m: f64,
    /// Initial tangent angle θ₀ from the forward horizontal, counter-clockwise [rad].
    pub tangent_angle_rad: f64,
    /// Passive soft-tissue rotary stiffness k_p (eq. 24 of the bond-graph spine paper) [N·m/rad].
    pub soft_tissue_stiffness_nm_per_rad: f64,
    /// Passive soft-tissue rotary damping b_p (eq. 24 of the bond-graph spine paper) [N·m·s/rad].
    pub soft_tissue_damping_nms_per_rad: f64,
}

/// All parameters of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct SagittalSpineParameters {
    pub bodies: [BodyParameters; BODIES],
    pub joints: [JointParameters; JOINTS],
    /// Height of each intervertebral disc between the interfaces of its two bodies [m].
    pub disc_height_m: f64,
    /// Vertical stiffness of seat cushion and buttocks between seat and pelvis [N/m].
    pub cushion_stiffness_n_per_m: f64,
    /// Vertical damping of seat cushion and buttocks [N·s/m].
    pub cushion_damping_ns_per_m: f64,
    /// Height of the pelvis centre of mass above the seat reference point at rest [m].
    pub pelvis_height_m: f64,
    pub gravity_m_per_s2: f64,
}

/// Seed section 2.1: "the thorax is 10 times more massive than each lumbar vertebra".
pub const THORAX_TO_LUMBAR_MASS_RATIO: f64 = 10.0;
/// Lumbar vertebral body height ≈ 27 mm (Ashton-Miller & Schultz 1997, lumbar bodies
/// 25–30 mm): half-thickness D of each lumbar vertebra [m].
pub const LUMBAR_HALF_THICKNESS_M: f64 = 0.0135;
/// Lumbar disc height ≈ 10 mm (Ashton-Miller & Schultz 1997: 8–12 mm) [m].
pub const LUMBAR_DISC_HEIGHT_M: f64 = 0.010;
/// Sagittal depth of the trunk at the lumbar levels (Pearsall, Reid & Livingston 1996,
/// CT slices: about 0.20 m) used for the slab inertia of a lumbar slice [m].
pub const LUMBAR_TRUNK_DEPTH_M: f64 = 0.20;

/// Lumbar motion-segment axial stiffness [N/m]: Markolf (1970) and Stokes et al. (2002)
/// report about 0.7–2.5 MN/m for lumbar segments; 1.5 MN/m is mid-range.
pub const LUMBAR_AXIAL_STIFFNESS_N_PER_M: f64 = 1.5e6;
/// Lumbar motion-segment antero-posterior shear stiffness [N/m]: Stokes et al. (2002),
/// Markolf (1970): about 100–200 N/mm; 150 N/mm.
pub const LUMBAR_SHEAR_STIFFNESS_N_PER_M: f64 = 1.5e5;
/// Lumbar motion-segment flexion/extension stiffness [N·m/rad]: Stokes et al. (2002),
/// about 1.5–3 N·m/deg with preload; 2 N·m/deg.
pub const LUMBAR_ROTARY_STIFFNESS_NM_PER_RAD: f64 = 2.0 * 180.0 / std::f64::consts::PI;
/// Damping time constant b/k of the lumbar segments [s]: Kasra, Shirazi-Adl & Drouin (1992)
/// measured axial damping of about 1.2 kN·s/m on segments of about 1.5 MN/m axial
/// stiffness (τ ≈ 0.8 ms); the same τ is used for shear and rotation.
pub const DISC_DAMPING_TIME_CONSTANT_S: f64 = 8.0e-4;

/// Lumped cervical spine between thorax and head: axial stiffness [N/m], of the order of
/// 10⁵ N/m that lumped seated-occupant models use for the head–neck link (the paper cites
/// such models: Cho & Yoon 2001; Kim, Kim & Yoon 2005); the value is recalled, not taken
/// from a table of the paper's sources.
pub const NECK_AXIAL_STIFFNESS_N_PER_M: f64 = 3.1e5;
/// Neck shear stiffness [N/m] (same order as the axial one, lumped cervical column).
pub const NECK_SHEAR_STIFFNESS_N_PER_M: f64 = 1.0e5;
/// Neck flexion/extension stiffness [N·m/rad] (a hinge for the head, McGill et al. 1994;
/// passive cervical stiffness of about 0.5 N·m/deg).
pub const NECK_ROTARY_STIFFNESS_NM_PER_RAD: f64 = 30.0;
/// Neck damping time constant [s]: 400 N·s/m on 3.1·10⁵ N/m, the order of head–neck
/// damping in lumped seated-occupant models.
pub const NECK_DAMPING_TIME_CONSTANT_S: f64 = 1.3e-3;

/// Passive soft-tissue restoring stiffness on each lumbar vertebra [N·m/rad] (ligaments
/// and muscle insertions; Shirazi-Adl 2006 models them as passive rotary restraints):
/// small against the disc's rotary stiffness.
pub const LUMBAR_SOFT_TISSUE_STIFFNESS_NM_PER_RAD: f64 = 10.0;
/// Passive soft-tissue restoring stiffness of the thorax relative to the pelvis [N·m/rad]:
/// an assumed value for the resting trunk (passive torso stiffness, McGill et al. 1994, plus
/// resting muscle tone), not a measured one. Below about 30 N·m/rad the passive column
/// buckles under the upper body's weight (linearised model unstable at 25 N·m/rad, as a
/// ligamentous spine is without muscles); the paper's L3 impulse response changes by under
/// 2 % between 50 and 1000 N·m/rad.
pub const THORAX_SOFT_TISSUE_STIFFNESS_NM_PER_RAD: f64 = 500.0;
/// Soft-tissue damping time constant b_p/k_p [s] (same as the discs' τ ×10: muscle tissue
/// is more viscous than disc).
pub const SOFT_TISSUE_DAMPING_TIME_CONSTANT_S: f64 = 8.0e-3;

/// Buttocks and seat cushion, vertical: Wan & Schimmels (1995) seated-occupant model,
/// k = 49 340 N/m, c = 2 475 N·s/m.
pub const CUSHION_STIFFNESS_N_PER_M: f64 = 49_340.0;
pub const CUSHION_DAMPING_NS_PER_M: f64 = 2_475.0;

fn degrees(d: f64) -> f64 {
    d.to_radians()
}

impl SagittalSpineParameters {
    /// The model for a subject of `body_mass_kg`, segment masses of de Leva (1996),
    /// sitting posture of the paper's section 2.6 sources (Pearsall et al. 1996; Bazrgari,
    /// Shirazi-Adl & Arjmand 2007): lumbar lordosis of 16° from L5 to L1 (sitting
    /// flattens the standing lordosis of about 30–40°), pelvis tilted back.
    pub fn for_body_mass(body_mass_kg: f64) -> Self {
        use de_leva_male as dl;
        let m = body_mass_kg;
        let arms_mass = 2.0 * (dl::UPPER_ARM + dl::FOREARM + dl::HAND) * m;
        let upper_trunk_mass = dl::UPPER_TRUNK * m;
        // Seed section 2.1 (citing de Leva 1996): the thorax is 10 times as massive as each
        // lumbar vertebra. The rest of de Leva's middle trunk (abdominal contents, which
        // rest in the pelvic bowl) is carried by the pelvis, so the total mass is de Leva's.
        let lumbar_mass = (upper_trunk_mass + arms_mass) / THORAX_TO_LUMBAR_MASS_RATIO;
        let abdomen_mass = dl::MIDDLE_TRUNK * m - 5.0 * lumbar_mass;
        let vertebra_height = 2.0 * LUMBAR_HALF_THICKNESS_M;
        let lumbar_inertia = lumbar_mass * (LUMBAR_TRUNK_DEPTH_M.powi(2) + vertebra_height.powi(2)) / 12.0;
        // Upper trunk: de Leva sagittal radius of gyration ≈ 0.12 m; arms as point masses
        // 0.15 m from the thorax centre of mass.
        let thorax_inertia = upper_trunk_mass * 0.12f64.powi(2) + arms_mass * 0.15f64.powi(2);
        let head_mass = dl::HEAD_NECK * m;
        // Head and neck: de Leva sagittal radius of gyration ≈ 0.0765 m.
        let head_inertia = head_mass * 0.0765f64.powi(2);
        let pelvis_mass = dl::LOWER_TRUNK * m + abdomen_mass;
        let lumbar = |angle_deg: f64| BodyParameters {
            mass_kg: lumbar_mass,
            inertia_kg_m2: lumbar_inertia,
            half_thickness_below_m: LUMBAR_HALF_THICKNESS_M,
            half_thickness_above_m: LUMBAR_HALF_THICKNESS_M,
            tangent_angle_rad: degrees(angle_deg),
            soft_tissue_stiffness_nm_per_rad: LUMBAR_SOFT_TISSUE_STIFFNESS_NM_PER_RAD,
            soft_tissue_damping_nms_per_rad: SOFT_TISSUE_DAMPING_TIME_CONSTANT_S * LUMBAR_SOFT_TISSUE_STIFFNESS_NM_PER_RAD,
        };
        let bodies = [
            BodyParameters {
                mass_kg: pelvis_mass,
                inertia_kg_m2: 0.0, // the pelvis does not rotate relative to the seat
                half_thickness_below_m: 0.0,
                // Pelvis centre of mass to the S1 endplate.
                half_thickness_above_m: 0.06,
                tangent_angle_rad: degrees(75.0),
                soft_tissue_stiffness_nm_per_rad: 0.0,
                soft_tissue_damping_nms_per_rad: 0.0,
            },
            lumbar(82.0),
            lumbar(86.0),
            lumbar(90.0),
            lumbar(94.0),
            lumbar(98.0),
            BodyParameters {
                mass_kg: upper_trunk_mass + arms_mass,
                inertia_kg_m2: thorax_inertia,
                // T12/L1 interface to the thorax-with-arms centre of mass, and on to C7/T1.
                half_thickness_below_m: 0.16,
                half_thickness_above_m: 0.16,
                tangent_angle_rad: degrees(92.0),
                soft_tissue_stiffness_nm_per_rad: THORAX_SOFT_TISSUE_STIFFNESS_NM_PER_RAD,
                soft_tissue_damping_nms_per_rad: SOFT_TISSUE_DAMPING_TIME_CONSTANT_S * THORAX_SOFT_TISSUE_STIFFNESS_NM_PER_RAD,
            },
            BodyParameters {
                mass_kg: head_mass,
                inertia_kg_m2: head_inertia,
                // C7/T1 to the centre of mass of head and neck, forward of the column.
                half_thickness_below_m: 0.12,
                half_thickness_above_m: 0.0,
                tangent_angle_rad: degrees(80.0),
                soft_tissue_stiffness_nm_per_rad: 0.0,
                soft_tissue_damping_nms_per_rad: 0.0,
            },
        ];
        let lumbar_joint = JointParameters::stiffness_proportional(
            LUMBAR_AXIAL_STIFFNESS_N_PER_M,
            LUMBAR_SHEAR_STIFFNESS_N_PER_M,
            LUMBAR_ROTARY_STIFFNESS_NM_PER_RAD,
            DISC_DAMPING_TIME_CONSTANT_S,
        );
        let neck = JointParameters::stiffness_proportional(
            NECK_AXIAL_STIFFNESS_N_PER_M,
            NECK_SHEAR_STIFFNESS_N_PER_M,
            NECK_ROTARY_STIFFNESS_NM_PER_RAD,
            NECK_DAMPING_TIME_CONSTANT_S,
        );
        SagittalSpineParameters {
            bodies,
            joints: [lumbar_joint, lumbar_joint, lumbar_joint, lumbar_joint, lumbar_joint, lumbar_joint, neck],
            disc_height_m: LUMBAR_DISC_HEIGHT_M,
            cushion_stiffness_n_per_m: CUSHION_STIFFNESS_N_PER_M,
            cushion_damping_ns_per_m: CUSHION_DAMPING_NS_PER_M,
            pelvis_height_m: 0.10,
            gravity_m_per_s2: crate::mechanics::multibody::GRAVITY_M_PER_S2,
        }
    }

    /// The same model with every damper removed (discs, soft tissue, cushion): an energy-
    /// conserving system.
    pub fn without_damping(mut self) -> Self {
        for j in &mut self.joints {
            *j = j.without_damping();
        }
        for b in &mut self.bodies {
            b.soft_tissue_damping_nms_per_rad = 0.0;
        }
        self.cushion_damping_ns_per_m = 0.0;
        self
    }

    /// Mass carried by the seat cushion [kg].
    pub fn total_mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass_kg).sum()
    }

    /// Checks what the equations need: positive masses and inertias of the free bodies,
    /// non-negative stiffness and damping.
    pub fn validate(&self) -> Result<(), SagittalSpineError> {
        for (i, b) in self.bodies.iter().enumerate() {
            if !(b.mass_kg.is_finite() && b.mass_kg > 0.0) {
                return Err(SagittalSpineError::parameter(format!("{} mass", BODY_NAMES[i]), b.mass_kg, " kg", Limit::Positive));
            }
            if i != PELVIS && !(b.inertia_kg_m2.is_finite() && b.inertia_kg_m2 > 0.0) {
                return Err(SagittalSpineError::parameter(format!("{} inertia", BODY_NAMES[i]), b.inertia_kg_m2, " kg·m²", Limit::Positive));
            }
            for (what, v) in [
                ("soft-tissue stiffness", b.soft_tissue_stiffness_nm_per_rad),
                ("soft-tissue damping", b.soft_tissue_damping_nms_per_rad),
                ("half-thickness", b.half_thickness_below_m),
                ("half-thickness", b.half_thickness_above_m),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(SagittalSpineError::parameter(format!("{} {what}", BODY_NAMES[i]), v, "", Limit::NotNegative));
                }
            }
        }
        for (j, p) in self.joints.iter().enumerate() {
            for (what, v) in [
                ("axial stiffness", p.axial_stiffness_n_per_m),
                ("shear stiffness", p.shear_stiffness_n_per_m),
                ("rotary stiffness", p.rotary_stiffness_nm_per_rad),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(SagittalSpineError::parameter(format!("{} {what}", JOINT_NAMES[j]), v, "", Limit::Positive));
                }
            }
            for (what, v) in [
                ("axial damping", p.axial_damping_ns_per_m),
                ("shear damping", p.shear_damping_ns_per_m),
                ("rotary damping", p.rotary_damping_nms_per_rad),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(SagittalSpineError::parameter(format!("{} {what}", JOINT_NAMES[j]), v, "", Limit::NotNegative));
                }
            }
        }
        if !(self.cushion_stiffness_n_per_m.is_finite() && self.cushion_stiffness_n_per_m > 0.0) {
            return Err(SagittalSpineError::parameter("cushion stiffness", self.cushion_stiffness_n_per_m, " N/m", Limit::Positive));
        }
        if !(self.cushion_damping_ns_per_m.is_finite() && self.cushion_damping_ns_per_m >= 0.0) {
            return Err(SagittalSpineError::parameter("cushion damping", self.cushion_damping_ns_per_m, " N·s/m", Limit::NotNegative));
        }
        if !(self.disc_height_m.is_finite() && self.disc_height_m >= 0.0) {
            return Err(SagittalSpineError::parameter("disc height", self.disc_height_m, " m", Limit::NotNegative));
        }
        Ok(())
    }
}

/// The bound a parameter breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limit {
    /// The value must be a positive finite number.
    Positive,
    /// The value must be a finite number, zero or above.
    NotNegative,
}

/// Why the spine model cannot be built or integrated.
#[derive(Debug, Clone)]
pub enum SagittalSpineError {
    /// A parameter (its name, e.g. "L3 mass") breaks its limit; `unit` is printed after
    /// the value (with its leading space, or empty).
    Parameter { name: String, value: f64, unit: &'static str, limit: Limit },
    /// The linearised static equilibrium equations have no solution.
    SingularEquilibrium,
    /// The integrator stopped (the numerics' error).
    Integration(crate::numerics::dormand_prince::IntegrationError),
}

impl SagittalSpineError {
    fn parameter(name: impl Into<String>, value: f64, unit: &'static str, limit: Limit) -> Self {
        SagittalSpineError::Parameter { name: name.into(), value, unit, limit }
    }
}

impl std::fmt::Display for SagittalSpineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SagittalSpineError::Parameter { name, value, unit, limit } => {
                let bound = match limit {
                    Limit::Positive => "be positive",
                    Limit::NotNegative => "not be negative",
                };
                write!(f, "{name} {value}{unit} must {bound}")
            }
            SagittalSpineError::SingularEquilibrium => f.write_str("the static equilibrium equations are singular"),
            SagittalSpineError::Integration(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SagittalSpineError {}

impl Default for SagittalSpineParameters {
    /// De Leva's 73 kg reference male.
    fn default() -> Self {
        SagittalSpineParameters::for_body_mass(de_leva_male::BODY_MASS_KG)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_parameter_keeps_its_message() {
        let p = SagittalSpineParameters { cushion_stiffness_n_per_m: 0.0, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().to_string(), "cushion stiffness 0 N/m must be positive");
        let p = SagittalSpineParameters { disc_height_m: -0.5, ..Default::default() };
        let e = p.validate().unwrap_err();
        assert!(matches!(e, SagittalSpineError::Parameter { limit: Limit::NotNegative, .. }), "{e:?}");
        assert_eq!(e.to_string(), "disc height -0.5 m must not be negative");
    }
}
