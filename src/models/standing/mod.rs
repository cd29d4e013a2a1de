//! StandingHuman: the vertical lumped chain of Barbu (MediTech 2007) for a standing subject.
//!
//! Six masses move vertically: head `m1`, internal viscera `m2`, thorax `m3`, scapular
//! girdle `m4`, superior member (forearm and hand) `m5`, pelvis with the legs `m6`. The
//! springs and dampers are those of the printed equations of motion (Barbu, section 2.2):
//!
//! ```text
//! m1 ÿ1 + c1 (ẏ1 − ẏ3) + k1 (y1 − y3) = 0                                   head – thorax
//! m2 ÿ2 + c2 (ẏ2 − ẏ3) + 2 k2 (y2 − y3) = 0                                 viscera – thorax (two springs k2)
//! m3 ÿ3 + c1 (ẏ3 − ẏ1) + c2 (ẏ3 − ẏ2) + c3 (ẏ3 − ẏ4) + c5 (ẏ3 − ẏ6)
//!       + k1 (y3 − y1) + 2 k2 (y3 − y2) + k3 (y3 − y4) + k5 (y3 − y6) = 0
//! m4 ÿ4 + c3 (ẏ4 − ẏ3) + c4 (ẏ4 − ẏ5) + k3 (y4 − y3) + k4 (y4 − y5) = 0    scapular girdle
//! m5 ÿ5 + c4 (ẏ5 − ẏ4) + k4 (y5 − y4) = 0                                   hand
//! m6 ÿ6 + c5 (ẏ6 − ẏ3) + c6 ẏ6 + k5 (y6 − y3) + k6 y6 = −F_p               pelvis – ground
//! ```
//!
//! The paper calls the model "seven DOFs" (abstract) and "nine degrees of freedom"
//! (section 2.1) and plots mode vectors of eight entries, but prints six equations in six
//! displacements; this model is those six equations. Its excitation is the ground under
//! the pelvis spring `k6`/damper `c6` moving with a prescribed (floor) acceleration: with
//! the floor at rest the equations are exactly the printed ones, and a floor motion `u`
//! enters the pelvis equation as the force `k6 u + c6 u̇` (the printed `F_p`, up to sign).
//!
//! The paper prints no masses, stiffnesses or dampings, so its figures (natural
//! frequencies 1.16 … 7.57 rad/s, head displacement ±80 mm for F0 = 30 N) cannot be
//! reproduced; the values here are literature values for a standing 75 kg adult, each
//! documented on [`StandingHumanParameters`]. What is verified is the structure (matrices
//! = printed equations, eigen-solution, the printed decoupled "modal" reduction, sine
//! response), see `tests/standing_model.rs` and `docs/models/standing.md`.


use crate::mechanics::multibody::{Anchor, Assembly, Body, BushingGeometry, Damper, Joint, Spring};
use crate::mechanics::MechanicsError;
use crate::numerics::modal::ModalError;
use nalgebra::Vector2;
use std::f64::consts::PI;

/// Why the standing chain cannot be built or analysed.
#[derive(Debug, Clone)]
pub enum StandingError {
    /// A mass `m<segment>` [kg] or stiffness `k<element>` [N/m] is not a positive finite number.
    NotPositive { parameter: String, value: f64, unit: &'static str },
    /// A damping `c<element>` [N·s/m] is negative or not finite.
    Negative { parameter: String, value: f64, unit: &'static str },
    /// The assembly cannot be reduced or driven (the mechanics' error).
    Mechanics(MechanicsError),
    /// The undamped modes cannot be computed (the numerics' error).
    Modes(ModalError),
    /// The reduced stiffness has no inverse (no quasi-static floor response).
    SingularStiffness,
    /// K − ω²M + jωC has no inverse at a frequency of the apparent mass.
    SingularDynamicStiffness,
}

impl std::fmt::Display for StandingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StandingError::NotPositive { parameter, value, unit } => write!(f, "{parameter} = {value} {unit} must be positive"),
            StandingError::Negative { parameter, value, unit } => write!(f, "{parameter} = {value} {unit} must not be negative"),
            StandingError::Mechanics(e) => e.fmt(f),
            StandingError::Modes(e) => e.fmt(f),
            StandingError::SingularStiffness => f.write_str("singular stiffness"),
            StandingError::SingularDynamicStiffness => f.write_str("singular dynamic stiffness"),
        }
    }
}

impl std::error::Error for StandingError {}

impl From<MechanicsError> for StandingError {
    fn from(error: MechanicsError) -> Self {
        StandingError::Mechanics(error)
    }
}

/// Segment names, in the order of the paper's indices 1 … 6.
pub const SEGMENTS: [&str; 6] = ["head", "viscera", "thorax", "scapular_girdle", "hand", "pelvis"];
pub const HEAD: usize = 0;
pub const VISCERA: usize = 1;
pub const THORAX: usize = 2;
pub const SCAPULAR_GIRDLE: usize = 3;
pub const HAND: usize = 4;
pub const PELVIS: usize = 5;

/// Body mass of the reference standing subject [kg] (the 50th-percentile adult the
/// segment fractions below are applied to).
pub const REFERENCE_BODY_MASS_KG: f64 = 75.0;

/// Segment mass fractions of the body mass, Winter, *Biomechanics and Motor Control of
/// Human Movement*, 4th ed. (2009), Table 4.1 (Dempster's data): head and neck 0.081;
/// abdomen 0.139 (the viscera); thorax 0.216; two upper arms 2 × 0.028 (scapular girdle);
/// two forearms and hands 2 × (0.016 + 0.006) (superior member); pelvis 0.142 plus two
/// legs 2 × (0.100 + 0.0465 + 0.0145) (the pelvis mass carries the legs standing on the
/// ground spring k6). They sum to 1.
pub const MASS_FRACTIONS: [f64; 6] = [0.081, 0.139, 0.216, 0.056, 0.044, 0.464];

/// Reference heights of the segment centres of gravity above the floor [m] for a 1.75 m
/// subject (Winter 2009, Table 4.1 segment lengths and centre-of-mass positions, rounded).
/// The chain moves vertically only, so these place the bodies but do not enter M, K, C.
pub const COG_HEIGHTS_M: [f64; 6] = [1.63, 1.05, 1.30, 1.38, 0.95, 0.70];

/// Uncoupled resonance frequencies of the subsystems [Hz] the stiffnesses are set from,
/// mid-points of the ranges of Rasmussen, "Human body vibration exposure and its
/// measurement", J. Acoust. Soc. Am. 73 (6), 1983, Fig. 1 (the mechanical analogue of the
/// standing body): head axial 20–30 Hz, abdominal mass 4–8 Hz, shoulder girdle 4–5 Hz,
/// lower arm 16–30 Hz, spinal column axial 10–12 Hz.
pub const HEAD_AXIAL_HZ: f64 = 25.0;
pub const ABDOMINAL_MASS_HZ: f64 = 6.0;
pub const SHOULDER_GIRDLE_HZ: f64 = 4.5;
pub const LOWER_ARM_HZ: f64 = 23.0;
pub const SPINAL_COLUMN_AXIAL_HZ: f64 = 11.0;

/// Principal resonance of the apparent mass of standing subjects [Hz]: about 5.5 Hz in
/// normal upright posture, Matsumoto & Griffin, "Dynamic response of the standing human
/// body exposed to vertical vibration", J. Sound Vib. 212 (1), 1998 (Barbu's ref. [5]).
/// The leg (ground) stiffness k6 is set from it like the other springs: the whole body
/// mass alone on k6 resonates at this frequency. (Coupled to the local subsystems, the
/// model's apparent-mass peak falls lower; measured in `docs/models/standing.md`.)
pub const STANDING_PRINCIPAL_RESONANCE_HZ: f64 = 5.5;

/// Damping ratio of the whole-body mode on the legs: 0.475, the single-degree-of-freedom
/// fit of the normalised vertical apparent mass of 60 subjects, Fairley & Griffin, "The
/// apparent mass of the seated human body: vertical vibration", J. Biomech. 22, 1989.
pub const WHOLE_BODY_DAMPING_RATIO: f64 = 0.475;
/// Damping ratio of the local subsystems (head, viscera, arms, spine): a modelling choice
/// (no source gives them per segment), lower than the whole-body ratio.
pub const LOCAL_DAMPING_RATIO: f64 = 0.3;

/// Parameters of the printed equations: masses m1 … m6, stiffnesses k1 … k6 (k2 is one of
/// the two equal viscera springs, the equations carry 2 k2) and dampings c1 … c6.
#[derive(Debug, Clone, PartialEq)]
pub struct StandingHumanParameters {
    pub masses_kg: [f64; 6],
    pub stiffnesses_n_per_m: [f64; 6],
    pub dampings_n_s_per_m: [f64; 6],
}

fn oscillator_stiffness(mass_kg: f64, frequency_hz: f64) -> f64 {
    mass_kg * (2.0 * PI * frequency_hz).powi(2)
}

fn oscillator_damping(mass_kg: f64, stiffness_n_per_m: f64, ratio: f64) -> f64 {
    2.0 * ratio * (stiffness_n_per_m * mass_kg).sqrt()
}

impl StandingHumanParameters {
    /// The literature subject scaled to `body_mass_kg`: masses by [`MASS_FRACTIONS`];
    /// k1 … k6 from the subsystem frequencies (the mass each spring carries, alone on it);
    /// dampings from the damping ratios on the same carried masses.
    pub fn for_body_mass(body_mass_kg: f64) -> StandingHumanParameters {
        let m: [f64; 6] = MASS_FRACTIONS.map(|f| f * body_mass_kg);
        let above_pelvis = m[HEAD] + m[VISCERA] + m[THORAX] + m[SCAPULAR_GIRDLE] + m[HAND];
        let arm = m[SCAPULAR_GIRDLE] + m[HAND];
        // (carried mass, frequency) per spring; the viscera frequency is that of 2 k2.
        let k1 = oscillator_stiffness(m[HEAD], HEAD_AXIAL_HZ);
        let k2 = 0.5 * oscillator_stiffness(m[VISCERA], ABDOMINAL_MASS_HZ);
        let k3 = oscillator_stiffness(arm, SHOULDER_GIRDLE_HZ);
        let k4 = oscillator_stiffness(m[HAND], LOWER_ARM_HZ);
        let k5 = oscillator_stiffness(above_pelvis, SPINAL_COLUMN_AXIAL_HZ);
        let k6 = oscillator_stiffness(body_mass_kg, STANDING_PRINCIPAL_RESONANCE_HZ);
        let c1 = oscillator_damping(m[HEAD], k1, LOCAL_DAMPING_RATIO);
        let c2 = oscillator_damping(m[VISCERA], 2.0 * k2, LOCAL_DAMPING_RATIO);
        let c3 = oscillator_damping(arm, k3, LOCAL_DAMPING_RATIO);
        let c4 = oscillator_damping(m[HAND], k4, LOCAL_DAMPING_RATIO);
        let c5 = oscillator_damping(above_pelvis, k5, LOCAL_DAMPING_RATIO);
        let c6 = oscillator_damping(body_mass_kg, k6, WHOLE_BODY_DAMPING_RATIO);
        StandingHumanParameters { masses_kg: m, stiffnesses_n_per_m: [k1, k2, k3, k4, k5, k6], dampings_n_s_per_m: [c1, c2, c3, c4, c5, c6] }
    }

    pub fn total_mass_kg(&self) -> f64 {
        self.masses_kg.iter().sum()
    }

    /// Check that masses are positive and stiffnesses/dampings finite and non-negative
    /// (k6 > 0, or the chain floats).
    pub fn validate(&self) -> Result<(), StandingError> {
        for (i, &m) in self.masses_kg.iter().enumerate() {
            if !(m.is_finite() && m > 0.0) {
                return Err(StandingError::NotPositive { parameter: format!("m{}", i + 1), value: m, unit: "kg" });
            }
        }
        for (i, (&k, &c)) in self.stiffnesses_n_per_m.iter().zip(&self.dampings_n_s_per_m).enumerate() {
            if !(k.is_finite() && k > 0.0) {
                return Err(StandingError::NotPositive { parameter: format!("k{}", i + 1), value: k, unit: "N/m" });
            }
            if !(c.is_finite() && c >= 0.0) {
                return Err(StandingError::Negative { parameter: format!("c{}", i + 1), value: c, unit: "N·s/m" });
            }
        }
        Ok(())
    }

    /// The reduced rigidities of the paper's decoupled solution (Barbu, section 3.2):
    /// k_r1 = k1, k_r2 = 2 k2, k_r3 = k1 + 2 k2 + k3 + k5, k_r4 = k3 + k4, k_r5 = k4,
    /// k_r6 = k5 + k6, with the reduced masses equal to the segment masses.
    pub fn reduced_rigidities_n_per_m(&self) -> [f64; 6] {
        let k = &self.stiffnesses_n_per_m;
        [k[0], 2.0 * k[1], k[0] + 2.0 * k[1] + k[2] + k[4], k[2] + k[3], k[3], k[4] + k[5]]
    }

    /// Natural angular frequencies p_r = √(k_r / m_r) of the decoupled solution [rad/s].
    pub fn reduced_angular_frequencies_rad_s(&self) -> [f64; 6] {
        let kr = self.reduced_rigidities_n_per_m();
        std::array::from_fn(|i| (kr[i] / self.masses_kg[i]).sqrt())
    }

    /// The paper's decoupled steady response y_r(ω, t) = F0 / (k_r − ω² m_r) · sin ωt: its
    /// amplitude [m] for mode `r` (0-based) and force amplitude `force_n` at `omega_rad_s`.
    pub fn reduced_response_amplitude_m(&self, r: usize, force_n: f64, omega_rad_s: f64) -> f64 {
        force_n / (self.reduced_rigidities_n_per_m()[r] - omega_rad_s * omega_rad_s * self.masses_kg[r])
    }
}

impl Default for StandingHumanParameters {
    fn default() -> Self {
        StandingHumanParameters::for_body_mass(REFERENCE_BODY_MASS_KG)
    }
}

fn vertical_spring(name: &str, a: Anchor, pa: Vector2<f64>, b: Anchor, pb: Vector2<f64>, k: f64) -> Spring {
    Spring { geometry: BushingGeometry::vertical(name, a, pa, b, pb), axial_n_per_m: k, perpendicular_n_per_m: 0.0, torsional_nm_per_rad: 0.0 }
}

fn vertical_damper(name: &str, a: Anchor, pa: Vector2<f64>, b: Anchor, pb: Vector2<f64>, c: f64) -> Damper {
    Damper { geometry: BushingGeometry::vertical(name, a, pa, b, pb), axial_n_s_per_m: c, perpendicular_n_s_per_m: 0.0, torsional_nm_s_per_rad: 0.0 }
}

/// The chain on the multibody assembly: six point masses kept vertical by sliders on the
/// floor, one spring and damper per term of the printed equations (two springs k2).
/// Body `i` is segment `i` of [`SEGMENTS`]; the ground of k6/c6 is [`Anchor::Floor`].
pub fn assembly(p: &StandingHumanParameters) -> Assembly {
    let mut a = Assembly::default();
    let at = |i: usize| Vector2::new(0.0, COG_HEIGHTS_M[i]);
    for (i, name) in SEGMENTS.iter().enumerate() {
        let b = a.add_body(Body { name: (*name).into(), mass_kg: p.masses_kg[i], inertia_kg_m2: None, cog_m: at(i) });
        a.joints.push(Joint { name: format!("{name} slider"), a: Anchor::Floor, b: Anchor::Body(b), point_m: at(i), locked_directions: vec![Vector2::new(1.0, 0.0)], lock_rotation: false });
    }
    let k = &p.stiffnesses_n_per_m;
    let c = &p.dampings_n_s_per_m;
    let body = Anchor::Body;
    // (name, lower segment or floor, upper segment, stiffness, damping index or none)
    let links: [(&str, Anchor, Vector2<f64>, usize, f64, Option<f64>); 7] = [
        ("k1 head-thorax", body(THORAX), at(THORAX), HEAD, k[0], Some(c[0])),
        ("k2 viscera-thorax (1)", body(THORAX), at(THORAX), VISCERA, k[1], Some(c[1])),
        ("k2 viscera-thorax (2)", body(THORAX), at(THORAX), VISCERA, k[1], None),
        ("k3 thorax-scapular girdle", body(THORAX), at(THORAX), SCAPULAR_GIRDLE, k[2], Some(c[2])),
        ("k4 scapular girdle-hand", body(SCAPULAR_GIRDLE), at(SCAPULAR_GIRDLE), HAND, k[3], Some(c[3])),
        ("k5 pelvis-thorax", body(PELVIS), at(PELVIS), THORAX, k[4], Some(c[4])),
        ("k6 ground-pelvis", Anchor::Floor, Vector2::zeros(), PELVIS, k[5], Some(c[5])),
    ];
    for (name, lower, point, upper, stiffness, damping) in links {
        a.springs.push(vertical_spring(name, lower, point, body(upper), at(upper), stiffness));
        if let Some(cd) = damping {
            a.dampers.push(vertical_damper(&name.replace('k', "c").replace(" (1)", ""), lower, point, body(upper), at(upper), cd));
        }
    }
    a
}

/// Undamped modes of the chain with their effective modal masses for vertical floor
/// motion: (frequency [Hz], effective mass [kg]) ascending in frequency. The effective
/// masses sum to the total mass (the whole chain follows a quasi-static floor motion).
pub fn modes_with_effective_mass(p: &StandingHumanParameters) -> Result<Vec<(f64, f64)>, StandingError> {
    let r = assembly(p).reduce()?;
    let modes = crate::numerics::modal::undamped_modes(&r.kinematics.mass, &r.stiffness).map_err(StandingError::Modes)?;
    // quasi-static response of the reduced coordinates to a unit floor lift
    let lift = nalgebra::DVector::from_vec(vec![0.0, 0.0, 0.0, 1.0]);
    let influence = r.stiffness.clone().lu().solve(&(-(&r.stiffness_support * lift))).ok_or(StandingError::SingularStiffness)?;
    let m_r = &r.kinematics.mass * influence;
    Ok((0..modes.len()).map(|i| (modes.natural_frequencies_hz[i], modes.shape(i).dot(&m_r).powi(2))).collect())
}

/// Vertical apparent mass F(ω)/a(ω) of the chain on a vibrating floor [kg], complex, at
/// each frequency: the floor reaction over the floor acceleration, from the assembled M, C,
/// K directly in the frequency domain ((K − ω²M + jωC) η = −(K_u + jωC_u) u,
/// F/a = Σ mᵢ zᵢ / u).
pub fn apparent_mass(p: &StandingHumanParameters, frequencies_hz: &[f64]) -> Result<Vec<nalgebra::Complex<f64>>, StandingError> {
    use nalgebra::{Complex, DMatrix, DVector};
    let r = assembly(p).reduce()?;
    let n = r.kinematics.mass.nrows();
    let basis = r.kinematics.basis.map(|v| Complex::new(v, 0.0));
    frequencies_hz
        .iter()
        .map(|f| {
            let w = 2.0 * PI * f;
            let dynamic = DMatrix::from_fn(n, n, |i, j| Complex::new(r.stiffness[(i, j)] - w * w * r.kinematics.mass[(i, j)], w * r.damping[(i, j)]));
            let rhs = DVector::from_fn(n, |i, _| -Complex::new(r.stiffness_support[(i, 3)], w * r.damping_support[(i, 3)]));
            let eta = dynamic.lu().solve(&rhs).ok_or(StandingError::SingularDynamicStiffness)?;
            // full coordinates per unit floor displacement: q = T η + P u
            let q = &basis * eta + r.kinematics.support_map.column(3).map(|v| Complex::new(v, 0.0));
            // Σ mᵢ zᵢ (z is each body's second coordinate)
            Ok(r.kinematics.coordinate_offsets.iter().map(|&o| q[o + 1] * r.kinematics.full_mass[(o + 1, o + 1)]).sum())
        })
        .collect()
}

/// Frequency of the apparent-mass modulus peak [Hz] between 1 and 20 Hz (0.01 Hz grid,
/// refined to 0.0005 Hz around the maximum).
pub fn apparent_mass_peak_hz(p: &StandingHumanParameters) -> Result<f64, StandingError> {
    let argmax = |grid: &[f64]| -> Result<f64, StandingError> {
        let m = apparent_mass(p, grid)?;
        let i = (0..grid.len()).max_by(|&a, &b| m[a].norm().total_cmp(&m[b].norm())).unwrap_or(0);
        Ok(grid[i])
    };
    let coarse: Vec<f64> = (0..=1900).map(|i| 1.0 + 0.01 * i as f64).collect();
    let f0 = argmax(&coarse)?;
    let fine: Vec<f64> = (0..=40).map(|i| f0 - 0.01 + 0.0005 * i as f64).collect();
    argmax(&fine)
}

/// The chain as a support-driven model with the floor acceleration as its input.
pub fn support_driven(p: &StandingHumanParameters) -> Result<crate::mechanics::support_driven::SupportDrivenModel, StandingError> {
    p.validate()?;
    // input: floor z acceleration (support coordinate 3)
    let input_map = nalgebra::DMatrix::from_fn(4, 1, |i, _| if i == 3 { 1.0 } else { 0.0 });
    Ok(crate::mechanics::support_driven::SupportDrivenModel::new(assembly(p), input_map)?)
}

/// Output names of [`state_space`], in order: floor force, six accelerations, six relative
/// displacements.
pub fn output_names() -> Vec<String> {
    std::iter::once("floor_Fz".to_string())
        .chain(SEGMENTS.iter().map(|s| format!("{s}_az")))
        .chain(SEGMENTS.iter().map(|s| format!("{s}_dz")))
        .collect()
}

/// The state-space model: input `floor_az`; outputs of [`output_names`] — the force from the
/// floor on the subject (z up, weight included), each segment's absolute vertical
/// acceleration (gravity excluded) and its vertical displacement relative to the floor about
/// the static position (the y_i of the printed equations when the floor is at rest).
pub fn state_space(p: &StandingHumanParameters) -> Result<crate::numerics::state_space::StateSpace, StandingError> {
    use crate::numerics::state_space::Signal;
    let model = support_driven(p)?;
    let mut outputs = vec![(Signal::new("floor_Fz", "N", "force from the floor on the subject, z up"), model.support_force_rows(Anchor::Floor).row(1))];
    for (i, s) in SEGMENTS.iter().enumerate() {
        let at = Vector2::new(0.0, COG_HEIGHTS_M[i]);
        outputs.push((Signal::new(format!("{s}_az"), "m/s2", "absolute vertical acceleration"), model.point_acceleration_rows(i, &at).row(1)));
    }
    for (i, s) in SEGMENTS.iter().enumerate() {
        let at = Vector2::new(0.0, COG_HEIGHTS_M[i]);
        outputs.push((Signal::new(format!("{s}_dz"), "m", "vertical displacement relative to the floor"), model.point_relative_displacement_rows(i, &at).row(1)));
    }
    Ok(model.state_space(vec![Signal::new("floor_az", "m/s2", "floor acceleration, z up")], outputs)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_parameter_keeps_its_message() {
        let mut p = StandingHumanParameters::default();
        p.masses_kg[2] = 0.0;
        assert_eq!(p.validate().unwrap_err().to_string(), "m3 = 0 kg must be positive");
        let mut p = StandingHumanParameters::default();
        p.dampings_n_s_per_m[0] = -2.0;
        assert_eq!(p.validate().unwrap_err().to_string(), "c1 = -2 N·s/m must not be negative");
    }
}
