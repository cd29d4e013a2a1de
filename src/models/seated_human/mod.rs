//! The seated-human model of Pankoke et al. (2-D dynamic FE model of sitting man): 14 rigid
//! bodies, L3–L5 lumbar spine, viscera chain, linear springs (Table 2), modal damping
//! (Table 3), body height/mass scaling (equations 1–4) and three postures (Tables 1, 4).

pub mod assembly;
pub mod geometry;
pub mod linear;
pub mod outputs;
pub mod parameters;
pub mod verification;

pub use parameters::{Extensions, ModalDampingRatios, Posture, SeatedHumanParameters, Stiffnesses, StaticLoads};

use crate::mechanics::kinematics::Kinematics;
use crate::models::PhysicsError;
use crate::numerics::feedback::{Feedback, FeedbackSimulator, ScalarFeedback};
use crate::numerics::state_space::StateSpace;
use crate::numerics::second_order_form::SecondOrderModes;
use std::sync::Arc;
use nalgebra::DMatrix;

/// Names of the model's inputs, in the order of the state-space input vector
/// (absolute accelerations of seat pan and floor, m/s², x forward, z up).
pub const INPUTS: [&str; 4] = ["seat_ax", "seat_az", "floor_ax", "floor_az"];

/// Names of the model's outputs, in the order of the state-space output vector (from the
/// one table [`outputs::OUTPUT_TABLE`], which also holds their units).
pub const OUTPUTS: [&str; outputs::OUTPUT_COUNT] = outputs::OUTPUT_NAMES;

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

/// The linear model of one subject in one posture: what its modes, frequency responses,
/// time response and export are computed from (also the command-line tool's model).
#[derive(Debug, Clone)]
pub struct LinearSubject {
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
}

/// The assembled, linearised model of one subject in one posture.
#[derive(Debug, Clone)]
pub struct SeatedHuman {
    /// Parameters, reduced matrices, modes and state space.
    pub linear: LinearSubject,
    /// The undamped modes with their damping ratios when the model is classically damped
    /// (modal damping only, no disc dampers or cushion states): its state matrix is then
    /// block diagonal in them, which makes a retune cheap.
    pub second_order_modes: Option<SecondOrderModes>,
    /// The amplitude-dependent pelvis–seat tissue as a feedback on the state space.
    pub pelvis_tissue: PelvisTissue,
    /// Static pitches, the Table 3 match and the reference geometry.
    pub diagnostics: linear::Diagnostics,
    /// The reduction and element rows the geometry fixes, for [`SeatedHuman::reusing`].
    pub kinematics: Arc<Kinematics>,
}

/// The pelvis–seat tissue law ([`Extensions::pelvis_tissue_softening_per_m`]) as a feedback
/// φ = f(e) on [`LinearSubject::state_space`]: e the dynamic axial elongation of the
/// pelvis–seat spring [m], φ the deviation of its axial tension from k_a·e [N].
#[derive(Debug, Clone)]
pub struct PelvisTissue {
    pub coupling: ScalarFeedback,
    pub axial_stiffness_n_per_m: f64,
    pub softening_per_m: f64,
}

/// Largest sub-step of the time integration of the tissue law [s] (second-order accurate in
/// it: 1 ms keeps the error of the tissue force far below 1 % up to 80 Hz).
pub const PELVIS_TISSUE_SUBSTEP_S: f64 = 1.0e-3;

impl PelvisTissue {
    /// φ(e) = k_a·e·(σ(e) − 1) with σ = 1/(1 + β|e|) (β ≥ 0) or 1 + |β||e| (β < 0).
    pub fn force_deviation_n(axial_stiffness_n_per_m: f64, softening_per_m: f64, elongation_m: f64) -> f64 {
        let b = softening_per_m;
        let e = elongation_m;
        if b >= 0.0 {
            -axial_stiffness_n_per_m * b * e * e.abs() / (1.0 + b * e.abs())
        } else {
            -axial_stiffness_n_per_m * b * e * e.abs()
        }
    }

    /// The feedback for a time integration with sub-steps of at most `max_substep_s`;
    /// `None` for the linear tissue (β = 0), whose response is then exactly the linear one.
    pub fn feedback(&self, max_substep_s: f64) -> Option<Feedback> {
        if self.softening_per_m == 0.0 {
            return None;
        }
        let (k, b) = (self.axial_stiffness_n_per_m, self.softening_per_m);
        Some(Feedback { coupling: self.coupling.clone(), law: Arc::new(move |e| PelvisTissue::force_deviation_n(k, b, e)), max_substep_s })
    }
}

impl SeatedHuman {
    /// Assemble the model. Rejects absurd parameters with a message naming the parameter.
    pub fn new(parameters: &SeatedHumanParameters) -> Result<Self, crate::models::PhysicsError> {
        Self::with_geometry(parameters, &geometry::ReconstructedGeometry::default())
    }

    /// Assemble with a non-default reconstructed geometry (sensitivity studies).
    pub fn with_geometry(
        parameters: &SeatedHumanParameters,
        geometry: &geometry::ReconstructedGeometry,
    ) -> Result<Self, crate::models::PhysicsError> {
        parameters.validate()?;
        linear::build(parameters, geometry, None, linear::ModeDetail::Described)
    }

    /// The model of `parameters` with the default geometry (as [`SeatedHuman::new`]), taking
    /// the kinematics of an earlier model ([`SeatedHuman::kinematics`]) where its bodies,
    /// joints and element geometry are unchanged (a retune of stiffnesses, damping ratios or
    /// static loads): the joints are then not eliminated again.
    pub fn reusing(parameters: &SeatedHumanParameters, kinematics: &Arc<Kinematics>) -> Result<Self, PhysicsError> {
        parameters.validate()?;
        linear::build(parameters, &geometry::ReconstructedGeometry::default(), Some(kinematics), linear::ModeDetail::Described)
    }

    /// [`SeatedHuman::reusing`] (or [`SeatedHuman::new`] without `kinematics`) for a simulator
    /// or a fit that rebuilds the model often: the modes carry no descriptions and no
    /// kinetic-energy shares (empty), everything else is the same, bit for bit.
    pub fn for_simulation(parameters: &SeatedHumanParameters, kinematics: Option<&Arc<Kinematics>>) -> Result<Self, PhysicsError> {
        parameters.validate()?;
        linear::build(parameters, &geometry::ReconstructedGeometry::default(), kinematics, linear::ModeDetail::FrequenciesOnly)
    }

    /// Dynamic response (outputs minus their static values, by index of [`OUTPUTS`]) to a
    /// seat-pan vertical acceleration history sampled at `sample_rate_hz` (first-order hold
    /// between samples; seat x and floor at rest, or the floor with the seat when the feet are
    /// on the seat), from rest, with the pelvis tissue law integrated in sub-steps of at most
    /// `max_substep_s` (exact linear steps when the tissue is linear).
    pub fn vertical_seat_response(&self, seat_az: &[f64], sample_rate_hz: f64, outputs: &[usize], max_substep_s: f64) -> Result<Vec<Vec<f64>>, PhysicsError> {
        if let Some(&o) = outputs.iter().find(|&&o| o >= OUTPUTS.len()) {
            return Err(PhysicsError::Failed(format!("output index {o} is not one of the {} outputs", OUTPUTS.len())));
        }
        let y_static = &self.linear.state_space.output_offset;
        let mut out: Vec<Vec<f64>> = outputs.iter().map(|_| Vec::with_capacity(seat_az.len())).collect();
        self.drive_seat_vertically(seat_az, sample_rate_hz, max_substep_s, |sim, a| {
            // Only the requested rows of y − y₀ = C x + D u + d φ (φ = 0 for a linear tissue).
            for (series, &o) in out.iter_mut().zip(outputs) {
                series.push(sim.output_row(o, &[0.0, a, 0.0, 0.0]) - y_static[o]);
            }
        })?;
        Ok(out)
    }

    /// Dynamic axial deflection e [m] of the pelvis–seat tissue (the quantity its law acts
    /// on) at every sample of the drive of [`SeatedHuman::vertical_seat_response`].
    pub fn pelvis_tissue_deflection_m(&self, seat_az: &[f64], sample_rate_hz: f64, max_substep_s: f64) -> Result<Vec<f64>, PhysicsError> {
        let sensed = &self.pelvis_tissue.coupling.sensed_row;
        let mut deflection = Vec::with_capacity(seat_az.len());
        let mut observer = None;
        self.drive_seat_vertically(seat_az, sample_rate_hz, max_substep_s, |sim, _| {
            let observer = observer.get_or_insert_with(|| sim.observer(sensed));
            deflection.push(sim.observe(observer))
        })?;
        Ok(deflection)
    }

    /// Steps the model from rest through a seat-pan vertical acceleration history (as
    /// [`SeatedHuman::vertical_seat_response`]); `at_sample(simulator, seat_az)` sees the
    /// state at every sample, before the step to the next.
    fn drive_seat_vertically(&self, seat_az: &[f64], sample_rate_hz: f64, max_substep_s: f64, mut at_sample: impl FnMut(&FeedbackSimulator, f64)) -> Result<(), PhysicsError> {
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(PhysicsError::Failed(format!("sample rate {sample_rate_hz} Hz must be positive")));
        }
        let mut sim = FeedbackSimulator::new(self.linear.state_space.clone(), self.pelvis_tissue.feedback(max_substep_s)).map_err(|e| PhysicsError::Failed(e.to_string()))?;
        let h = 1.0 / sample_rate_hz;
        for (i, &a) in seat_az.iter().enumerate() {
            at_sample(&sim, a);
            if let Some(&next) = seat_az.get(i + 1) {
                sim.step(&[0.0, a, 0.0, 0.0], &[0.0, (next - a) * sample_rate_hz, 0.0, 0.0], &[0.0; 4], h).map_err(|e| PhysicsError::Failed(e.to_string()))?;
            }
        }
        Ok(())
    }

    /// Static value of an output (before any vibration).
    pub fn static_value(&self, output: outputs::Output) -> f64 {
        self.linear.state_space.output_offset[output.row()]
    }

    /// Static value of an output (before any vibration), by name of [`OUTPUTS`].
    pub fn static_output(&self, name: &str) -> Option<f64> {
        let i = OUTPUTS.iter().position(|n| *n == name)?;
        Some(self.linear.state_space.output_offset[i])
    }
}

#[cfg(test)]
mod tests {
    use super::outputs::{Output, OUTPUT_COUNT, OUTPUT_TABLE};
    use super::{SeatedHuman, SeatedHumanParameters};

    /// The state space's outputs are the table's, in names and units, with and without the
    /// relative floor and cushion states.
    #[test]
    fn state_space_outputs_are_the_table() {
        for (feet_on_seat, cushion_n_per_m) in [(true, 0.0), (false, 0.0), (false, 8e4)] {
            let mut parameters = SeatedHumanParameters { feet_on_seat, ..Default::default() };
            parameters.extensions.cushion_stiffness_n_per_m = cushion_n_per_m;
            parameters.extensions.cushion_damping_ns_per_m = 900.0;
            let model = SeatedHuman::new(&parameters).unwrap();
            let outputs: Vec<(&str, &str)> = model.linear.state_space.outputs.iter().map(|s| (s.name.as_str(), s.unit.as_str())).collect();
            let table: Vec<(&str, &str)> = OUTPUT_TABLE.iter().map(|o| (o.name, o.unit)).collect();
            assert_eq!(outputs, table, "feet on seat {feet_on_seat}, cushion {cushion_n_per_m} N/m");
        }
        assert_eq!(Output::FeetForceZ.spec().name, "feet_Fz");
        assert_eq!(Output::TorsoAccelerationZ.row(), OUTPUT_COUNT - 1);
    }

    /// A model built on an earlier model's kinematics is the model built afresh, bit for bit:
    /// after a change of a damping ratio alone (the kinematics reused and their undamped
    /// modes kept: the stiffness is the same), of coefficients and loads (the kinematics
    /// reused, the modes solved) and of posture (the kinematics do not fit: formed anew).
    #[test]
    fn a_model_on_reused_kinematics_is_the_fresh_model() {
        use super::Posture;
        use std::sync::Arc;
        let first = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
        let mut retuned = SeatedHumanParameters::default();
        retuned.stiffness.pelvis_seat_axial_n_per_m *= 1.3;
        retuned.static_loads.force_standard_n *= 0.9;
        retuned.damping.higher_modes = 0.3;
        let mut damped = SeatedHumanParameters::default();
        damped.damping.table3[2] = 0.4;
        let bent = SeatedHumanParameters { posture: Posture::BentForward, ..Default::default() };
        let matrices = |m: &SeatedHuman| {
            let ss = &m.linear.state_space;
            (ss.a.clone(), ss.b.clone(), ss.c.clone(), ss.d.clone(), ss.output_offset.clone(), m.second_order_modes.clone())
        };
        for (parameters, reused) in [(damped, true), (retuned, true), (bent, false)] {
            let fresh = SeatedHuman::new(&parameters).unwrap();
            let again = SeatedHuman::reusing(&parameters, &first.kinematics).unwrap();
            assert_eq!(Arc::ptr_eq(&again.kinematics, &first.kinematics), reused, "{:?}", parameters.posture);
            assert!(matrices(&again) == matrices(&fresh), "{:?}: the model differs from the fresh one", parameters.posture);
            // Without the modes' words: the same numbers and characters.
            let lean = SeatedHuman::for_simulation(&parameters, Some(&first.kinematics)).unwrap();
            assert!(matrices(&lean) == matrices(&fresh), "{:?}: the model for simulation differs", parameters.posture);
            assert_eq!(lean.diagnostics.characters, fresh.diagnostics.characters);
            assert_eq!(lean.diagnostics.table3_match, fresh.diagnostics.table3_match);
            for (a, b) in lean.linear.modes.iter().zip(&fresh.linear.modes) {
                assert_eq!((a.frequency_hz.to_bits(), a.damping_ratio.to_bits()), (b.frequency_hz.to_bits(), b.damping_ratio.to_bits()));
                assert!(a.description.is_empty() && a.kinetic_energy_shares.is_empty() && !b.description.is_empty());
            }
            assert_ne!(fresh.linear.state_space.a, first.linear.state_space.a);
        }
    }
}
