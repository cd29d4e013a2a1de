//! Exact steps in modal coordinates: the same step map as [`Simulator`] (inputs polynomial
//! of order ≤ 2 within the step), with the state kept as z = X⁻¹x in the real block-diagonal
//! form of [`crate::numerics::modal_form`]. A step costs the 2×2 blocks (≈ 2n multiply-adds)
//! and the input columns (n per input) instead of the dense n² of e^{Ah}; the step map of a
//! new step size is closed-form per block instead of an augmented matrix exponential. An
//! output row costs n, so a caller that reads few outputs pays for few.
//!
//! The physical state x = Xz is formed only when asked for ([`ModalSimulator::state`]).
//! A state handed out is [x; z], so that restoring it is bit-exact; a state of n entries
//! (physical only, as the dense simulator gives) is accepted too.

use super::discretisation::{check_input, check_orders, check_ramp, check_step, DiscretisationError, StepSizeCache, Simulator};
use super::modal_form::{block_step, modal_form, ModalBlock, ModalForm, ModalFormError};
use super::second_order_form::{is_identity, is_zero, second_order_modal_form, SecondOrderModes};
use super::state_space::{all_finite, StateSpace};
use nalgebra::{DMatrix, DVector, Matrix2};

/// A basis X more ill-conditioned than this is not used: a roundoff of ε in modal
/// coordinates would show as up to ε·cond(X) in the physical ones (≈ 1e-11 here).
pub const MODAL_CONDITION_LIMIT: f64 = 1e5;

/// Largest relative difference allowed between the static gains −C A⁻¹ B of the modal and
/// the physical coordinates. An output whose static gain differs by ε differs over a ride by
/// about ε of its range or less (SeatedHuman in the form of its undamped modes: 1.2e-10 in
/// the static gains, ≤ 8e-11 of the range over a 60 s random ride); a model whose outputs
/// cancel in modal coordinates lies orders above (SemiSupineHuman: 2.6e-8).
pub const STATIC_GAIN_TOLERANCE: f64 = 1e-9;

/// The static gains (outputs per unit constant input, x at rest) in modal coordinates,
/// −(CX) J⁻¹ (X⁻¹B), against −C A⁻¹ B by LU in physical ones: the largest difference
/// relative to each output's largest gain. An output that is a small difference of large
/// modal contributions (a stiff element's force on a quasi-static motion) shows it here;
/// such a model stays on the dense path. 0 for a singular A (no static state).
fn static_gain_difference(model: &StateSpace, blocks: &[ModalBlock], modal_input: &DMatrix<f64>, modal_output_columns: &DMatrix<f64>) -> f64 {
    let Some(physical) = static_state(&model.a, &model.b) else { return 0.0 };
    let mut modal = modal_input.clone();
    for block in blocks {
        let (o, s) = (block.offset, block.size);
        let Some(inverse) = (if s == 1 { Some(Matrix2::new(1.0 / block.matrix[(0, 0)], 0.0, 0.0, 0.0)) } else { block.matrix.try_inverse() }) else { return 0.0 };
        for c in 0..modal.ncols() {
            let (z0, z1) = (modal_input[(o, c)], if s == 2 { modal_input[(o + 1, c)] } else { 0.0 });
            modal[(o, c)] = inverse[(0, 0)] * z0 + inverse[(0, 1)] * z1;
            if s == 2 {
                modal[(o + 1, c)] = inverse[(1, 0)] * z0 + inverse[(1, 1)] * z1;
            }
        }
    }
    let (gain_modal, gain_physical) = (modal_output_columns.tr_mul(&modal), &model.c * physical);
    // Row by row without forming the rows (a row of a matrix stored by columns is a stride).
    let (rows, columns) = gain_physical.shape();
    let (mut scales, mut differences) = (vec![0.0f64; rows], vec![0.0f64; rows]);
    for c in 0..columns {
        for r in 0..rows {
            let physical = gain_physical[(r, c)];
            scales[r] = scales[r].max(physical.abs());
            differences[r] = differences[r].max((gain_modal[(r, c)] - physical).abs());
        }
    }
    scales.iter().zip(&differences).map(|(&scale, &difference)| if scale == 0.0 { 0.0 } else { difference / scale }).fold(0.0, f64::max)
}

/// A⁻¹B by LU; for the state matrix of a second-order system, A = [0 I; A₂₁ A₂₂] (positions
/// then rates, exactly), by the LU of its lower-left quarter alone: x₂ = B₁ and
/// x₁ = A₂₁⁻¹ (B₂ − A₂₂ B₁), an eighth of the work. `None` for a singular A.
fn static_state(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows() / 2;
    let second_order = a.nrows() % 2 == 0 && n > 0 && is_zero(a, (0, 0), n) && is_identity(a, (0, n), n);
    if !second_order {
        return a.clone().lu().solve(b);
    }
    let (b1, b2) = (b.rows(0, n), b.rows(n, n));
    let x1 = a.view((n, 0), (n, n)).into_owned().lu().solve(&(b2 - a.view((n, n), (n, n)) * b1))?;
    let mut x = DMatrix::zeros(a.nrows(), b.ncols());
    x.rows_mut(0, n).copy_from(&x1);
    x.rows_mut(n, n).copy_from(&b1);
    Some(x)
}

/// X⁻¹B without B's leading zero rows (a second-order model's inputs drive the rates only):
/// the columns of X⁻¹ they would multiply add nothing.
fn modal_input(inverse_basis: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let n = b.nrows();
    let first = (0..n).find(|&r| b.row(r).iter().any(|&v| v != 0.0)).unwrap_or(n);
    inverse_basis.columns(first, n - first) * b.rows(first, n - first)
}

/// The step map over one step size, in modal coordinates.
#[derive(Debug, Clone)]
struct ModalStep {
    /// Each block's e^{Jh} by columns, [t₀₀, t₁₀, t₀₁, t₁₁] (a 1×1 block: t₀₀ only), in
    /// one array per block: a pair's step reads one 32-byte run, no matrix indexing.
    transitions: Vec<[f64; 4]>,
    /// Γ̃ₖ = hᵏ⁺¹ φₖ₊₁(Jh) X⁻¹B, k = 0, 1, 2 (n × m each).
    gammas: [DMatrix<f64>; 3],
}

/// Steps a [`StateSpace`] model exactly in modal coordinates.
#[derive(Debug, Clone)]
pub struct ModalSimulator {
    model: StateSpace,
    blocks: Vec<ModalBlock>,
    basis: DMatrix<f64>,
    inverse_basis: DMatrix<f64>,
    /// X⁻¹B.
    modal_input: DMatrix<f64>,
    /// (C X)ᵀ: column i is output row i in modal coordinates.
    modal_output_columns: DMatrix<f64>,
    state: DVector<f64>,
    next_state: DVector<f64>,
    cache: StepSizeCache<ModalStep>,
    /// Every block is 2×2 and they follow each other from offset 0 (a model of oscillating
    /// modes only): the step runs over pairs.
    pairs_only: bool,
    pub condition_number: f64,
}

/// Why a model is stepped densely rather than in modal coordinates.
#[derive(Debug, Clone, PartialEq)]
pub enum NoModalForm {
    Form(ModalFormError),
    IllConditioned { condition_number: f64 },
    /// An output's static gain differs between the coordinates by this much (relative).
    OutputCancellation { relative_difference: f64 },
    Model(DiscretisationError),
}

impl std::fmt::Display for NoModalForm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NoModalForm::Form(e) => e.fmt(f),
            NoModalForm::IllConditioned { condition_number } => {
                write!(f, "modal basis condition number {condition_number:.3e} exceeds {MODAL_CONDITION_LIMIT:.0e}")
            }
            NoModalForm::OutputCancellation { relative_difference } => write!(
                f,
                "an output's static gain differs by {relative_difference:.2e} (relative) in modal coordinates: it cancels there"
            ),
            NoModalForm::Model(e) => e.fmt(f),
        }
    }
}

/// Most input columns the step over pairs adds in its one pass (more go the way of the
/// general block layout: a pass per column).
const DRIVEN_COLUMNS: usize = 4;

/// next = e^{Jh} z + Σ column·value for a state of 2×2 blocks only, in one pass over the
/// pairs (a copy of the loop per number of columns, so that each vectorises); whether
/// every entry of `next` is finite.
fn step_pairs(z: &[f64], next: &mut [f64], transitions: &[[f64; 4]], driven: &[(&[f64], f64)]) -> bool {
    match *driven {
        [] => pairs_with(z, next, transitions, []),
        [a] => pairs_with(z, next, transitions, [a]),
        [a, b] => pairs_with(z, next, transitions, [a, b]),
        [a, b, c] => pairs_with(z, next, transitions, [a, b, c]),
        [a, b, c, d] => pairs_with(z, next, transitions, [a, b, c, d]),
        _ => {
            pairs_with(z, next, transitions, []);
            for &(column, value) in driven {
                add_column(next, column, value);
            }
            all_finite(next)
        }
    }
}

/// [`step_pairs`] with `K` columns: each pair's two entries are summed in the order of the
/// general path (transition, then the columns in turn), so both give the same bits. The
/// finiteness: v − v is +0 (all bits clear) for a finite v and NaN otherwise; the bits are
/// or-ed (an or takes a cycle, an addition's chain three or four).
fn pairs_with<const K: usize>(z: &[f64], next: &mut [f64], transitions: &[[f64; 4]], driven: [(&[f64], f64); K]) -> bool {
    let pairs = next.len() / 2;
    let (z, next, transitions) = (&z[..2 * pairs], &mut next[..2 * pairs], &transitions[..pairs]);
    let (mut columns, mut values): ([&[f64]; K], [f64; K]) = ([&[]; K], [0.0; K]);
    for (k, &(column, value)) in driven.iter().enumerate() {
        (columns[k], values[k]) = (&column[..2 * pairs], value);
    }
    let mut lanes = [0u64; 2];
    for i in 0..pairs {
        let (t, z0, z1) = (&transitions[i], z[2 * i], z[2 * i + 1]);
        let mut x = [t[0] * z0 + t[2] * z1, t[1] * z0 + t[3] * z1];
        for k in 0..K {
            x[0] += columns[k][2 * i] * values[k];
            x[1] += columns[k][2 * i + 1] * values[k];
        }
        next[2 * i] = x[0];
        next[2 * i + 1] = x[1];
        lanes[0] |= (x[0] - x[0]).to_bits();
        lanes[1] |= (x[1] - x[1]).to_bits();
    }
    lanes[0] | lanes[1] == 0
}

/// next = e^{Jh} z block by block (blocks of 1 or 2 states at any offset).
fn step_blocks(blocks: &[ModalBlock], z: &[f64], next: &mut [f64], transitions: &[[f64; 4]]) {
    for (block, t) in blocks.iter().zip(transitions) {
        let o = block.offset;
        if block.size == 1 {
            next[o] = t[0] * z[o];
        } else {
            let (z0, z1) = (z[o], z[o + 1]);
            next[o] = t[0] * z0 + t[2] * z1;
            next[o + 1] = t[1] * z0 + t[3] * z1;
        }
    }
}

/// next += column·value.
fn add_column(next: &mut [f64], column: &[f64], value: f64) {
    for (x, g) in next.iter_mut().zip(column) {
        *x += g * value;
    }
}

/// aᵀb in eight partial sums, four pairs of neighbours (a pair is one SSE2 register):
/// one chain of dependent additions would cost an addition's latency per entry.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (a, b) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f64 = a.remainder().iter().zip(b.remainder()).map(|(x, y)| x * y).sum();
    let mut sums = [[0.0f64; 2]; 4];
    for (a, b) in a.zip(b) {
        for (j, pair) in sums.iter_mut().enumerate() {
            pair[0] += a[2 * j] * b[2 * j];
            pair[1] += a[2 * j + 1] * b[2 * j + 1];
        }
    }
    let lane = |l: usize| (sums[0][l] + sums[1][l]) + (sums[2][l] + sums[3][l]);
    lane(0) + lane(1) + tail
}

/// The cached step map over `step_s`, made per block when new.
#[inline]
fn step_map<'a>(cache: &'a mut StepSizeCache<ModalStep>, blocks: &[ModalBlock], modal_input: &DMatrix<f64>, step_s: f64) -> Result<&'a ModalStep, DiscretisationError> {
    cache.get_or_insert(step_s, || new_step_map(blocks, modal_input, step_s))
}

/// The step map over a step size not in the cache, per block (once per step size: kept out
/// of the step, whose every call looks the cache up).
#[cold]
fn new_step_map(blocks: &[ModalBlock], modal_input: &DMatrix<f64>, step_s: f64) -> Result<ModalStep, DiscretisationError> {
    let (n, m) = modal_input.shape();
    let mut transitions = Vec::with_capacity(blocks.len());
    let mut gammas: [DMatrix<f64>; 3] = [DMatrix::zeros(n, m), DMatrix::zeros(n, m), DMatrix::zeros(n, m)];
    for block in blocks {
        let step = block_step(block, step_s);
        let t = step.transition;
        transitions.push([t[(0, 0)], t[(1, 0)], t[(0, 1)], t[(1, 1)]]);
        for (gamma, weight) in gammas.iter_mut().zip(step.input_weights.iter()) {
            for r in 0..block.size {
                for c in 0..m {
                    gamma[(block.offset + r, c)] = (0..block.size).map(|k| weight[(r, k)] * modal_input[(block.offset + k, c)]).sum();
                }
            }
        }
    }
    let finite = transitions.iter().all(|t| all_finite(t)) && gammas.iter().all(|g| g.iter().all(|v| v.is_finite()));
    if !finite {
        return Err(DiscretisationError::NonFiniteExponential { step_s });
    }
    Ok(ModalStep { transitions, gammas })
}

impl ModalSimulator {
    /// A simulator at x = 0, if the state matrix has a well-conditioned modal form.
    pub fn new(model: StateSpace) -> Result<Self, NoModalForm> {
        Self::in_form(model, modal_form).map_err(|(e, _)| e)
    }

    /// A simulator at x = 0 in the modal form given by the undamped modes of a classically
    /// damped second-order model ([`second_order_modal_form`]: no Schur decomposition);
    /// refused when they do not diagonalise the state matrix.
    pub fn with_second_order_modes(model: StateSpace, modes: &SecondOrderModes) -> Result<Self, NoModalForm> {
        Self::in_form(model, |a| second_order_modal_form(a, modes)).map_err(|(e, _)| e)
    }

    /// A simulator at x = 0 in the modal form `form` finds for the state matrix; refused with
    /// the model handed back (for a caller that then steps it densely, without a copy).
    fn in_form(model: StateSpace, form: impl FnOnce(&DMatrix<f64>) -> Result<ModalForm, ModalFormError>) -> Result<Self, (NoModalForm, StateSpace)> {
        if let Err(e) = model.validate() {
            return Err((NoModalForm::Model(e.into()), model));
        }
        match form(&model.a) {
            Ok(form) => Self::with_form(model, form),
            Err(e) => Err((NoModalForm::Form(e), model)),
        }
    }

    /// A simulator at x = 0 in `form`, if its basis is well conditioned and keeps the static
    /// gains (else the model is handed back).
    fn with_form(model: StateSpace, form: ModalForm) -> Result<Self, (NoModalForm, StateSpace)> {
        if !(form.condition_number <= MODAL_CONDITION_LIMIT) {
            return Err((NoModalForm::IllConditioned { condition_number: form.condition_number }, model));
        }
        let modal_input = modal_input(&form.inverse_basis, &model.b);
        let modal_output_columns = (&model.c * &form.basis).transpose();
        let static_difference = static_gain_difference(&model, &form.blocks, &modal_input, &modal_output_columns);

        if !(static_difference <= STATIC_GAIN_TOLERANCE) {
            return Err((NoModalForm::OutputCancellation { relative_difference: static_difference }, model));
        }
        let n = model.state_count();
        let pairs_only = 2 * form.blocks.len() == n && form.blocks.iter().enumerate().all(|(i, b)| b.size == 2 && b.offset == 2 * i);
        Ok(ModalSimulator {
            model,
            blocks: form.blocks,
            basis: form.basis,
            inverse_basis: form.inverse_basis,
            modal_input,
            modal_output_columns,
            state: DVector::zeros(n),
            next_state: DVector::zeros(n),
            cache: StepSizeCache::default(),
            pairs_only,
            condition_number: form.condition_number,
        })
    }

    pub fn model(&self) -> &StateSpace {
        &self.model
    }


    /// Advance by `step_s` with u(τ) = u₀ + u₁τ + u₂τ²/2 (as [`Simulator::step`]).
    pub fn step(&mut self, u0: &[f64], u1: &[f64], u2: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        let m = self.model.input_count();
        let usual = u0.len() == m && u1.len() == m && u2.len() == m && step_s.is_finite() && step_s > 0.0;
        if !usual && !check_step(u0, u1, u2, m, step_s)? {
            return Ok(());
        }
        self.advance(&[u0, u1, u2], step_s)
    }

    /// Advance by `step_s` with the input held at `u` (as [`Simulator::step_zero_order_hold`]):
    /// [`ModalSimulator::step`] with zero rates, bit for bit, without a pass over the rates (a
    /// master that sets no input derivatives steps so every step).
    pub fn step_zero_order_hold(&mut self, u: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        let m = self.model.input_count();
        let usual = u.len() == m && step_s.is_finite() && step_s > 0.0;
        if !usual && !check_orders(&[u], m, step_s)? {
            return Ok(());
        }
        self.advance(&[u], step_s)
    }

    /// The step over `step_s` (positive, finite) with the input terms of `orders`: u₀, then
    /// u₁ and u₂ where given (each of the model's input count).
    #[inline]
    fn advance(&mut self, orders: &[&[f64]], step_s: f64) -> Result<(), DiscretisationError> {
        let map = step_map(&mut self.cache, &self.blocks, &self.modal_input, step_s)?;
        let n = self.state.len();
        // The columns of the inputs not at zero, in the order Γ̃₀, Γ̃₁, Γ̃₂ and by input: a
        // master that drives one input pays for one column. The same pass sees whether every
        // input is finite (v − v is +0 for a finite v).
        let mut driven: [(&[f64], f64); DRIVEN_COLUMNS] = [(&[], 0.0); DRIVEN_COLUMNS];
        let (mut count, mut total, mut bits) = (0, 0, 0u64);
        for (gamma, u) in map.gammas.iter().zip(orders) {
            for (j, &value) in u.iter().enumerate() {
                bits |= (value - value).to_bits();
                if value != 0.0 {
                    if count < DRIVEN_COLUMNS {
                        driven[count] = (&gamma.as_slice()[j * n..(j + 1) * n], value);
                        count += 1;
                    }
                    total += 1;
                }
            }
        }
        if bits != 0 {
            // An input is not finite: the check names it.
            let named = check_orders(orders, self.model.input_count(), step_s).err();
            return Err(named.unwrap_or(DiscretisationError::NonFiniteInput { argument: "input", index: 0 }));
        }
        let (z, next) = (self.state.as_slice(), self.next_state.as_mut_slice());
        let finite = if self.pairs_only && total == count {
            step_pairs(z, next, &map.transitions, &driven[..count])
        } else {
            step_blocks(&self.blocks, z, next, &map.transitions);
            for (gamma, u) in map.gammas.iter().zip(orders) {
                for (j, &value) in u.iter().enumerate() {
                    if value != 0.0 {
                        add_column(next, &gamma.as_slice()[j * n..(j + 1) * n], value);
                    }
                }
            }
            all_finite(next)
        };
        if !finite {
            return Err(DiscretisationError::NonFiniteExponential { step_s });
        }
        std::mem::swap(&mut self.state, &mut self.next_state);
        Ok(())
    }

    /// x += Γ₁[:, input]·slope over a step of `step_s` (as [`Simulator::add_input_ramp`]).
    pub fn add_input_ramp(&mut self, input: usize, slope: f64, step_s: f64) -> Result<(), DiscretisationError> {
        if !check_ramp(input, slope, self.model.input_count(), step_s)? {
            return Ok(());
        }
        let map = step_map(&mut self.cache, &self.blocks, &self.modal_input, step_s)?;
        self.state.axpy(slope, &map.gammas[1].column(input), 1.0);
        Ok(())
    }

    /// Output `row`: y₀ + (CX)z + D u for that row only (n + m multiply-adds).
    pub fn output_row(&self, row: usize, u: &[f64]) -> f64 {
        let n = self.state.len();
        let column = &self.modal_output_columns.as_slice()[row * n..(row + 1) * n];
        output_row_value(&self.model, row, dot(column, self.state.as_slice()), u)
    }

    /// All outputs y = y₀ + C x + D u into `y` (no allocation).
    pub fn output_into(&self, u: &[f64], y: &mut [f64]) -> Result<(), DiscretisationError> {
        let (m, p) = (self.model.input_count(), self.model.output_count());
        check_input("input", u, m)?;
        if y.len() != p {
            return Err(DiscretisationError::InvalidState(format!("output buffer has {} entries, the model has {p} outputs", y.len())));
        }
        for (row, value) in y.iter_mut().enumerate() {
            *value = self.output_row(row, u);
        }
        Ok(())
    }

    /// A row vector r of the physical state as seen in modal coordinates (rᵀX), for
    /// [`ModalSimulator::observe`].
    pub fn observer(&self, row: &DVector<f64>) -> DVector<f64> {
        self.basis.tr_mul(row)
    }

    /// rᵀx for an [`ModalSimulator::observer`] of r.
    pub fn observe(&self, observer: &DVector<f64>) -> f64 {
        observer.dot(&self.state)
    }

    /// The physical state x = Xz.
    pub fn physical_state(&self) -> DVector<f64> {
        &self.basis * &self.state
    }

    /// [x; z]: the physical state and the modal one (restored bit-exactly by `set_state`).
    pub fn state(&self) -> Vec<f64> {
        let mut out = self.physical_state().as_slice().to_vec();
        out.extend_from_slice(self.state.as_slice());
        out
    }

    /// Restore x (n entries) or [x; z] (2n entries, z used when Xz reproduces x).
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), DiscretisationError> {
        let n = self.state.len();
        if state.len() != n && state.len() != 2 * n {
            return Err(DiscretisationError::InvalidState(format!("{} entries, the model has {n} states", state.len())));
        }
        if let Some(i) = state.iter().position(|v| !v.is_finite()) {
            return Err(DiscretisationError::InvalidState(format!("entry {i} is NaN or infinite")));
        }
        let x = DVector::from_column_slice(&state[..n]);
        if state.len() == 2 * n {
            let z = DVector::from_column_slice(&state[n..]);
            let scale = x.amax().max(z.amax() * self.basis.amax()).max(f64::MIN_POSITIVE);
            if (&self.basis * &z - &x).amax() <= 1e-9 * scale {
                self.state.copy_from(&z);
                return Ok(());
            }
        }
        self.state = &self.inverse_basis * x;
        Ok(())
    }

    /// Number of cached step maps (for tests and diagnostics).
    pub fn cached_step_sizes(&self) -> Vec<f64> {
        self.cache.step_sizes()
    }
}

/// y₀ + (C x) + D u of one output row, given its state term C x (in either coordinates).
fn output_row_value(model: &StateSpace, row: usize, state_term: f64, u: &[f64]) -> f64 {
    let feedthrough: f64 = (0..model.d.ncols()).map(|j| model.d[(row, j)] * u[j]).sum();
    model.output_offset[row] + state_term + feedthrough
}

/// Output `row` of a dense simulator; out of line, so that the modal row (a master's every
/// read) does not pay for the frame the dense one needs.
#[inline(never)]
fn dense_output_row(simulator: &Simulator, row: usize, u: &[f64]) -> f64 {
    output_row_value(simulator.model(), row, simulator.model().c.row(row).transpose().dot(simulator.state()), u)
}

/// How a linear model is stepped: in modal coordinates where its basis is well
/// conditioned, densely otherwise.
#[derive(Debug, Clone)]
pub enum ExactStepper {
    Modal(Box<ModalSimulator>),
    Dense(Simulator),
}

impl ExactStepper {
    /// Modal where possible, dense otherwise.
    pub fn new(model: StateSpace) -> Result<Self, DiscretisationError> {
        Self::modal_or_dense(ModalSimulator::in_form(model, modal_form))
    }

    /// Modal in the form given by `modes` where they diagonalise the state matrix (see
    /// [`ModalSimulator::with_second_order_modes`]), else as [`ExactStepper::new`].
    pub fn with_modes(model: StateSpace, modes: Option<&SecondOrderModes>) -> Result<Self, DiscretisationError> {
        let Some(modes) = modes else { return Self::new(model) };
        match ModalSimulator::in_form(model, |a| second_order_modal_form(a, modes)) {
            Ok(modal) => Ok(ExactStepper::Modal(Box::new(modal))),
            Err((NoModalForm::Model(e), _)) => Err(e),
            Err((_, model)) => Self::new(model),
        }
    }

    /// The modal simulator, or the dense one for the model it handed back.
    fn modal_or_dense(modal: Result<ModalSimulator, (NoModalForm, StateSpace)>) -> Result<Self, DiscretisationError> {
        match modal {
            Ok(modal) => Ok(ExactStepper::Modal(Box::new(modal))),
            Err((NoModalForm::Model(e), _)) => Err(e),
            Err((_, model)) => Ok(ExactStepper::Dense(Simulator::new(model)?)),
        }
    }

    /// Always the dense path (the reference the modal one is checked against).
    pub fn dense(model: StateSpace) -> Result<Self, DiscretisationError> {
        Ok(ExactStepper::Dense(Simulator::new(model)?))
    }

    pub fn is_modal(&self) -> bool {
        matches!(self, ExactStepper::Modal(_))
    }

    pub fn model(&self) -> &StateSpace {
        match self {
            ExactStepper::Modal(s) => s.model(),
            ExactStepper::Dense(s) => s.model(),
        }
    }

    #[inline]
    pub fn step(&mut self, u0: &[f64], u1: &[f64], u2: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        match self {
            ExactStepper::Modal(s) => s.step(u0, u1, u2, step_s),
            ExactStepper::Dense(s) => s.step(u0, u1, u2, step_s),
        }
    }

    /// [`ExactStepper::step`] with zero rates (the input held at `u`).
    pub fn step_zero_order_hold(&mut self, u: &[f64], step_s: f64) -> Result<(), DiscretisationError> {
        match self {
            ExactStepper::Modal(s) => s.step_zero_order_hold(u, step_s),
            ExactStepper::Dense(s) => s.step_zero_order_hold(u, step_s),
        }
    }

    pub fn add_input_ramp(&mut self, input: usize, slope: f64, step_s: f64) -> Result<(), DiscretisationError> {
        match self {
            ExactStepper::Modal(s) => s.add_input_ramp(input, slope, step_s),
            ExactStepper::Dense(s) => s.add_input_ramp(input, slope, step_s),
        }
    }

    pub fn output_into(&self, u: &[f64], y: &mut [f64]) -> Result<(), DiscretisationError> {
        match self {
            ExactStepper::Modal(s) => s.output_into(u, y),
            ExactStepper::Dense(s) => s.output_into(u, y),
        }
    }

    /// One output row; `u` must have the model's input count (checked by the caller).
    #[inline]
    pub fn output_row(&self, row: usize, u: &[f64]) -> f64 {
        match self {
            ExactStepper::Modal(s) => s.output_row(row, u),
            ExactStepper::Dense(s) => dense_output_row(s, row, u),
        }
    }

    pub fn observer(&self, row: &DVector<f64>) -> DVector<f64> {
        match self {
            ExactStepper::Modal(s) => s.observer(row),
            ExactStepper::Dense(_) => row.clone(),
        }
    }

    pub fn observe(&self, observer: &DVector<f64>) -> f64 {
        match self {
            ExactStepper::Modal(s) => s.observe(observer),
            ExactStepper::Dense(s) => observer.dot(s.state()),
        }
    }

    /// The physical state x.
    pub fn physical_state(&self) -> DVector<f64> {
        match self {
            ExactStepper::Modal(s) => s.physical_state(),
            ExactStepper::Dense(s) => s.state().clone(),
        }
    }

    /// The state for a snapshot (see [`ModalSimulator::state`]).
    pub fn state(&self) -> Vec<f64> {
        match self {
            ExactStepper::Modal(s) => s.state(),
            ExactStepper::Dense(s) => s.state().as_slice().to_vec(),
        }
    }

    pub fn set_state(&mut self, state: &[f64]) -> Result<(), DiscretisationError> {
        match self {
            ExactStepper::Modal(s) => s.set_state(state),
            ExactStepper::Dense(s) => {
                let n = s.state().len();
                s.set_state(if state.len() == 2 * n { &state[..n] } else { state })
            }
        }
    }
}
