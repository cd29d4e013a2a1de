//! A linear model closed by one memoryless nonlinearity (a Lur'e system):
//!
//!   ẋ = A x + B u + b φ,   y = y₀ + C x + D u + d φ,   φ = f(e),   e = cᵀ x.
//!
//! Used for elements whose force is a nonlinear function of one deflection (the
//! amplitude-dependent pelvis tissue of SeatedHuman): the linear part stays exactly
//! discretised ([`Simulator`], inputs [u; φ]); only φ, the deviation of the element's force
//! from its linear value, is approximated, as a first-order hold over each sub-step with a
//! predictor–corrector: the predictor holds φ(tₖ); the corrector adds the ramp to φ(tₖ₊₁)
//! evaluated at the predicted state (x += Γ₁ b·slope, a vector update), repeated until φ
//! settles. That is the trapezoidal rule on φ: second order in the sub-step, implicit in
//! φ, so it stays stable where φ stiffens the element.
//!
//! Without a nonlinearity the simulator is the exact linear stepper (bit for bit): modal
//! where the model's basis is well conditioned ([`ExactStepper`]), dense otherwise.

use super::discretisation::{DiscretisationError, INPUT_ORDERS};
use super::modal_stepping::ExactStepper;
use super::second_order_form::SecondOrderModes;
use super::state_space::{Signal, StateSpace};
use nalgebra::DVector;
use std::sync::Arc;

/// Where the feedback acts: b (state), d (outputs) and the sensed row c (e = cᵀx).
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarFeedback {
    pub state_column: DVector<f64>,
    pub output_column: DVector<f64>,
    pub sensed_row: DVector<f64>,
}

/// The nonlinearity φ = f(e).
pub type Law = Arc<dyn Fn(f64) -> f64 + Send + Sync>;

/// A feedback element: coupling, law and the largest sub-step [s].
#[derive(Clone)]
pub struct Feedback {
    pub coupling: ScalarFeedback,
    pub law: Law,
    pub max_substep_s: f64,
}

impl std::fmt::Debug for Feedback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Feedback").field("coupling", &self.coupling).field("max_substep_s", &self.max_substep_s).finish_non_exhaustive()
    }
}

/// Corrector passes per sub-step at most; it stops earlier when φ changes by less than
/// [`CORRECTOR_TOLERANCE`] relative to its size.
pub const MAX_CORRECTOR_PASSES: usize = 6;
pub const CORRECTOR_TOLERANCE: f64 = 1e-12;
/// Most inputs (plus the feedback) [`FeedbackSimulator::output_into`] takes.
pub const MAX_OUTPUT_INPUTS: usize = 32;

/// Steps a linear model, optionally closed by one [`Feedback`] element.
#[derive(Debug, Clone)]
pub struct FeedbackSimulator {
    simulator: ExactStepper,
    feedback: Option<Feedback>,
    /// The feedback's sensed row as the stepper sees its state.
    sensed_observer: DVector<f64>,
    /// Input buffers [u; φ] (length nu + 1 with feedback).
    v: [Vec<f64>; 3],
}

/// The model with one more input column, b (the feedback force), and d in the outputs.
fn augmented(model: &StateSpace, coupling: &ScalarFeedback) -> Result<StateSpace, DiscretisationError> {
    let (nx, nu, ny) = (model.state_count(), model.input_count(), model.output_count());
    if coupling.state_column.len() != nx || coupling.sensed_row.len() != nx || coupling.output_column.len() != ny {
        return Err(DiscretisationError::InvalidState(format!(
            "feedback coupling has {} / {} / {} entries, the model has {nx} states and {ny} outputs",
            coupling.state_column.len(),
            coupling.sensed_row.len(),
            coupling.output_column.len()
        )));
    }
    let mut m = model.clone();
    m.b = model.b.clone().insert_column(nu, 0.0);
    m.b.column_mut(nu).copy_from(&coupling.state_column);
    m.d = model.d.clone().insert_column(nu, 0.0);
    m.d.column_mut(nu).copy_from(&coupling.output_column);
    m.inputs.push(Signal::new("feedback", "", "internal: deviation of the nonlinear element's force from its linear value"));
    Ok(m)
}

impl FeedbackSimulator {
    /// Modal stepping where possible, dense otherwise.
    pub fn new(model: StateSpace, feedback: Option<Feedback>) -> Result<Self, DiscretisationError> {
        Self::with_stepper(model, feedback, ExactStepper::new)
    }

    /// Modal stepping in the form of `modes` where they are the model's classically damped
    /// modes (no Schur decomposition: a cheap retune), else as [`FeedbackSimulator::new`].
    pub fn with_modes(model: StateSpace, feedback: Option<Feedback>, modes: Option<&SecondOrderModes>) -> Result<Self, DiscretisationError> {
        Self::with_stepper(model, feedback, |m| ExactStepper::with_modes(m, modes))
    }

    /// Always the dense path (the reference the modal one is checked against).
    pub fn dense(model: StateSpace, feedback: Option<Feedback>) -> Result<Self, DiscretisationError> {
        Self::with_stepper(model, feedback, ExactStepper::dense)
    }

    fn with_stepper(
        model: StateSpace,
        feedback: Option<Feedback>,
        stepper: impl FnOnce(StateSpace) -> Result<ExactStepper, DiscretisationError>,
    ) -> Result<Self, DiscretisationError> {
        let nu = model.input_count();
        let model = match &feedback {
            Some(f) => {
                if !(f.max_substep_s.is_finite() && f.max_substep_s > 0.0) {
                    return Err(DiscretisationError::InvalidStepSize(f.max_substep_s));
                }
                augmented(&model, &f.coupling)?
            }
            None => model,
        };
        let width = nu + usize::from(feedback.is_some());
        let simulator = stepper(model)?;
        let sensed_observer = match &feedback {
            Some(f) => simulator.observer(&f.coupling.sensed_row),
            None => DVector::zeros(0),
        };
        Ok(FeedbackSimulator { simulator, feedback, sensed_observer, v: [vec![0.0; width], vec![0.0; width], vec![0.0; width]] })
    }

    /// Replace model and feedback (a retune; `modes` as for [`FeedbackSimulator::with_modes`]);
    /// keeps the state when its size is unchanged.
    pub fn set_model(&mut self, model: StateSpace, feedback: Option<Feedback>, modes: Option<&SecondOrderModes>) -> Result<(), DiscretisationError> {
        let state = self.simulator.physical_state();
        let mut next = if self.simulator.is_modal() { FeedbackSimulator::with_modes(model, feedback, modes)? } else { FeedbackSimulator::dense(model, feedback)? };
        if next.simulator.model().state_count() == state.len() {
            next.simulator.set_state(state.as_slice())?;
        }
        *self = next;
        Ok(())
    }

    /// The linear model stepped: the one given, with the feedback force's input column
    /// appended (after the model's inputs) when there is a feedback.
    pub fn model(&self) -> &StateSpace {
        self.simulator.model()
    }

    /// Whether the linear part is stepped in modal coordinates.
    pub fn is_modal(&self) -> bool {
        self.simulator.is_modal()
    }

    /// The state for a snapshot: the physical state first (then, when stepped in modal
    /// coordinates, the modal one, for a bit-exact restore).
    pub fn state(&self) -> Vec<f64> {
        self.simulator.state()
    }

    /// The physical state x.
    pub fn physical_state(&self) -> DVector<f64> {
        self.simulator.physical_state()
    }

    /// rᵀx for a row r prepared by [`FeedbackSimulator::observer`] (no allocation).
    pub fn observe(&self, observer: &DVector<f64>) -> f64 {
        self.simulator.observe(observer)
    }

    /// A row r of the physical state, prepared for [`FeedbackSimulator::observe`].
    pub fn observer(&self, row: &DVector<f64>) -> DVector<f64> {
        self.simulator.observer(row)
    }

    pub fn set_state(&mut self, state: &[f64]) -> Result<(), DiscretisationError> {
        self.simulator.set_state(state)
    }

    /// The feedback force φ at the current state (0 without feedback).
    pub fn feedback_value(&self) -> f64 {
        match &self.feedback {
            Some(f) => (f.law)(self.simulator.observe(&self.sensed_observer)),
            None => 0.0,
        }
    }

    /// Advance by `step_s` with u(τ) = u₀ + u₁τ + u₂τ²/2 (as [`Simulator::step`]); with
    /// feedback in sub-steps of at most `max_substep_s`.
    #[inline]
    pub fn step(&mut self, u0: &[f64], u1: &[f64], u2: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        let FeedbackSimulator { simulator, feedback, sensed_observer, v } = self;
        match feedback {
            None => simulator.step(u0, u1, u2, step_s),
            Some(f) => step_with_feedback(simulator, f, sensed_observer, v, u0, Some([u1, u2]), step_s),
        }
    }

    /// [`FeedbackSimulator::step`] with zero rates (the input held at `u`); without feedback
    /// no pass goes over rates.
    #[inline]
    pub fn step_zero_order_hold(&mut self, u: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        let FeedbackSimulator { simulator, feedback, sensed_observer, v } = self;
        match feedback {
            None => simulator.step_zero_order_hold(u, step_s),
            Some(f) => step_with_feedback(simulator, f, sensed_observer, v, u, None, step_s),
        }
    }

    /// Output `row` of y = y₀ + C x + D u + d φ at the current state, alone (n + m
    /// multiply-adds in modal coordinates); `u` has the model's input count.
    pub fn output_row(&self, row: usize, u: &[f64]) -> f64 {
        self.with_output_rows(u, |output_row| output_row(row))
    }

    /// Hands `read` a function giving output rows (as [`FeedbackSimulator::output_row`]) at
    /// the current state and inputs `u`: the feedback force φ is evaluated once for all the
    /// rows read.
    #[inline]
    pub fn with_output_rows<R>(&self, u: &[f64], read: impl FnOnce(&dyn Fn(usize) -> f64) -> R) -> R {
        if self.feedback.is_none() {
            return read(&|row| self.simulator.output_row(row, u));
        }
        let nu = self.v[0].len() - 1;
        let mut v = [0.0; MAX_OUTPUT_INPUTS];
        v[..nu].copy_from_slice(&u[..nu]);
        v[nu] = self.feedback_value();
        read(&|row| self.simulator.output_row(row, &v[..nu + 1]))
    }

    /// Outputs y = y₀ + C x + D u + d φ at the current state into `y`.
    /// Allocates nothing (inputs up to [`MAX_OUTPUT_INPUTS`] with feedback).
    pub fn output_into(&self, u: &[f64], y: &mut [f64]) -> Result<(), DiscretisationError> {
        if self.feedback.is_none() {
            return self.simulator.output_into(u, y);
        }
        let nu = self.v[0].len() - 1;
        if u.len() != nu || nu >= MAX_OUTPUT_INPUTS {
            return Err(DiscretisationError::InputLength { argument: "input", expected: nu, actual: u.len() });
        }
        let mut v = [0.0; MAX_OUTPUT_INPUTS];
        v[..nu].copy_from_slice(u);
        v[nu] = self.feedback_value();
        self.simulator.output_into(&v[..nu + 1], y)
    }
}

/// [`FeedbackSimulator::step`] of a model with feedback `f`: sub-steps with the element's
/// force by predictor and corrector, the inputs [u; φ] in `v`, the sensed deflection read
/// through `observer`; the input u₀ + u₁τ + u₂τ²/2, or u₀ held (`rates` `None`: each
/// sub-step a held step, no pass over rates).
fn step_with_feedback(simulator: &mut ExactStepper, f: &Feedback, observer: &DVector<f64>, v: &mut [Vec<f64>; 3], u0: &[f64], rates: Option<[&[f64]; 2]>, step_s: f64) -> Result<(), DiscretisationError> {
    let nu = v[0].len() - 1;
    let given = std::iter::once(u0).chain(rates.iter().flatten().copied());
    for (&argument, u) in INPUT_ORDERS.iter().zip(given) {
        if u.len() != nu {
            return Err(DiscretisationError::InputLength { argument, expected: nu, actual: u.len() });
        }
    }
    if !step_s.is_finite() || step_s < 0.0 {
        return Err(DiscretisationError::InvalidStepSize(step_s));
    }
    if step_s == 0.0 {
        return Ok(());
    }
    let substeps = (step_s / f.max_substep_s * (1.0 - 1e-12)).ceil().max(1.0) as usize;
    let h = step_s / substeps as f64;
    let sensed = |sim: &ExactStepper| sim.observe(observer);
    for i in 0..substeps {
        // The input polynomial re-expanded at the sub-step's start.
        let tau = i as f64 * h;
        match rates {
            Some([u1, u2]) => {
                for j in 0..nu {
                    v[0][j] = u0[j] + u1[j] * tau + u2[j] * tau * tau / 2.0;
                    v[1][j] = u1[j] + u2[j] * tau;
                    v[2][j] = u2[j];
                }
            }
            None => v[0][..nu].copy_from_slice(u0),
        }
        let phi_start = (f.law)(sensed(simulator));
        if !phi_start.is_finite() {
            return Err(DiscretisationError::InvalidState("the nonlinear element's force is not finite".into()));
        }
        v[0][nu] = phi_start;
        match rates {
            Some(_) => simulator.step(&v[0], &v[1], &v[2], h)?,
            None => simulator.step_zero_order_hold(&v[0], h)?,
        }
        let mut slope = 0.0;
        for _ in 0..MAX_CORRECTOR_PASSES {
            let phi_end = (f.law)(sensed(simulator));
            let next = (phi_end - phi_start) / h;
            if !next.is_finite() {
                return Err(DiscretisationError::InvalidState("the nonlinear element's force is not finite".into()));
            }
            simulator.add_input_ramp(nu, next - slope, h)?;
            let change = ((next - slope) * h).abs();
            slope = next;
            if change <= CORRECTOR_TOLERANCE * (phi_end.abs() + phi_start.abs() + 1e-300) {
                break;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// Mass on a spring k with a cubic hardening spring k₃x³ in parallel, the base driven
    /// by acceleration a(t): ẍ_rel = −(k x + k₃ x³ + c ẋ)/m − a. As feedback: φ = −k₃ e³
    /// (force on the mass), e = x_rel. Reference: the same equation by the classical RK4
    /// at a tiny step, with the same piecewise-quadratic drive.
    fn duffing() -> (StateSpace, Feedback, impl Fn(f64, &[f64; 2]) -> [f64; 2]) {
        let (m, k, c, k3) = (2.0, 800.0, 4.0, 4.0e8);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / m, -c / m]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, -1.0]);
        let cm = DMatrix::from_row_slice(1, 2, &[k, c]);
        let d = DMatrix::zeros(1, 1);
        let ss = StateSpace::unnamed(a, b, cm, d);
        let coupling = ScalarFeedback {
            state_column: DVector::from_vec(vec![0.0, 1.0 / m]),
            output_column: DVector::from_vec(vec![-1.0]),
            sensed_row: DVector::from_vec(vec![1.0, 0.0]),
        };
        let feedback = Feedback { coupling, law: Arc::new(move |e: f64| -k3 * e * e * e), max_substep_s: 1e-3 };
        // The drive as the master passes it: per 10 ms communication step the Taylor
        // polynomial of 3·sin(ωt) at the step's start (value, 1st and 2nd derivative).
        let rhs = move |t: f64, x: &[f64; 2]| {
            let w = 2.0 * std::f64::consts::PI * 5.0;
            let t0 = (t / 0.01 + 1e-9).floor() * 0.01;
            let tau = t - t0;
            let acc = 3.0 * ((w * t0).sin() + w * (w * t0).cos() * tau - w * w * (w * t0).sin() * tau * tau / 2.0);
            [x[1], -(k * x[0] + k3 * x[0].powi(3) + c * x[1]) / m - acc]
        };
        (ss, feedback, rhs)
    }

    #[test]
    fn matches_a_fine_reference_integration_and_converges_at_second_order() {
        let (ss, feedback, rhs) = duffing();
        let t_end = 1.0;
        // Reference: RK4 at 1e-6 s.
        let mut x = [0.0f64; 2];
        let n = 1_000_000;
        let h = t_end / n as f64;
        for i in 0..n {
            let t = i as f64 * h;
            let k1 = rhs(t, &x);
            let k2 = rhs(t + h / 2.0, &[x[0] + h / 2.0 * k1[0], x[1] + h / 2.0 * k1[1]]);
            let k3 = rhs(t + h / 2.0, &[x[0] + h / 2.0 * k2[0], x[1] + h / 2.0 * k2[1]]);
            let k4 = rhs(t + h, &[x[0] + h * k3[0], x[1] + h * k3[1]]);
            for j in 0..2 {
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        let w = 2.0 * std::f64::consts::PI * 5.0;
        let run = |substep: f64| {
            let mut f = feedback.clone();
            f.max_substep_s = substep;
            let mut sim = FeedbackSimulator::new(ss.clone(), Some(f)).unwrap();
            let comm = 0.01;
            for i in 0..100 {
                let t = i as f64 * comm;
                sim.step(&[3.0 * (w * t).sin()], &[3.0 * w * (w * t).cos()], &[-3.0 * w * w * (w * t).sin()], comm).unwrap();
            }
            sim.state()[0]
        };
        let reference = x[0];
        // The hardening is strong: the linear response differs by more than 20 %.
        let linear = {
            let mut sim = FeedbackSimulator::new(ss.clone(), None).unwrap();
            for i in 0..100 {
                let t = i as f64 * 0.01;
                sim.step(&[3.0 * (w * t).sin()], &[3.0 * w * (w * t).cos()], &[-3.0 * w * w * (w * t).sin()], 0.01).unwrap();
            }
            sim.state()[0]
        };
        let e1 = (run(2e-3) - reference).abs();
        let e2 = (run(1e-3) - reference).abs();
        let e3 = (run(5e-4) - reference).abs();
        eprintln!("reference {reference:e}, linear {linear:e}, errors {e1:e} {e2:e} {e3:e}");
        assert!((linear - reference).abs() > 0.2 * reference.abs());
        assert!(e3 < 1e-3 * reference.abs(), "error {e3} of {reference}");
        assert!(e1 / e2 > 3.5 && e2 / e3 > 3.5, "second order: {e1} {e2} {e3}");
    }

    /// Without feedback the simulator is the exact stepper it wraps, bit for bit: the modal
    /// one by default, the dense one when asked.
    #[test]
    fn without_feedback_it_is_the_exact_stepper() {
        let (ss, _, _) = duffing();
        let mut a = FeedbackSimulator::new(ss.clone(), None).unwrap();
        let mut b = ExactStepper::new(ss.clone()).unwrap();
        let mut c = FeedbackSimulator::dense(ss.clone(), None).unwrap();
        let mut d = crate::numerics::discretisation::Simulator::new(ss).unwrap();
        assert!(a.is_modal() && !c.is_modal());
        for i in 0..50 {
            let u = [(i as f64 * 0.3).sin()];
            a.step(&u, &[0.2], &[0.0], 0.007).unwrap();
            b.step(&u, &[0.2], &[0.0], 0.007).unwrap();
            c.step(&u, &[0.2], &[0.0], 0.007).unwrap();
            d.step(&u, &[0.2], &[0.0], 0.007).unwrap();
        }
        assert_eq!(a.state(), b.state());
        assert_eq!(c.state(), d.state().as_slice());
        let (mut ya, mut yb) = ([0.0], [0.0]);
        a.output_into(&[0.1], &mut ya).unwrap();
        b.output_into(&[0.1], &mut yb).unwrap();
        assert_eq!(ya, yb);
        assert_eq!(a.output_row(0, &[0.1]), ya[0]);
        let (x_modal, x_dense) = (a.physical_state(), c.physical_state());
        assert!((&x_modal - &x_dense).amax() <= 1e-12 * x_dense.amax(), "{x_modal} vs {x_dense}");
    }

    #[test]
    fn refuses_bad_input() {
        let (ss, feedback, _) = duffing();
        let mut sim = FeedbackSimulator::new(ss.clone(), Some(feedback.clone())).unwrap();
        assert!(sim.step(&[f64::NAN], &[0.0], &[0.0], 0.01).is_err());
        assert!(sim.step(&[0.0, 0.0], &[0.0], &[0.0], 0.01).is_err());
        assert!(sim.step(&[0.0], &[0.0], &[0.0], -1.0).is_err());
        let mut bad = feedback;
        bad.max_substep_s = 0.0;
        assert!(FeedbackSimulator::new(ss, Some(bad)).is_err());
    }
}
