//! Exact discretisation of a linear model over one communication step.
//!
//! Within a step of length h the input is the polynomial u(t₀+τ) = u₀ + u₁τ + u₂τ²/2
//! (u₁, u₂ are the first and second input derivatives a master passes with
//! `fmi2SetRealInputDerivatives`; both zero is a zero-order hold). For such an input the
//! solution of ẋ = Ax + Bu is exact:
//!
//!   x(t₀+h) = Φ x(t₀) + Γ₀ u₀ + Γ₁ u₁ + Γ₂ u₂,   Φ = e^{Ah},
//!   Γ₀ = ∫₀ʰ e^{A(h−τ)} B dτ,  Γ₁ = ∫₀ʰ e^{A(h−τ)} B τ dτ,  Γ₂ = ∫₀ʰ e^{A(h−τ)} B τ²/2 dτ.
//!
//! All four come from one matrix exponential of the augmented generator
//!
//!   Z = [[A, B, 0, 0], [0, 0, I, 0], [0, 0, 0, I], [0, 0, 0, 0]],
//!
//! which is the system ẋ = Ax + Bw₀, ẇ₀ = w₁, ẇ₁ = w₂, ẇ₂ = 0: started at (x, u₀, u₁, u₂)
//! it reproduces w₀(τ) = u₀ + u₁τ + u₂τ²/2 exactly, so the top block row of e^{Zh} is
//! [Φ, Γ₀, Γ₁, Γ₂] with the τ²/2 scaling already built in.
//!
//! Because the discretisation is exact, the result does not depend on how a master splits
//! time into communication steps (up to roundoff), and the stiff local modes of the model
//! (up to ≈ 1 kHz) need no step-size restriction.

use crate::numerics::balancing::{balanced, balancing_scales};
use crate::numerics::state_space::{StateSpace, StateSpaceError};
use nalgebra::{DMatrix, DVector, DVectorView, DVectorViewMut};

/// Why a step could not be taken.
#[derive(Debug, Clone, PartialEq)]
pub enum DiscretisationError {
    /// Step size is negative, NaN or infinite.
    InvalidStepSize(f64),
    /// An input vector has the wrong length.
    InputLength { argument: &'static str, expected: usize, actual: usize },
    /// An input value or derivative is NaN or infinite.
    NonFiniteInput { argument: &'static str, index: usize },
    /// The matrix exponential did not come out finite (model unstable over this step).
    NonFiniteExponential { step_s: f64 },
    /// A state vector of the wrong length or with NaN/Inf was given.
    InvalidState(String),
    /// The model itself is inconsistent.
    Model(StateSpaceError),
}

impl std::fmt::Display for DiscretisationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DiscretisationError::InvalidStepSize(h) => write!(f, "step size {h} s must be finite and non-negative"),
            DiscretisationError::InputLength { argument, expected, actual } => {
                write!(f, "{argument} has {actual} entries, the model has {expected} inputs")
            }
            DiscretisationError::NonFiniteInput { argument, index } => write!(f, "{argument}[{index}] is NaN or infinite"),
            DiscretisationError::NonFiniteExponential { step_s } => {
                write!(f, "matrix exponential over {step_s} s is not finite (unstable model?)")
            }
            DiscretisationError::InvalidState(message) => write!(f, "invalid state: {message}"),
            DiscretisationError::Model(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for DiscretisationError {}

impl From<StateSpaceError> for DiscretisationError {
    fn from(e: StateSpaceError) -> Self {
        DiscretisationError::Model(e)
    }
}

/// The exact one-step map for step size `step_s`: x⁺ = Φx + Γ₀u₀ + Γ₁u₁ + Γ₂u₂.
#[derive(Debug, Clone)]
pub struct Discretisation {
    pub step_s: f64,
    pub phi: DMatrix<f64>,
    pub gamma0: DMatrix<f64>,
    pub gamma1: DMatrix<f64>,
    pub gamma2: DMatrix<f64>,
}

/// Discretise ẋ = Ax + Bu exactly over `step_s` for inputs that are quadratic in time
/// within the step (see the module documentation).
pub fn discretise(a: &DMatrix<f64>, b: &DMatrix<f64>, step_s: f64) -> Result<Discretisation, DiscretisationError> {
    if !step_s.is_finite() || step_s < 0.0 {
        return Err(DiscretisationError::InvalidStepSize(step_s));
    }
    let n = a.nrows();
    let m = b.ncols();
    if !a.is_square() || b.nrows() != n {
        return Err(DiscretisationError::Model(StateSpaceError::Dimensions(format!(
            "A is {}×{}, B is {}×{}",
            a.nrows(),
            a.ncols(),
            b.nrows(),
            b.ncols()
        ))));
    }
    // Balanced: Z's state block is D⁻¹AD, its input block D⁻¹B (D powers of two, exact);
    // unbalanced, a state matrix mixing ω² ≈ 1e8 and 1 loses digits of its slow modes in
    // the exponential's squarings. Φ = D Φ_b D⁻¹, Γₖ = D Γₖ_b.
    let scales = balancing_scales(a);
    let size = n + 3 * m;
    let mut z = DMatrix::zeros(size, size);
    z.view_mut((0, 0), (n, n)).copy_from(&(balanced(a, &scales) * step_s));
    z.view_mut((0, n), (n, m)).copy_from(&DMatrix::from_fn(n, m, |r, c| b[(r, c)] / scales[r] * step_s));
    for i in 0..2 * m {
        z[(n + i, n + m + i)] = step_s;
    }
    let e = z.exp();
    if e.iter().any(|v| !v.is_finite()) {
        return Err(DiscretisationError::NonFiniteExponential { step_s });
    }
    let unbalance = |column: usize, width: usize, by_column: bool| {
        DMatrix::from_fn(n, width, |r, c| e[(r, column + c)] * scales[r] / if by_column { scales[c] } else { 1.0 })
    };
    Ok(Discretisation {
        step_s,
        phi: unbalance(0, n, true),
        gamma0: unbalance(n, m, false),
        gamma1: unbalance(n + m, m, false),
        gamma2: unbalance(n + 2 * m, m, false),
    })
}

/// Two step sizes are the same if they differ by less than this, relatively (masters
/// accumulate t += h, and a step to a communication point is then off by roundoff).
pub const STEP_SIZE_RELATIVE_TOLERANCE: f64 = 1e-12;
/// Discretisations kept per simulator: a master alternates a few step sizes (regular step,
/// a shortened last step, event-located steps).
pub const DISCRETISATION_CACHE_CAPACITY: usize = 8;

#[derive(Debug, Clone)]
struct CacheEntry<T> {
    last_used: u64,
    step_s: f64,
    value: T,
}

/// Least-recently-used cache of step maps keyed by step size (the dense and the modal
/// simulators keep their own kind of step map in one).
#[derive(Debug, Clone)]
pub(crate) struct StepSizeCache<T> {
    entries: Vec<CacheEntry<T>>,
    clock: u64,
    /// The entry of the last look-up: a master mostly repeats its step size, which is then
    /// found by one comparison instead of a search.
    last: usize,
}

impl<T> Default for StepSizeCache<T> {
    fn default() -> Self {
        StepSizeCache { entries: Vec::new(), clock: 0, last: 0 }
    }
}

impl<T> StepSizeCache<T> {
    fn same_step(a: f64, b: f64) -> bool {
        (a - b).abs() <= STEP_SIZE_RELATIVE_TOLERANCE * a.abs().max(b.abs())
    }

    /// The step map for `step_s`, made by `make` when none is cached.
    #[inline]
    pub(crate) fn get_or_insert(&mut self, step_s: f64, make: impl FnOnce() -> Result<T, DiscretisationError>) -> Result<&T, DiscretisationError> {
        self.clock += 1;
        if self.entries.get(self.last).is_some_and(|e| Self::same_step(e.step_s, step_s)) {
            let entry = &mut self.entries[self.last];
            entry.last_used = self.clock;
            return Ok(&entry.value);
        }
        self.find_or_insert(step_s, make)
    }

    /// [`StepSizeCache::get_or_insert`] for a step size other than the last.
    fn find_or_insert(&mut self, step_s: f64, make: impl FnOnce() -> Result<T, DiscretisationError>) -> Result<&T, DiscretisationError> {
        let index = match self.entries.iter().position(|e| Self::same_step(e.step_s, step_s)) {
            Some(i) => i,
            None => {
                let entry = CacheEntry { last_used: self.clock, step_s, value: make()? };
                if self.entries.len() < DISCRETISATION_CACHE_CAPACITY {
                    self.entries.push(entry);
                    self.entries.len() - 1
                } else {
                    let oldest = (0..self.entries.len()).min_by_key(|&i| self.entries[i].last_used).unwrap_or(0);
                    self.entries[oldest] = entry;
                    oldest
                }
            }
        };
        self.entries[index].last_used = self.clock;
        self.last = index;
        Ok(&self.entries[index].value)
    }

    pub(crate) fn clear(&mut self) {
        self.entries.clear();
        self.last = 0;
    }

    pub(crate) fn step_sizes(&self) -> Vec<f64> {
        self.entries.iter().map(|e| e.step_s).collect()
    }
}

/// Steps a [`StateSpace`] model exactly: owns the model, its state x and the cached
/// discretisations. A step with a cached step size does not allocate.
#[derive(Debug, Clone)]
pub struct Simulator {
    model: StateSpace,
    state: DVector<f64>,
    next_state: DVector<f64>,
    cache: StepSizeCache<Discretisation>,
}

pub(crate) fn check_input(argument: &'static str, u: &[f64], expected: usize) -> Result<(), DiscretisationError> {
    if u.len() != expected {
        return Err(DiscretisationError::InputLength { argument, expected, actual: u.len() });
    }
    if let Some(index) = u.iter().position(|v| !v.is_finite()) {
        return Err(DiscretisationError::NonFiniteInput { argument, index });
    }
    Ok(())
}

/// Checks the arguments of a step (as [`Simulator::step`]); `false`: a zero step, nothing to do.
pub(crate) fn check_step(u0: &[f64], u1: &[f64], u2: &[f64], inputs: usize, step_s: f64) -> Result<bool, DiscretisationError> {
    // The common case in one pass without exits (v − v is +0 for a finite v, NaN else);
    // the checks below name what is wrong.
    let lengths_fit = u0.len() == inputs && u1.len() == inputs && u2.len() == inputs;
    let bits = u0.iter().chain(u1).chain(u2).fold(0u64, |bits, &v| bits | (v - v).to_bits());
    if lengths_fit && bits == 0 && step_s.is_finite() && step_s >= 0.0 {
        return Ok(step_s != 0.0);
    }
    check_orders(&[u0, u1, u2], inputs, step_s)
}

/// The names of the input polynomial's coefficients u₀, u₁, u₂ in errors.
pub(crate) const INPUT_ORDERS: [&str; 3] = ["input", "first input derivative", "second input derivative"];

/// Checks the input polynomial's coefficients `orders` (u₀, then u₁ and u₂ where given:
/// a step with the input held has u₀ alone) and the step size, naming what is wrong;
/// `false`: a zero step, nothing to do.
pub(crate) fn check_orders(orders: &[&[f64]], inputs: usize, step_s: f64) -> Result<bool, DiscretisationError> {
    for (&argument, u) in INPUT_ORDERS.iter().zip(orders) {
        check_input(argument, u, inputs)?;
    }
    if !step_s.is_finite() || step_s < 0.0 {
        return Err(DiscretisationError::InvalidStepSize(step_s));
    }
    Ok(step_s != 0.0)
}

/// Checks the arguments of a ramp correction (as [`Simulator::add_input_ramp`]); `false`:
/// nothing to add.
pub(crate) fn check_ramp(input: usize, slope: f64, inputs: usize, step_s: f64) -> Result<bool, DiscretisationError> {
    if input >= inputs {
        return Err(DiscretisationError::InputLength { argument: "ramp input index", expected: inputs, actual: input + 1 });
    }
    if !slope.is_finite() {
        return Err(DiscretisationError::NonFiniteInput { argument: "ramp slope", index: input });
    }
    Ok(step_s != 0.0 && slope != 0.0)
}

impl Simulator {
    /// A simulator at state x = 0 (the static equilibrium for models whose static part is
    /// in the output offset).
    pub fn new(model: StateSpace) -> Result<Self, DiscretisationError> {
        model.validate()?;
        let n = model.state_count();
        Ok(Simulator { model, state: DVector::zeros(n), next_state: DVector::zeros(n), cache: StepSizeCache::default() })
    }

    pub fn model(&self) -> &StateSpace {
        &self.model
    }

    /// Replace the model (e.g. a tunable parameter changed); keeps the state if the state
    /// dimension is unchanged, otherwise resets it to zero. Drops cached discretisations.
    pub fn set_model(&mut self, model: StateSpace) -> Result<(), DiscretisationError> {
        model.validate()?;
        let n = model.state_count();
        if n != self.state.len() {
            self.state = DVector::zeros(n);
            self.next_state = DVector::zeros(n);
        }
        self.model = model;
        self.cache.clear();
        Ok(())
    }

    pub fn state(&self) -> &DVector<f64> {
        &self.state
    }

    pub fn set_state(&mut self, state: &[f64]) -> Result<(), DiscretisationError> {
        if state.len() != self.state.len() {
            return Err(DiscretisationError::InvalidState(format!("{} entries, the model has {} states", state.len(), self.state.len())));
        }
        if let Some(i) = state.iter().position(|v| !v.is_finite()) {
            return Err(DiscretisationError::InvalidState(format!("entry {i} is NaN or infinite")));
        }
        self.state.copy_from_slice(state);
        Ok(())
    }

    /// Advance by `step_s` with input u(τ) = u₀ + u₁τ + u₂τ²/2 over the step (u₁ = u₂ = 0:
    /// zero-order hold). A zero step leaves the state unchanged.
    pub fn step(&mut self, u0: &[f64], u1: &[f64], u2: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        let m = self.model.input_count();
        if !check_step(u0, u1, u2, m, step_s)? {
            return Ok(());
        }
        let d = self.cache.get_or_insert(step_s, || discretise(&self.model.a, &self.model.b, step_s))?;
        let next = &mut self.next_state;
        next.gemv(1.0, &d.phi, &self.state, 0.0);
        next.gemv(1.0, &d.gamma0, &DVectorView::from_slice(u0, m), 1.0);
        if u1.iter().any(|v| *v != 0.0) {
            next.gemv(1.0, &d.gamma1, &DVectorView::from_slice(u1, m), 1.0);
        }
        if u2.iter().any(|v| *v != 0.0) {
            next.gemv(1.0, &d.gamma2, &DVectorView::from_slice(u2, m), 1.0);
        }
        if next.iter().any(|v| !v.is_finite()) {
            return Err(DiscretisationError::NonFiniteExponential { step_s });
        }
        std::mem::swap(&mut self.state, &mut self.next_state);
        Ok(())
    }

    /// Zero-order-hold step: the input stays `u` over the step ([`Simulator::step`] with
    /// zero rates, bit for bit).
    pub fn step_zero_order_hold(&mut self, u: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        let m = self.model.input_count();
        if !check_orders(&[u], m, step_s)? {
            return Ok(());
        }
        let d = self.cache.get_or_insert(step_s, || discretise(&self.model.a, &self.model.b, step_s))?;
        let next = &mut self.next_state;
        next.gemv(1.0, &d.phi, &self.state, 0.0);
        next.gemv(1.0, &d.gamma0, &DVectorView::from_slice(u, m), 1.0);
        if next.iter().any(|v| !v.is_finite()) {
            return Err(DiscretisationError::NonFiniteExponential { step_s });
        }
        std::mem::swap(&mut self.state, &mut self.next_state);
        Ok(())
    }

    /// Add to the state the response over a step of `step_s` to a ramp `slope`·τ on input
    /// `input` (x += Γ₁[:, input]·slope): corrects the first input derivative of a step
    /// already taken, as a predictor–corrector on an input that depends on the state
    /// ([`crate::numerics::feedback`]).
    pub fn add_input_ramp(&mut self, input: usize, slope: f64, step_s: f64) -> Result<(), DiscretisationError> {
        if !check_ramp(input, slope, self.model.input_count(), step_s)? {
            return Ok(());
        }
        let d = self.cache.get_or_insert(step_s, || discretise(&self.model.a, &self.model.b, step_s))?;
        self.state.axpy(slope, &d.gamma1.column(input), 1.0);
        Ok(())
    }

    /// Outputs y = y₀ + C x + D u at the current state into `y` (no allocation).
    pub fn output_into(&self, u: &[f64], y: &mut [f64]) -> Result<(), DiscretisationError> {
        let (m, p) = (self.model.input_count(), self.model.output_count());
        check_input("input", u, m)?;
        if y.len() != p {
            return Err(DiscretisationError::InvalidState(format!("output buffer has {} entries, the model has {p} outputs", y.len())));
        }
        let mut y = DVectorViewMut::from_slice(y, p);
        y.copy_from(&self.model.output_offset);
        y.gemv(1.0, &self.model.c, &self.state, 1.0);
        y.gemv(1.0, &self.model.d, &DVectorView::from_slice(u, m), 1.0);
        Ok(())
    }

    /// Outputs y = y₀ + C x + D u at the current state.
    pub fn output(&self, u: &[f64]) -> Result<DVector<f64>, DiscretisationError> {
        let mut y = DVector::zeros(self.model.output_count());
        self.output_into(u, y.as_mut_slice())?;
        Ok(y)
    }

    /// Number of cached discretisations (for tests and diagnostics).
    pub fn cached_step_sizes(&self) -> Vec<f64> {
        self.cache.step_sizes()
    }
}
