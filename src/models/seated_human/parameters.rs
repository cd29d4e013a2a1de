//! User-facing parameters of the seated-human model, with the values of Pankoke et al. as
//! defaults: Table 2 (stiffnesses), Table 3 (modal damping ratios), Table 4 (static muscle
//! force F₀ and pelvis moment M₀ of the 50th-percentile male), and the 50th-percentile
//! subject of equations (1)–(2) (1.742 m, 74.97 kg).

use crate::models::PhysicsError;

/// The three postures of Pankoke et al., Table 1 / Figure 5 (numbering as the FMU enumeration).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Posture {
    /// Erect torso, arms folded in front of the chest.
    Standard = 1,
    /// Bent forward, typical for crane operators.
    BentForward = 2,
    /// Relaxed, hands on a steering wheel, typical for truck drivers.
    Relaxed = 3,
}

impl Posture {
    pub const ALL: [Posture; 3] = [Posture::Standard, Posture::BentForward, Posture::Relaxed];

    pub fn from_index(index: i32) -> Option<Posture> {
        Posture::ALL.into_iter().find(|p| *p as i32 == index)
    }

    /// Name as used on the command line and in files: `standard`, `bent-forward`, `relaxed`.
    pub fn name(self) -> &'static str {
        match self {
            Posture::Standard => "standard",
            Posture::BentForward => "bent-forward",
            Posture::Relaxed => "relaxed",
        }
    }

    pub fn from_name(name: &str) -> Option<Posture> {
        let n = name.replace('_', "-").to_ascii_lowercase();
        Posture::ALL.into_iter().find(|p| p.name() == n)
    }
}

/// Spring stiffnesses of Pankoke et al., Table 2. Translational in N/m, torsional in N·m/rad.
/// "Axial" is along the connection's axis, "perpendicular" across it, in the sagittal plane.
/// Entries of Table 2 that are ∞ (rigid joints) or 0 are not parameters: rigid joints are
/// constraints of the assembly (head–neck and neck–torso across the axis, elbow, hip, knee).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Stiffnesses {
    pub head_neck_axial_n_per_m: f64,
    pub head_neck_torsional_nm_per_rad: f64,
    pub neck_torso_axial_n_per_m: f64,
    pub neck_torso_torsional_nm_per_rad: f64,
    pub torso_upper_arm_axial_n_per_m: f64,
    pub torso_upper_arm_perpendicular_n_per_m: f64,
    pub torso_forearm_contact_n_per_m: f64,
    /// Disc above L3: a third of a single disc's stiffness, standing for T12/L1…L2/L3 in series.
    pub torso_l3_disc_axial_n_per_m: f64,
    pub torso_l3_disc_perpendicular_n_per_m: f64,
    pub torso_l3_posterior_n_per_m: f64,
    /// Discs L3/L4, L4/L5, L5/S1 (disc with longitudinal ligaments, between endplate midpoints).
    pub lumbar_disc_axial_n_per_m: f64,
    pub lumbar_disc_perpendicular_n_per_m: f64,
    /// Posterior ligaments and articular processes, between spinous-process tips.
    pub lumbar_posterior_n_per_m: f64,
    /// Lower back muscles, torso to pelvis.
    pub back_muscle_n_per_m: f64,
    pub viscera_torso_axial_n_per_m: f64,
    pub viscera_torso_perpendicular_n_per_m: f64,
    pub viscera_internal_axial_n_per_m: f64,
    pub viscera_internal_perpendicular_n_per_m: f64,
    pub viscera_spine_axial_n_per_m: f64,
    pub viscera_spine_perpendicular_n_per_m: f64,
    pub viscera_pelvis_axial_n_per_m: f64,
    pub viscera_pelvis_perpendicular_n_per_m: f64,
    /// Pelvis and soft tissue between pelvis and seat (sum of both sides).
    pub pelvis_seat_axial_n_per_m: f64,
    pub pelvis_seat_perpendicular_n_per_m: f64,
    pub pelvis_seat_torsional_nm_per_rad: f64,
}

impl Default for Stiffnesses {
    /// Pankoke et al., Table 2.
    fn default() -> Self {
        Stiffnesses {
            head_neck_axial_n_per_m: 120_000.0,
            head_neck_torsional_nm_per_rad: 1_200.0,
            neck_torso_axial_n_per_m: 120_000.0,
            neck_torso_torsional_nm_per_rad: 1_200.0,
            torso_upper_arm_axial_n_per_m: 66_650.0,
            torso_upper_arm_perpendicular_n_per_m: 75_740.0,
            torso_forearm_contact_n_per_m: 100_000.0,
            torso_l3_disc_axial_n_per_m: 266_000.0,
            torso_l3_disc_perpendicular_n_per_m: 66_000.0,
            torso_l3_posterior_n_per_m: 12_800.0,
            lumbar_disc_axial_n_per_m: 800_000.0,
            lumbar_disc_perpendicular_n_per_m: 200_000.0,
            lumbar_posterior_n_per_m: 38_000.0,
            back_muscle_n_per_m: 10_000.0,
            viscera_torso_axial_n_per_m: 32_000.0,
            viscera_torso_perpendicular_n_per_m: 22_000.0,
            viscera_internal_axial_n_per_m: 32_000.0,
            viscera_internal_perpendicular_n_per_m: 22_000.0,
            viscera_spine_axial_n_per_m: 22_000.0,
            viscera_spine_perpendicular_n_per_m: 1_000.0,
            viscera_pelvis_axial_n_per_m: 32_000.0,
            viscera_pelvis_perpendicular_n_per_m: 22_000.0,
            pelvis_seat_axial_n_per_m: 64_000.0,
            pelvis_seat_perpendicular_n_per_m: 132_000.0,
            pelvis_seat_torsional_nm_per_rad: 147.4,
        }
    }
}

impl Stiffnesses {
    /// (name, value) of every stiffness, for validation and reporting.
    pub fn entries(&self) -> [(&'static str, f64); 25] {
        [
            ("head_neck_axial_n_per_m", self.head_neck_axial_n_per_m),
            ("head_neck_torsional_nm_per_rad", self.head_neck_torsional_nm_per_rad),
            ("neck_torso_axial_n_per_m", self.neck_torso_axial_n_per_m),
            ("neck_torso_torsional_nm_per_rad", self.neck_torso_torsional_nm_per_rad),
            ("torso_upper_arm_axial_n_per_m", self.torso_upper_arm_axial_n_per_m),
            ("torso_upper_arm_perpendicular_n_per_m", self.torso_upper_arm_perpendicular_n_per_m),
            ("torso_forearm_contact_n_per_m", self.torso_forearm_contact_n_per_m),
            ("torso_l3_disc_axial_n_per_m", self.torso_l3_disc_axial_n_per_m),
            ("torso_l3_disc_perpendicular_n_per_m", self.torso_l3_disc_perpendicular_n_per_m),
            ("torso_l3_posterior_n_per_m", self.torso_l3_posterior_n_per_m),
            ("lumbar_disc_axial_n_per_m", self.lumbar_disc_axial_n_per_m),
            ("lumbar_disc_perpendicular_n_per_m", self.lumbar_disc_perpendicular_n_per_m),
            ("lumbar_posterior_n_per_m", self.lumbar_posterior_n_per_m),
            ("back_muscle_n_per_m", self.back_muscle_n_per_m),
            ("viscera_torso_axial_n_per_m", self.viscera_torso_axial_n_per_m),
            ("viscera_torso_perpendicular_n_per_m", self.viscera_torso_perpendicular_n_per_m),
            ("viscera_internal_axial_n_per_m", self.viscera_internal_axial_n_per_m),
            ("viscera_internal_perpendicular_n_per_m", self.viscera_internal_perpendicular_n_per_m),
            ("viscera_spine_axial_n_per_m", self.viscera_spine_axial_n_per_m),
            ("viscera_spine_perpendicular_n_per_m", self.viscera_spine_perpendicular_n_per_m),
            ("viscera_pelvis_axial_n_per_m", self.viscera_pelvis_axial_n_per_m),
            ("viscera_pelvis_perpendicular_n_per_m", self.viscera_pelvis_perpendicular_n_per_m),
            ("pelvis_seat_axial_n_per_m", self.pelvis_seat_axial_n_per_m),
            ("pelvis_seat_perpendicular_n_per_m", self.pelvis_seat_perpendicular_n_per_m),
            ("pelvis_seat_torsional_nm_per_rad", self.pelvis_seat_torsional_nm_per_rad),
        ]
    }
}

/// Modal damping ratios (fraction of critical), Table 3 of Pankoke et al., assigned to the undamped
/// modes by mode character (see `assembly`), plus one ratio for all modes above mode 8.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModalDampingRatios {
    /// Modes 1–8 of Table 3: 1st spinal bending, 2nd spinal bending, 1st vertical,
    /// 3rd spinal bending, shoulder, viscera vertical, viscera horizontal, 2nd vertical.
    pub table3: [f64; 8],
    /// Modes above mode 8 (local modes of neck, vertebrae, legs; 20 Hz … 1 kHz). The paper
    /// prints none; 15 % continues the ratio of its highest mode (mode 8) so that these
    /// stiff local modes stay well damped without dominating the response.
    pub higher_modes: f64,
}

impl Default for ModalDampingRatios {
    fn default() -> Self {
        ModalDampingRatios { table3: [0.10, 0.35, 0.26, 0.20, 0.05, 0.10, 0.10, 0.15], higher_modes: 0.15 }
    }
}

/// Static muscle force F₀ [N] and pelvis moment M₀ [N·m] of the 50th-percentile male per
/// posture, Table 4 of Pankoke et al.; scaled by equations (3)–(4).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StaticLoads {
    pub force_standard_n: f64,
    pub moment_standard_nm: f64,
    pub force_bent_forward_n: f64,
    pub moment_bent_forward_nm: f64,
    pub force_relaxed_n: f64,
    pub moment_relaxed_nm: f64,
}

impl Default for StaticLoads {
    fn default() -> Self {
        StaticLoads {
            force_standard_n: 218.0,
            moment_standard_nm: 9.0,
            force_bent_forward_n: 605.0,
            moment_bent_forward_nm: 45.0,
            force_relaxed_n: 317.0,
            moment_relaxed_nm: 10.0,
        }
    }
}

impl StaticLoads {
    /// (F₀ [N], M₀ [N·m]) for a posture.
    pub fn for_posture(&self, posture: Posture) -> (f64, f64) {
        match posture {
            Posture::Standard => (self.force_standard_n, self.moment_standard_nm),
            Posture::BentForward => (self.force_bent_forward_n, self.moment_bent_forward_nm),
            Posture::Relaxed => (self.force_relaxed_n, self.moment_relaxed_nm),
        }
    }
}

/// Everything the model is built from.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SeatedHumanParameters {
    /// Body height [m]; the model is valid for 1.4–2.1 m.
    pub body_height_m: f64,
    /// Body mass [kg].
    pub body_mass_kg: f64,
    pub posture: Posture,
    /// true: the footrest moves with the seat pan (the paper's rig), floor inputs are unused;
    /// false: the feet follow the floor inputs.
    pub feet_on_seat: bool,
    pub stiffness: Stiffnesses,
    pub damping: ModalDampingRatios,
    pub static_loads: StaticLoads,
    /// Optional model elements beyond Pankoke et al., all off by default (see [`Extensions`]).
    pub extensions: Extensions,
}

/// Optional elements of the body and its support that the paper does not have. Every value
/// 0 means "element absent": the assembly then is exactly the paper's. Identified by
/// `seated-human calibrate` (docs/calibration.md).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Extensions {
    /// Viscous dashpot [N·s/m] in parallel with each lumbar disc (L3/L4, L4/L5, L5/S1 and the
    /// torso/L3 disc), acting on the axial elongation rate: discrete, non-proportional
    /// damping of viscoelastic discs, in addition to the modal damping.
    pub disc_damping_ns_per_m: f64,
    /// Backrest or hand contact: an isotropic spring [N/m] (x and z) from the torso's centre
    /// of gravity to the seat frame (which moves with the seat pan). Its force is not part
    /// of `seat_Fx`/`seat_Fz` (the seat-pan force); it closes through `feet_*`.
    pub support_contact_n_per_m: f64,
    /// Seat cushion under the pelvis: a spring [N/m] ∥ damper
    /// [`Extensions::cushion_damping_ns_per_m`] in series between the seat pan and the
    /// pelvis–seat tissue, vertical (its top's deflection is one more state; the top is
    /// massless unless [`Extensions::cushion_mass_kg`] > 0). 0 = absent
    /// (rigid seat, as in Pankoke et al.). The seat height is taken as set so that the loaded
    /// cushion top is where the rigid seat was: the static forces do not change.
    pub cushion_stiffness_n_per_m: f64,
    /// Damper of the seat cushion [N·s/m]; must be positive when the cushion is present.
    pub cushion_damping_ns_per_m: f64,
    /// Moving mass of the cushion top [kg] (top plate/foam layer between the cushion spring
    /// ∥ damper and the pelvis tissue), 0–[`MAX_CUSHION_MASS_KG`]; needs the cushion
    /// (`cushion_stiffness_n_per_m` > 0). 0 = massless top (one state `cushion_dz`); > 0:
    /// the top is a second-order DOF (states `cushion_dz`, `cushion_vz`),
    /// m_c (ẅ + a_seat,z) = −k_c w − c_c ẇ − F_pan. The mass is above the force plate, so
    /// `seat_Fz` is the cushion spring ∥ damper force: the force on the body plus
    /// m_c·(absolute top acceleration), and its static part includes the top's weight m_c·g
    /// (the plate carries it; the 0 Hz apparent mass then equals seat_Fz/g). Vertical only:
    /// horizontally the top moves with the seat frame, whose inertia is not in `seat_Fx`.
    /// The body's statics (disc forces, `feet_*`) are unchanged.
    pub cushion_mass_kg: f64,
    /// Amplitude-dependent pelvis–seat tissue β [1/m]: the axial force of the pelvis–seat
    /// spring is k_a·e·σ(e) in its dynamic axial deflection e (from the static
    /// equilibrium), with the secant factor σ = 1/(1 + β|e|) for β > 0 (the tissue softens
    /// with vibration magnitude, the resonance falls with level) and σ = 1 + |β||e| for
    /// β < 0 (hardening). 0 = linear, as in Pankoke et al.. The modes and FRFs of the model are
    /// those at small amplitude (σ = 1); time responses (the FMU, `simulate`) integrate the
    /// law ([`crate::numerics::feedback`]).
    pub pelvis_tissue_softening_per_m: f64,
}

/// Largest moving mass of the seat cushion's top [kg] (a top plate and foam layer).
pub const MAX_CUSHION_MASS_KG: f64 = 5.0;

/// Largest |β| of the pelvis tissue law [1/m]: at 1 mm deflection the secant stiffness is
/// then 1/11 (softening) or 11 times (hardening) the linear value.
pub const MAX_PELVIS_TISSUE_SOFTENING_PER_M: f64 = 1.0e4;

impl Default for SeatedHumanParameters {
    /// The 50th-percentile male of Pankoke et al. (equations 1–2) in standard posture.
    fn default() -> Self {
        SeatedHumanParameters {
            body_height_m: 1.742,
            body_mass_kg: 74.97,
            posture: Posture::Standard,
            feet_on_seat: true,
            stiffness: Stiffnesses::default(),
            damping: ModalDampingRatios::default(),
            static_loads: StaticLoads::default(),
            extensions: Extensions::default(),
        }
    }
}

impl SeatedHumanParameters {
    /// Parameters from JSON: either a parameter object (any field may be left out: the
    /// default stands) or a calibration result (`calibrated.json`) whose `parameters`
    /// object is used. Validated; errors name `source`, and line and column for bad JSON.
    pub fn from_json(text: &str, source: &str) -> Result<SeatedHumanParameters, PhysicsError> {
        let failed = |message: String| PhysicsError::InvalidValue { variable: "parameter_file".into(), message };
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| failed(format!("{source}: line {}, column {}: {e}", e.line(), e.column())))?;
        let inner = value.get("parameters").cloned().unwrap_or(value);
        let parameters: SeatedHumanParameters = serde_json::from_value(inner).map_err(|e| failed(format!("{source}: {e}")))?;
        parameters.validate().map_err(|e| match e {
            PhysicsError::InvalidValue { variable, message } => {
                failed(format!("{source}: key '{}' (FMU parameter {variable}): {message}", json_key(&variable)))
            }
            other => failed(format!("{source}: {other}")),
        })?;
        Ok(parameters)
    }

    /// [`SeatedHumanParameters::from_json`] of a file.
    pub fn from_file(path: &std::path::Path) -> Result<SeatedHumanParameters, PhysicsError> {
        let text = std::fs::read_to_string(path).map_err(|e| PhysicsError::InvalidValue {
            variable: "parameter_file".into(),
            message: format!("{}: {e}", path.display()),
        })?;
        SeatedHumanParameters::from_json(&text, &path.display().to_string())
    }
}

/// The key in a parameter JSON of the FMU parameter `variable` (as [`SeatedHumanParameters::validate`]
/// names them), for messages about a file.
fn json_key(variable: &str) -> String {
    let stiffness = Stiffnesses::default();
    if stiffness.entries().iter().any(|(name, _)| *name == variable) {
        return format!("stiffness.{variable}");
    }
    if let Some(mode) = variable.strip_prefix("damping_ratio_mode") {
        let index: usize = mode.parse().unwrap_or(1);
        return format!("damping.table3[{}]", index.saturating_sub(1));
    }
    if let Some(rest) = variable.strip_prefix("static_") {
        let unit = if rest.starts_with("force") { "n" } else { "nm" };
        return format!("static_loads.{rest}_{unit}");
    }
    match variable {
        "body_height" => "body_height_m".into(),
        "body_mass" => "body_mass_kg".into(),
        "damping_ratio_higher_modes" => "damping.higher_modes".into(),
        "disc_damping" => "extensions.disc_damping_ns_per_m".into(),
        "support_contact_stiffness" => "extensions.support_contact_n_per_m".into(),
        "cushion_stiffness" => "extensions.cushion_stiffness_n_per_m".into(),
        "cushion_damping" => "extensions.cushion_damping_ns_per_m".into(),
        "cushion_mass" => "extensions.cushion_mass_kg".into(),
        "pelvis_tissue_softening" => "extensions.pelvis_tissue_softening_per_m".into(),
        other => other.into(),
    }
}

/// Valid range of body height [m] (anthropometric range the scaling of equations 1–4 covers).
pub const BODY_HEIGHT_RANGE_M: (f64, f64) = (1.4, 2.1);
/// Valid body mass [kg]: the scaling keeps the body-mass index between about 12 and 60.
pub const BODY_MASS_RANGE_KG: (f64, f64) = (30.0, 250.0);

impl SeatedHumanParameters {
    /// Reject what the model cannot represent, naming the parameter.
    pub fn validate(&self) -> Result<(), PhysicsError> {
        let invalid = |variable: &str, message: String| PhysicsError::InvalidValue { variable: variable.to_string(), message };
        let (h_min, h_max) = BODY_HEIGHT_RANGE_M;
        if !self.body_height_m.is_finite() || self.body_height_m < h_min || self.body_height_m > h_max {
            return Err(invalid("body_height", format!("{} m is outside {h_min}–{h_max} m", self.body_height_m)));
        }
        let (m_min, m_max) = BODY_MASS_RANGE_KG;
        if !self.body_mass_kg.is_finite() || self.body_mass_kg < m_min || self.body_mass_kg > m_max {
            return Err(invalid("body_mass", format!("{} kg is outside {m_min}–{m_max} kg", self.body_mass_kg)));
        }
        let bmi = self.body_mass_kg / (self.body_height_m * self.body_height_m);
        if !(12.0..=60.0).contains(&bmi) {
            return Err(invalid(
                "body_mass",
                format!("{} kg at {} m is a body-mass index of {bmi:.1}, outside 12–60", self.body_mass_kg, self.body_height_m),
            ));
        }
        for (name, k) in self.stiffness.entries() {
            if !k.is_finite() || k <= 0.0 || k > 1.0e9 {
                return Err(invalid(name, format!("stiffness {k} must be finite, positive and at most 1e9")));
            }
        }
        for (i, z) in self.damping.table3.iter().chain(std::iter::once(&self.damping.higher_modes)).enumerate() {
            if !z.is_finite() || *z < 0.0 || *z > 2.0 {
                let name = if i < 8 { format!("damping_ratio_mode{}", i + 1) } else { "damping_ratio_higher_modes".to_string() };
                return Err(invalid(&name, format!("damping ratio {z} must be within 0–2")));
            }
        }
        for (name, v, max) in [
            ("disc_damping", self.extensions.disc_damping_ns_per_m, 1.0e6),
            ("support_contact_stiffness", self.extensions.support_contact_n_per_m, 1.0e8),
            ("cushion_stiffness", self.extensions.cushion_stiffness_n_per_m, 1.0e9),
            ("cushion_damping", self.extensions.cushion_damping_ns_per_m, 1.0e7),
        ] {
            if !v.is_finite() || v < 0.0 || v > max {
                return Err(invalid(name, format!("{v} must be finite, non-negative and at most {max:e}")));
            }
        }
        let beta = self.extensions.pelvis_tissue_softening_per_m;
        if !beta.is_finite() || beta.abs() > MAX_PELVIS_TISSUE_SOFTENING_PER_M {
            return Err(invalid("pelvis_tissue_softening", format!("{beta} 1/m must be finite and within ±{MAX_PELVIS_TISSUE_SOFTENING_PER_M:e} 1/m")));
        }
        if self.extensions.cushion_stiffness_n_per_m > 0.0 && !(self.extensions.cushion_damping_ns_per_m > 0.0) {
            return Err(invalid("cushion_damping", "a seat cushion (cushion_stiffness > 0) needs a positive damping".into()));
        }
        let m_c = self.extensions.cushion_mass_kg;
        if !(m_c.is_finite() && (0.0..=MAX_CUSHION_MASS_KG).contains(&m_c)) {
            return Err(invalid("cushion_mass", format!("{m_c} kg must be finite and within 0–{MAX_CUSHION_MASS_KG} kg")));
        }
        if m_c > 0.0 && !(self.extensions.cushion_stiffness_n_per_m > 0.0) {
            return Err(invalid("cushion_mass", "a cushion top mass needs the cushion it rides on (cushion_stiffness > 0)".into()));
        }
        let l = &self.static_loads;
        for (name, v) in [
            ("static_force_standard", l.force_standard_n),
            ("static_moment_standard", l.moment_standard_nm),
            ("static_force_bent_forward", l.force_bent_forward_n),
            ("static_moment_bent_forward", l.moment_bent_forward_nm),
            ("static_force_relaxed", l.force_relaxed_n),
            ("static_moment_relaxed", l.moment_relaxed_nm),
        ] {
            if !v.is_finite() || v.abs() > 1.0e5 {
                return Err(invalid(name, format!("{v} must be finite and of magnitude at most 1e5")));
            }
        }
        Ok(())
    }
}
