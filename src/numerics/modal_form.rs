//! The real block-diagonal (modal) form of a state matrix, A = X J X⁻¹, and the exact
//! discretisation in it, closed-form per block.
//!
//! J holds 1×1 blocks (real modes) and 2×2 blocks (complex pairs, or a pair of close real
//! modes that the Schur form keeps together). X comes from the real Schur form A = Q T Qᵀ
//! (Q orthogonal) and the block eigenvectors of T: T Y = Y J with Y block upper
//! triangular, its diagonal blocks the identity, found block by block from the small
//! Sylvester equations Tᵢᵢ Yᵢⱼ − Yᵢⱼ Tⱼⱼ = −Σₖ Tᵢₖ Yₖⱼ (Bavely & Stewart's
//! block-diagonalisation without reordering); each block column is scaled to unit norm.
//! The Schur form is taken of the balanced matrix D⁻¹AD (D powers of two), so X = D Q Y;
//! Q Y is as well conditioned as the eigenvalue separation allows: its 1-norm
//! condition number is reported, and a caller falls back to the dense path above a limit.
//!
//! Per block the step map of ẋ = Jx + Bu for an input u₀ + u₁τ + u₂τ²/2 is
//!
//!   e^{Jh}, Γ₀ = h φ₁(Jh) B, Γ₁ = h² φ₂(Jh) B, Γ₂ = h³ φ₃(Jh) B,
//!   φ₀(z) = eᶻ, φ_{k+1}(z) = (φ_k(z) − 1/k!)/z,
//!
//! (the same Φ, Γ₀, Γ₁, Γ₂ as the augmented matrix exponential of
//! [`crate::numerics::discretisation`]). A function of a 2×2 block with eigenvalues λ₁, λ₂
//! is f(J) = α I + β J with α + βλᵢ = f(λᵢ): for a complex pair λ = σ ± iω,
//! β = Im f(λ)/ω and α = Re f(λ) − βσ. Close real eigenvalues (a divided difference that
//! would cancel) take the 8×8 augmented exponential of the block instead.

use super::balancing::{balanced, balancing_scales};
use nalgebra::{Complex, DMatrix, Matrix2};

/// Why a state matrix has no usable modal form.
#[derive(Debug, Clone, PartialEq)]
pub enum ModalFormError {
    /// The matrix is empty, not square, or holds NaN/Inf.
    Shape(String),
    /// The real Schur iteration did not converge.
    SchurNotConverged,
    /// Two diagonal blocks share an eigenvalue (a defective or repeated mode).
    RepeatedEigenvalue { block: usize },
    /// The given modes are not those of the state matrix (A X v ≠ X J v on a probe v).
    NotTheseModes { relative_residual: f64 },
}

impl std::fmt::Display for ModalFormError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModalFormError::Shape(message) => write!(f, "modal form: {message}"),
            ModalFormError::SchurNotConverged => f.write_str("modal form: the real Schur iteration did not converge"),
            ModalFormError::RepeatedEigenvalue { block } => {
                write!(f, "modal form: block {block} repeats an eigenvalue of another block (not diagonalisable here)")
            }
            ModalFormError::NotTheseModes { relative_residual } => {
                write!(f, "modal form: the second-order modes do not diagonalise the state matrix (relative residual {relative_residual:.2e})")
            }
        }
    }
}

impl std::error::Error for ModalFormError {}

/// One diagonal block of J: rows/columns `offset..offset + size` (size 1 or 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalBlock {
    pub offset: usize,
    pub size: usize,
    /// The block (a 1×1 block uses entry (0, 0) only).
    pub matrix: Matrix2<f64>,
}

/// A = X J X⁻¹ with J block diagonal, X = D Q Y (D the balancing scales).
#[derive(Debug, Clone)]
pub struct ModalForm {
    pub blocks: Vec<ModalBlock>,
    /// X: physical state = X · modal state.
    pub basis: DMatrix<f64>,
    /// X⁻¹.
    pub inverse_basis: DMatrix<f64>,
    /// ‖QY‖₁ ‖(QY)⁻¹‖₁ (the balancing D is exact).
    pub condition_number: f64,
}

/// Subdiagonal entries of the Schur form at or below this (relative to ‖T‖) end a block.
const SUBDIAGONAL_TOLERANCE: f64 = 1e-14;

fn diagonal_blocks(t: &DMatrix<f64>) -> Vec<ModalBlock> {
    let n = t.nrows();
    let scale = t.amax().max(f64::MIN_POSITIVE);
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < n {
        let size = if i + 1 < n && t[(i + 1, i)].abs() > SUBDIAGONAL_TOLERANCE * scale { 2 } else { 1 };
        let mut matrix = Matrix2::zeros();
        for r in 0..size {
            for c in 0..size {
                matrix[(r, c)] = t[(i + r, i + c)];
            }
        }
        blocks.push(ModalBlock { offset: i, size, matrix });
        i += size;
    }
    blocks
}

/// Solves Tᵢᵢ Y − Y Tⱼⱼ = R for the p×q block Y (p, q ≤ 2), written into `y` at (row, col).
fn solve_sylvester(ti: &ModalBlock, tj: &ModalBlock, rhs: &[f64; 4], block: usize) -> Result<[f64; 4], ModalFormError> {
    let (p, q) = (ti.size, tj.size);
    let size = p * q;
    // Column-major vec(Y): (I_q ⊗ Tᵢᵢ − Tⱼⱼᵀ ⊗ I_p) vec(Y) = vec(R).
    let mut m = DMatrix::<f64>::zeros(size, size);
    for c in 0..q {
        for r in 0..p {
            let row = c * p + r;
            for k in 0..p {
                m[(row, c * p + k)] += ti.matrix[(r, k)];
            }
            for k in 0..q {
                m[(row, k * p + r)] -= tj.matrix[(k, c)];
            }
        }
    }
    let scale = ti.matrix.amax().max(tj.matrix.amax()).max(f64::MIN_POSITIVE);
    let lu = m.lu();
    let solution = lu.solve(&DMatrix::from_column_slice(size, 1, &rhs[..size])).ok_or(ModalFormError::RepeatedEigenvalue { block })?;
    let determinant_scale = lu_pivot_ratio(&lu, scale);
    if determinant_scale < 1e-13 || solution.iter().any(|v| !v.is_finite()) {
        return Err(ModalFormError::RepeatedEigenvalue { block });
    }
    let mut out = [0.0; 4];
    out[..size].copy_from_slice(solution.as_slice());
    Ok(out)
}

/// Smallest |pivot| of the LU factors relative to the blocks' scale: how far the two blocks'
/// eigenvalues are apart, relatively.
fn lu_pivot_ratio(lu: &nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>, scale: f64) -> f64 {
    let u = lu.u();
    (0..u.nrows()).map(|i| u[(i, i)].abs()).fold(f64::INFINITY, f64::min) / scale
}

/// Y with T Y = Y J, block column by block column, bottom-up within each column.
fn block_eigenvectors(t: &DMatrix<f64>, blocks: &[ModalBlock]) -> Result<DMatrix<f64>, ModalFormError> {
    let n = t.nrows();
    let mut y = DMatrix::<f64>::identity(n, n);
    for (j, bj) in blocks.iter().enumerate() {
        for i in (0..j).rev() {
            let bi = &blocks[i];
            // R = −Σ_{k=i+1..j} Tᵢₖ Yₖⱼ (rows of block i, columns of block j).
            let mut rhs = [0.0; 4];
            for c in 0..bj.size {
                for r in 0..bi.size {
                    let row = bi.offset + r;
                    let mut sum = 0.0;
                    for k in (bi.offset + bi.size)..(bj.offset + bj.size) {
                        sum += t[(row, k)] * y[(k, bj.offset + c)];
                    }
                    rhs[c * bi.size + r] = -sum;
                }
            }
            let solution = solve_sylvester(bi, bj, &rhs, j)?;
            for c in 0..bj.size {
                for r in 0..bi.size {
                    y[(bi.offset + r, bj.offset + c)] = solution[c * bi.size + r];
                }
            }
        }
    }
    Ok(y)
}

/// ‖m‖₁, the largest column sum of magnitudes (the condition numbers of the modal bases).
pub(crate) fn one_norm(m: &DMatrix<f64>) -> f64 {
    m.column_iter().map(|c| c.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// The modal form of `a` (see the module documentation).
pub fn modal_form(a: &DMatrix<f64>) -> Result<ModalForm, ModalFormError> {
    if a.is_empty() || !a.is_square() {
        return Err(ModalFormError::Shape(format!("state matrix is {}×{}, expected square and non-empty", a.nrows(), a.ncols())));
    }
    if a.iter().any(|v| !v.is_finite()) {
        return Err(ModalFormError::Shape("state matrix holds NaN or Inf".into()));
    }
    let scales = balancing_scales(a);
    let schur = nalgebra::Schur::try_new(balanced(a, &scales), f64::EPSILON, 10_000).ok_or(ModalFormError::SchurNotConverged)?;
    let (q, t) = schur.unpack();
    let blocks = diagonal_blocks(&t);
    let mut y = block_eigenvectors(&t, &blocks)?;
    // Unit-norm block columns (J is unchanged by a scalar per block column).
    for b in &blocks {
        let norm = y.columns(b.offset, b.size).norm() / (b.size as f64).sqrt();
        y.columns_mut(b.offset, b.size).unscale_mut(norm);
    }
    // A = D (Q Y) J (Q Y)⁻¹ D⁻¹. Y's diagonal blocks are scaled identities, so Y is upper
    // triangular in the scalar sense.
    let mut basis = &q * &y;
    let y_inverse = y.clone().solve_upper_triangular(&DMatrix::identity(y.nrows(), y.nrows())).ok_or(ModalFormError::RepeatedEigenvalue { block: 0 })?;
    let mut inverse_basis = y_inverse * q.transpose();
    // Conditioning of the balanced basis: the power-of-two scaling D costs no accuracy.
    let condition_number = one_norm(&basis) * one_norm(&inverse_basis);
    for (i, &d) in scales.iter().enumerate() {
        basis.row_mut(i).scale_mut(d);
        inverse_basis.column_mut(i).unscale_mut(d);
    }
    if !condition_number.is_finite() {
        return Err(ModalFormError::RepeatedEigenvalue { block: 0 });
    }
    Ok(ModalForm { blocks, basis, inverse_basis, condition_number })
}

/// φ₀..φ₃ of a complex argument: for |z| < 1 the Taylor series of φ₃, Σ z^j / (j + 3)!, and
/// the recurrence φₖ = z φₖ₊₁ + 1/k! down to φ₀ (each step multiplies by |z| < 1: stable);
/// above, the recurrence φₖ₊₁ = (φₖ − 1/k!) / z up from e^z.
fn phi_functions(z: Complex<f64>) -> [Complex<f64>; 4] {
    if z.norm_sqr() < 1.0 {
        let mut term = Complex::new(1.0 / 6.0, 0.0);
        let mut phi3 = term;
        for j in 1..30 {
            term *= z / (j + 3) as f64;
            phi3 += term;
            if term.norm_sqr() <= 1e-36 * phi3.norm_sqr() {
                break;
            }
        }
        let phi2 = z * phi3 + 0.5;
        let phi1 = z * phi2 + 1.0;
        [z * phi1 + 1.0, phi1, phi2, phi3]
    } else {
        let e = z.exp();
        let p1 = (e - 1.0) / z;
        let p2 = (p1 - 1.0) / z;
        let p3 = (p2 - 0.5) / z;
        [e, p1, p2, p3]
    }
}

/// e^{Jh} and h φ₁(Jh), h² φ₂(Jh), h³ φ₃(Jh) of one block.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlockStep {
    pub transition: Matrix2<f64>,
    /// hᵏ⁺¹ φₖ₊₁(Jh), k = 0, 1, 2: multiply the block's rows of X⁻¹B.
    pub input_weights: [Matrix2<f64>; 3],
}

/// Real eigenvalues closer than this (relative to the larger, or to 1/h) go the
/// augmented-exponential way: their divided difference would cancel.
const CLOSE_REAL_EIGENVALUES: f64 = 1e-3;

/// The step map of one block over `step_s` (see the module documentation).
pub fn block_step(block: &ModalBlock, step_s: f64) -> BlockStep {
    let h = step_s;
    let scales = [1.0, h, h * h, h * h * h];
    if block.size == 1 {
        let phi = phi_functions(Complex::new(block.matrix[(0, 0)] * h, 0.0));
        let at = |k: usize| Matrix2::new(scales[k] * phi[k].re, 0.0, 0.0, 0.0);
        return BlockStep { transition: at(0), input_weights: [at(1), at(2), at(3)] };
    }
    let m = block.matrix;
    let (trace, det) = (m.trace(), m.determinant());
    let discriminant = trace * trace / 4.0 - det;
    let mean = trace / 2.0;
    if discriminant < 0.0 {
        let omega = (-discriminant).sqrt();
        let phi = phi_functions(Complex::new(mean * h, omega * h));
        let at = |k: usize| {
            // f(Jh) = α I + β Jh with f = φₖ at λh = (σ + iω)h.
            let beta = phi[k].im / (omega * h);
            let alpha = phi[k].re - beta * mean * h;
            (Matrix2::identity() * alpha + m * (beta * h)) * scales[k]
        };
        return BlockStep { transition: at(0), input_weights: [at(1), at(2), at(3)] };
    }
    let root = discriminant.sqrt();
    let (l1, l2) = (mean + root, mean - root);
    if (l1 - l2).abs() <= CLOSE_REAL_EIGENVALUES * l1.abs().max(l2.abs()).max(1.0 / h) {
        return augmented_block_step(&m, h);
    }
    let (p1, p2) = (phi_functions(Complex::new(l1 * h, 0.0)), phi_functions(Complex::new(l2 * h, 0.0)));
    let at = |k: usize| {
        let beta = (p1[k].re - p2[k].re) / ((l1 - l2) * h);
        let alpha = p1[k].re - beta * l1 * h;
        (Matrix2::identity() * alpha + m * (beta * h)) * scales[k]
    };
    BlockStep { transition: at(0), input_weights: [at(1), at(2), at(3)] }
}

/// A 2×2 block with close real eigenvalues: the top block row of exp of
/// [[J, I, 0, 0], [0, 0, I, 0], [0, 0, 0, I], [0, 0, 0, 0]]·h.
fn augmented_block_step(m: &Matrix2<f64>, h: f64) -> BlockStep {
    let mut z = DMatrix::<f64>::zeros(8, 8);
    for r in 0..2 {
        for c in 0..2 {
            z[(r, c)] = m[(r, c)] * h;
        }
        z[(r, 2 + r)] = h;
        z[(2 + r, 4 + r)] = h;
        z[(4 + r, 6 + r)] = h;
    }
    let e = z.exp();
    let at = |k: usize| Matrix2::new(e[(0, 2 * k)], e[(0, 2 * k + 1)], e[(1, 2 * k)], e[(1, 2 * k + 1)]);
    // The augmented generator's input columns are scaled by h, so its blocks already hold the
    // hᵏ⁺¹ factors.
    BlockStep { transition: at(0), input_weights: [at(1), at(2), at(3)] }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::discretisation::discretise;

    /// A damped chain of masses (complex pairs), a first-order lag (a real mode), and a pair of
    /// close real modes (an overdamped oscillator near critical damping).
    fn test_matrix() -> DMatrix<f64> {
        let n = 9;
        let mut a = DMatrix::<f64>::zeros(n, n);
        let (k, c) = ([4.0e4, 9.0e3, 2.5e5], [60.0, 20.0, 300.0]);
        // Three masses on springs: states (x₁, x₂, x₃, v₁, v₂, v₃), unit masses.
        for i in 0..3 {
            a[(i, 3 + i)] = 1.0;
            a[(3 + i, i)] -= k[i];
            a[(3 + i, 3 + i)] -= c[i];
            if i > 0 {
                a[(3 + i, i - 1)] += k[i];
                a[(3 + i - 1, i)] += k[i];
                a[(3 + i - 1, i - 1)] -= k[i];
                a[(3 + i, 3 + i - 1)] += c[i];
                a[(3 + i - 1, 3 + i)] += c[i];
                a[(3 + i - 1, 3 + i - 1)] -= c[i];
            }
        }
        a[(6, 6)] = -35.0;
        a[(6, 0)] = 10.0;
        // ẍ + 2ζω ẋ + ω² x with ζ = 1.02: two real modes 20 % apart.
        let (w, zeta) = (50.0, 1.02);
        a[(7, 8)] = 1.0;
        a[(8, 7)] = -w * w;
        a[(8, 8)] = -2.0 * zeta * w;
        a[(8, 2)] = 3.0;
        a
    }

    #[test]
    fn reproduces_the_matrix_and_its_exact_discretisation() {
        let a = test_matrix();
        let form = modal_form(&a).unwrap();
        let mut j = DMatrix::<f64>::zeros(a.nrows(), a.nrows());
        for b in &form.blocks {
            for r in 0..b.size {
                for c in 0..b.size {
                    j[(b.offset + r, b.offset + c)] = b.matrix[(r, c)];
                }
            }
        }
        // In the balanced coordinates, where the Schur form's backward error is ε‖D⁻¹AD‖.
        let scales = balancing_scales(&a);
        let rebuilt = balanced(&(&form.basis * &j * &form.inverse_basis), &scales);
        let target = balanced(&a, &scales);
        let error = (&rebuilt - &target).amax() / target.amax();
        assert!(error < 1e-13, "D⁻¹AD = D⁻¹XJX⁻¹D to {error:e}");
        assert!(form.condition_number < 1e4, "condition {:e}", form.condition_number);
        let b = DMatrix::from_fn(a.nrows(), 2, |r, c| ((r + 3 * c) as f64 * 0.37).sin());
        let modal_b = &form.inverse_basis * &b;
        for h in [1e-4, 1e-3, 1e-2, 0.3] {
            let dense = discretise(&a, &b, h).unwrap();
            let mut phi = DMatrix::<f64>::zeros(a.nrows(), a.nrows());
            let mut gammas = [DMatrix::<f64>::zeros(a.nrows(), 2), DMatrix::zeros(a.nrows(), 2), DMatrix::zeros(a.nrows(), 2)];
            for block in &form.blocks {
                let step = block_step(block, h);
                let (o, s) = (block.offset, block.size);
                for r in 0..s {
                    for c in 0..s {
                        phi[(o + r, o + c)] = step.transition[(r, c)];
                    }
                }
                for (g, w) in gammas.iter_mut().zip(step.input_weights.iter()) {
                    for r in 0..s {
                        for col in 0..2 {
                            g[(o + r, col)] = (0..s).map(|k| w[(r, k)] * modal_b[(o + k, col)]).sum();
                        }
                    }
                }
            }
            let phi_physical = &form.basis * &phi * &form.inverse_basis;
            let close = |x: &DMatrix<f64>, y: &DMatrix<f64>, what: &str| {
                // Either path has eigenvalues with a backward error δλ ≈ ε‖A‖ (here ‖A‖ ≈ 5e5
                // 1/s): a relative difference of about δλ·h in e^{λh}.
                let error = (x - y).amax() / y.amax();
                let tolerance = 2e-12 * (1.0 + h / 1e-3);
                eprintln!("{what} at h = {h}: relative difference {error:.2e}");
                assert!(error < tolerance, "{what} at h = {h}: relative error {error:e}");
            };
            close(&phi_physical, &dense.phi, "Φ");
            close(&(&form.basis * &gammas[0]), &dense.gamma0, "Γ₀");
            close(&(&form.basis * &gammas[1]), &dense.gamma1, "Γ₁");
            close(&(&form.basis * &gammas[2]), &dense.gamma2, "Γ₂");
        }
    }

    #[test]
    fn a_defective_matrix_is_refused() {
        // A Jordan block: one eigenvalue twice, one eigenvector.
        let a = DMatrix::from_row_slice(3, 3, &[-2.0, 1.0, 0.0, 0.0, -2.0, 0.0, 0.0, 0.0, -5.0]);
        match modal_form(&a) {
            Err(ModalFormError::RepeatedEigenvalue { .. }) => {}
            Ok(form) => assert!(form.condition_number > 1e8 || form.blocks.iter().any(|b| b.size == 2), "{form:?}"),
            Err(e) => panic!("{e}"),
        }
        assert!(modal_form(&DMatrix::from_element(2, 2, f64::NAN)).is_err());
        assert!(modal_form(&DMatrix::zeros(2, 3)).is_err());
    }
}
