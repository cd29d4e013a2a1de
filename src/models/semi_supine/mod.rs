//! The semi-supine human model of Govindan et al.: a linear 15-DOF sagittal model of five rigid
//! segments (head-neck, torso-arms, pelvis, thighs, legs) on bushing joints, resting on a
//! rigid support through translational tissue springs and dampers (Fig. 1, equations 7–14).
//!
//! The support surface is driven by its absolute accelerations (fore-aft x and vertical z);
//! outputs are the support reaction forces (their ratio to the acceleration is the apparent
//! mass, equations 16 and 19), the tissue force under each segment and the absolute
//! accelerations of the segments' centres of gravity (transmissibilities, equations 17–18).

pub mod assembly;
pub mod parameters;
pub mod sensitivity;

pub use parameters::{Geometry, GeometryReading, LeverArmUnit, ParameterId, ParameterKind, SemiSupineParameters};

use crate::analysis::frf::{self, FrfSpec, Peak};
use crate::models::PhysicsError;
use crate::mechanics::multibody::Anchor;
use crate::mechanics::support_driven::{OutputRows, SupportDrivenModel};
use crate::numerics::modal;
use crate::numerics::state_space::{Signal, StateSpace};
use nalgebra::{DMatrix, DVector};
use parameters::{SEGMENTS, SEGMENT_NAMES};

/// Inputs, in the order of the state-space input vector: absolute accelerations of the
/// support surface [m/s²], x along the body towards the head, z up.
pub const INPUTS: [&str; 2] = ["support_ax", "support_az"];

/// Outputs, in the order of the state-space output vector: force from the support on the
/// body (x, z; static weight included) [N]; vertical force from the support on each segment
/// through its tissue [N]; absolute accelerations of the segments' centres of gravity
/// (gravity not included) [m/s²].
pub const OUTPUTS: [&str; 17] = [
    "support_Fx",
    "support_Fz",
    "head_contact_Fz",
    "torso_contact_Fz",
    "pelvis_contact_Fz",
    "thighs_contact_Fz",
    "legs_contact_Fz",
    "head_ax",
    "head_az",
    "torso_ax",
    "torso_az",
    "pelvis_ax",
    "pelvis_az",
    "thighs_ax",
    "thighs_az",
    "legs_ax",
    "legs_az",
];

/// Frequency range of the paper's analysis (section 3: 0.1–20 Hz).
pub const ANALYSIS_RANGE_HZ: (f64, f64) = (0.1, 20.0);

/// One undamped mode with its effective modal masses (equations 30–32).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Mode {
    /// 1-based, ascending in frequency.
    pub index: usize,
    pub frequency_hz: f64,
    /// Effective modal mass for a rigid fore-aft / vertical translation of the support [kg]
    /// (equation 31 with {D} the quasi-static influence of that translation).
    pub effective_mass_x_kg: f64,
    pub effective_mass_z_kg: f64,
    /// Equation 31 with {D} the unit vector of each coordinate (Fig. 8: H, V, R per
    /// segment), in the order of [`assembly::coordinate_names`] [kg or kg·m²].
    pub effective_mass_per_coordinate: Vec<f64>,
    /// E.g. "vertical: torso" — the direction and segment of the largest per-coordinate
    /// effective mass.
    pub description: String,
}

/// The assembled linear model.
#[derive(Debug, Clone)]
pub struct SemiSupineHuman {
    pub parameters: SemiSupineParameters,
    /// The support-driven model (assembly, reduced matrices, static equilibrium).
    pub model: SupportDrivenModel,
    pub layout: assembly::Layout,
    /// Undamped modes, ascending.
    pub modes: Vec<Mode>,
    /// From [`INPUTS`] to [`OUTPUTS`]; output offsets hold the static forces.
    pub state_space: StateSpace,
}

fn signal(name: &str) -> Signal {
    let (unit, description) = if name.ends_with("_Fx") || name.ends_with("_Fz") {
        ("N", "force from the support on the body, static part included")
    } else {
        ("m/s2", "absolute acceleration of the centre of gravity")
    };
    Signal::new(name, unit, description)
}

impl SemiSupineHuman {
    /// Assemble the model; rejects invalid parameters naming the parameter.
    pub fn new(parameters: &SemiSupineParameters) -> Result<Self, PhysicsError> {
        parameters.validate()?;
        let (assembly, layout) = assembly::build(parameters);
        // support_ax, support_az drive the seat anchor's x and z.
        let input_map = DMatrix::from_column_slice(4, 2, &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
        let model = SupportDrivenModel::new(assembly, input_map)?;

        let support = model.support_force_rows(Anchor::Seat);
        let mut outputs: Vec<(Signal, OutputRows)> = vec![(signal("support_Fx"), support.row(0)), (signal("support_Fz"), support.row(1))];
        for (i, &c) in layout.contacts.iter().enumerate() {
            // axial = vertical; tension positive, so the force on the segment is its negative
            let spring = model.spring_force_rows(c).row(0);
            let damper = model.damper_force_rows(c).row(0);
            let rows = OutputRows {
                state: -(spring.state + damper.state),
                input: -(spring.input + damper.input),
                static_value: -(spring.static_value + damper.static_value),
            };
            outputs.push((signal(OUTPUTS[2 + i]), rows));
        }
        for (i, &b) in layout.segments.iter().enumerate() {
            let rows = model.point_acceleration_rows(b, &parameters.geometry.cog_m[i]);
            outputs.push((signal(OUTPUTS[7 + 2 * i]), rows.row(0)));
            outputs.push((signal(OUTPUTS[8 + 2 * i]), rows.row(1)));
        }
        let inputs = vec![
            Signal::new(INPUTS[0], "m/s2", "absolute fore-aft acceleration of the support surface"),
            Signal::new(INPUTS[1], "m/s2", "absolute vertical acceleration of the support surface"),
        ];
        let state_space = model.state_space(inputs, outputs)?;
        let modes = modes_of(&model).map_err(|e| PhysicsError::Failed(e.to_string()))?;
        Ok(SemiSupineHuman { parameters: parameters.clone(), model, layout, modes, state_space })
    }

    /// Mass matrix M of equation (14) in the coordinates q = (x1, z1, θ1, …, x5, z5, θ5).
    pub fn mass(&self) -> &DMatrix<f64> {
        &self.model.reduced.kinematics.mass
    }

    /// Stiffness matrix K of equation (14).
    pub fn stiffness(&self) -> &DMatrix<f64> {
        &self.model.reduced.stiffness
    }

    /// Damping matrix C of equation (14).
    pub fn damping(&self) -> &DMatrix<f64> {
        &self.model.damping
    }

    /// Total body mass [kg].
    pub fn total_mass_kg(&self) -> f64 {
        self.model.total_mass_kg()
    }

    /// Static value of an output, by name of [`OUTPUTS`].
    pub fn static_output(&self, name: &str) -> Option<f64> {
        let i = OUTPUTS.iter().position(|n| *n == name)?;
        Some(self.state_space.output_offset[i])
    }

    /// Undamped natural frequencies within the paper's 0.1–20 Hz range.
    pub fn modes_in_analysis_range(&self) -> impl Iterator<Item = &Mode> {
        self.modes.iter().filter(|m| m.frequency_hz >= ANALYSIS_RANGE_HZ.0 && m.frequency_hz <= ANALYSIS_RANGE_HZ.1)
    }

    /// Vertical apparent mass M_V = F_V / a₀ (equation 16) [kg].
    pub fn vertical_apparent_mass_spec() -> FrfSpec {
        FrfSpec::new("vertical_apparent_mass", "kg", "support_Fz / support_az", &["support_Fz"], "support_az")
    }

    /// Cross-axis apparent mass M_cV = F_H / a₀ (equation 19) [kg].
    pub fn cross_axis_apparent_mass_spec() -> FrfSpec {
        FrfSpec::new("cross_axis_apparent_mass", "kg", "support_Fx / support_az", &["support_Fx"], "support_az")
    }

    /// Peak of the vertical apparent-mass modulus within 0.5–20 Hz [Hz, kg].
    pub fn vertical_apparent_mass_peak(&self) -> Result<Peak, PhysicsError> {
        frf::find_peak(&self.state_space, &Self::vertical_apparent_mass_spec(), 0.5, ANALYSIS_RANGE_HZ.1, 120)
            .map_err(|e| PhysicsError::Failed(e.to_string()))
    }
}

/// Modes and effective modal masses of the model (equations 30–32).
fn modes_of(model: &SupportDrivenModel) -> Result<Vec<Mode>, modal::ModalError> {
    let mass = &model.reduced.kinematics.mass;
    let modes = modal::undamped_modes(mass, &model.reduced.stiffness)?;
    // rigid support translation x (column 0) and z (column 1) of the seat anchor
    let influence_x = model.influence.column(0).into_owned();
    let influence_z = model.influence.column(1).into_owned();
    let mut out = Vec::with_capacity(modes.len());
    for i in 0..modes.len() {
        let phi = modes.shape(i);
        let generalised = phi.dot(&(mass * &phi)); // 1 for mass-normalised shapes
        let effective = |d: &DVector<f64>| phi.dot(&(mass * d)).powi(2) / generalised;
        let per_coordinate: Vec<f64> = (0..phi.len()).map(|j| (phi[j] * mass[(j, j)]).powi(2) / generalised).collect();
        // Description: the coordinate with the largest effective mass among the translations,
        // unless the pitch coordinates hold most of the kinetic energy (energy ∝ M_jj φ_j²).
        let energy = |j: usize| mass[(j, j)] * phi[j] * phi[j];
        let pitch_energy: f64 = (0..phi.len()).filter(|j| j % 3 == 2).map(energy).sum();
        let j_max = if pitch_energy > 0.5 * generalised {
            (0..phi.len()).filter(|j| j % 3 == 2).max_by(|&a, &b| energy(a).total_cmp(&energy(b))).unwrap_or(2)
        } else {
            (0..phi.len()).filter(|j| j % 3 != 2).max_by(|&a, &b| per_coordinate[a].total_cmp(&per_coordinate[b])).unwrap_or(0)
        };
        let direction = ["horizontal", "vertical", "pitch"][j_max % 3];
        out.push(Mode {
            index: i + 1,
            frequency_hz: modes.natural_frequencies_hz[i],
            effective_mass_x_kg: effective(&influence_x),
            effective_mass_z_kg: effective(&influence_z),
            effective_mass_per_coordinate: per_coordinate,
            description: format!("{direction}: {}", SEGMENT_NAMES[(j_max / 3).min(SEGMENTS - 1)]),
        });
    }
    Ok(out)
}
