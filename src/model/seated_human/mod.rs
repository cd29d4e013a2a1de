//! The seated-human model of seed 000 (2-D dynamic FE model of sitting man): 14 rigid
//! bodies, L3–L5 lumbar spine, viscera chain, linear springs (Table 2), modal damping
//! (Table 3), body height/mass scaling (equations 1–4) and three postures (Tables 1, 4).

pub mod assembly;
pub mod fmu;
pub mod geometry;
pub mod linear;
pub mod parameters;
pub mod verification;

pub use parameters::{Extensions, ModalDampingRatios, Posture, SeatedHumanParameters, Stiffnesses, StaticLoads};

use crate::numerics::state_space::StateSpace;
use nalgebra::DMatrix;

/// Names of the model's inputs, in the order of the state-space input vector
/// (absolute accelerations of seat pan and floor, m/s², x forward, z up).
pub const INPUTS: [&str; 4] = ["seat_ax", "seat_az", "floor_ax", "floor_az"];

/// Names of the model's outputs, in the order of the state-space output vector.
/// Disc forces: compression positive, anterior shear of the upper vertebra positive [N];
/// support forces: force from the support on the body, z up [N]; accelerations absolute [m/s²].
pub const OUTPUTS: [&str; 14] = [
    "L3L4_Fc", "L3L4_Fs", "L4L5_Fc", "L4L5_Fs", "L5S1_Fc", "L5S1_Fs", "seat_Fx", "seat_Fz",
    "feet_Fx", "feet_Fz", "head_ax", "head_az", "pelvis_az", "torso_az",
];

/// One undamped natural mode with its assigned modal damping ratio.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Mode {
    /// 1-based, by ascending frequency.
    pub index: usize,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// Where the kinetic energy sits, e.g. "spinal bending (torso 62 %, head 21 %)".
    pub description: String,
    /// Share of the modal kinetic energy per body (name, fraction), largest first.
    pub kinetic_energy_shares: Vec<(String, f64)>,
}

/// The assembled, linearised model of one subject in one posture.
#[derive(Debug, Clone)]
pub struct SeatedHuman {
    pub parameters: SeatedHumanParameters,
    /// Total body mass [kg] after scaling (equals the requested body mass).
    pub total_mass_kg: f64,
    /// Names of the independent coordinates (reduced, after eliminating rigid joints).
    pub coordinate_names: Vec<String>,
    /// Reduced mass, stiffness and modal damping matrices (SI).
    pub mass: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    /// Undamped modes, ascending.
    pub modes: Vec<Mode>,
    /// State-space model from [`INPUTS`] to [`OUTPUTS`]; its output offset is the static
    /// part (gravity, muscle force F, pelvis moment M).
    pub state_space: StateSpace,
    /// Static pitches, the Table 3 match and the reference geometry.
    pub diagnostics: linear::Diagnostics,
}

impl SeatedHuman {
    /// Assemble the model. Rejects absurd parameters with a message naming the parameter.
    pub fn new(parameters: &SeatedHumanParameters) -> Result<Self, crate::cosim::ModelError> {
        Self::with_geometry(parameters, &geometry::ReconstructedGeometry::default())
    }

    /// Assemble with a non-default reconstructed geometry (sensitivity studies).
    pub fn with_geometry(
        parameters: &SeatedHumanParameters,
        geometry: &geometry::ReconstructedGeometry,
    ) -> Result<Self, crate::cosim::ModelError> {
        parameters.validate()?;
        linear::build(parameters, geometry)
    }

    /// Static value of an output (before any vibration), by name of [`OUTPUTS`].
    pub fn static_output(&self, name: &str) -> Option<f64> {
        let i = OUTPUTS.iter().position(|n| *n == name)?;
        Some(self.state_space.output_offset[i])
    }
}
