//! Undamped modes of M q̈ + K q = 0 and the modal damping matrix.
//!
//! The generalised symmetric eigenproblem K φ = ω² M φ is reduced to a standard one with
//! the Cholesky factor of M (M = L Lᵀ): (L⁻¹ K L⁻ᵀ) v = ω² v, φ = L⁻ᵀ v. This keeps the
//! problem symmetric, so the eigenvalues are real and the shapes come out M-orthonormal
//! (ΦᵀMΦ = I) without a separate normalisation pass.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use std::f64::consts::PI;

/// Why a modal analysis could not be done.
#[derive(Debug, Clone, PartialEq)]
pub enum ModalError {
    /// Matrices are empty, not square, of different sizes, or contain NaN/Inf.
    Shape(String),
    /// The named matrix is not symmetric (relative asymmetry given).
    NotSymmetric { matrix: &'static str, relative_asymmetry: f64 },
    /// The mass matrix has no Cholesky factor.
    MassNotPositiveDefinite,
    /// An eigenvalue ω² of the stiffness is negative beyond roundoff: the system is unstable.
    NegativeStiffness { mode_index: usize, eigenvalue_rad2_per_s2: f64 },
    /// Lengths of shapes, frequencies and damping ratios disagree, or a ratio is invalid.
    DampingInput(String),
}

impl std::fmt::Display for ModalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModalError::Shape(message) => write!(f, "modal analysis: {message}"),
            ModalError::NotSymmetric { matrix, relative_asymmetry } => {
                write!(f, "modal analysis: {matrix} matrix is not symmetric (relative asymmetry {relative_asymmetry:.3e})")
            }
            ModalError::MassNotPositiveDefinite => f.write_str("modal analysis: mass matrix is not positive definite"),
            ModalError::NegativeStiffness { mode_index, eigenvalue_rad2_per_s2 } => write!(
                f,
                "modal analysis: mode {mode_index} has negative ω² = {eigenvalue_rad2_per_s2:.6e} rad²/s² (unstable stiffness)"
            ),
            ModalError::DampingInput(message) => write!(f, "modal damping: {message}"),
        }
    }
}

impl std::error::Error for ModalError {}

/// Undamped modes, ascending in frequency.
#[derive(Debug, Clone)]
pub struct UndampedModes {
    /// ωᵢ [rad/s], ascending.
    pub angular_frequencies_rad_s: Vec<f64>,
    /// fᵢ = ωᵢ / 2π [Hz].
    pub natural_frequencies_hz: Vec<f64>,
    /// Mass-normalised shapes as columns (ΦᵀMΦ = I, ΦᵀKΦ = diag(ωᵢ²)). Each column's
    /// largest-magnitude entry is positive, so the signs are reproducible.
    pub shapes: DMatrix<f64>,
}

impl UndampedModes {
    pub fn len(&self) -> usize {
        self.angular_frequencies_rad_s.len()
    }

    pub fn is_empty(&self) -> bool {
        self.angular_frequencies_rad_s.is_empty()
    }

    /// Shape of mode `i` (0-based) as a column vector.
    pub fn shape(&self, i: usize) -> DVector<f64> {
        self.shapes.column(i).into_owned()
    }
}

/// Relative tolerance for symmetry of M and K (assembly roundoff is far below this).
const SYMMETRY_TOLERANCE: f64 = 1e-9;
/// Eigenvalues ω² above −this·max|ω²| are roundoff of a zero (rigid-body) mode and clamped to 0.
const NEGATIVE_EIGENVALUE_TOLERANCE: f64 = 1e-10;

fn relative_asymmetry(a: &DMatrix<f64>) -> f64 {
    let scale = a.amax();
    if scale == 0.0 {
        return 0.0;
    }
    // max |a_ij − a_ji| over the pairs, without forming Aᵀ.
    let n = a.nrows();
    let mut largest = 0.0f64;
    for j in 0..n {
        for i in 0..j {
            largest = largest.max((a[(i, j)] - a[(j, i)]).abs());
        }
    }
    largest / scale
}

fn check_square(name: &'static str, a: &DMatrix<f64>) -> Result<(), ModalError> {
    if a.is_empty() || !a.is_square() {
        return Err(ModalError::Shape(format!("{name} matrix is {}×{}, expected square and non-empty", a.nrows(), a.ncols())));
    }
    if a.iter().any(|v| !v.is_finite()) {
        return Err(ModalError::Shape(format!("{name} matrix contains NaN or Inf")));
    }
    let asym = relative_asymmetry(a);
    if asym > SYMMETRY_TOLERANCE {
        return Err(ModalError::NotSymmetric { matrix: name, relative_asymmetry: asym });
    }
    Ok(())
}

/// Refuses a mass-side matrix (`what`) of another size than the stiffness.
fn check_same_size(what: &str, mass_side: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<(), ModalError> {
    if mass_side.shape() == stiffness.shape() {
        return Ok(());
    }
    let ((r, c), (sr, sc)) = (mass_side.shape(), stiffness.shape());
    Err(ModalError::Shape(format!("{what} is {r}×{c} but stiffness is {sr}×{sc}")))
}

/// How the generalised eigenproblem is reduced to a standard one with the Cholesky factor L
/// of M. Both give the same modes to roundoff (for SeatedHuman: natural frequencies within
/// 5e-11 relative, the modal damping matrix within 3e-13 of its largest entry); they differ
/// in the last bits, so a model keeps the one its reference outputs were computed with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reduction {
    /// L⁻¹ K L⁻ᵀ by two triangular solves, on the symmetrised M and K; φ = L⁻ᵀ v by a
    /// triangular solve. The better-conditioned form, and the default.
    TriangularSolves,
    /// L⁻¹ formed explicitly: L⁻¹ K L⁻ᵀ and φ = L⁻ᵀ v as products, on M and K as given (the
    /// form SeatedHuman's reference outputs were computed with).
    ExplicitInverseFactor,
}

/// Undamped modes of M q̈ + K q = 0 for symmetric positive-definite `mass` and symmetric
/// positive-semidefinite `stiffness`.
pub fn undamped_modes(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<UndampedModes, ModalError> {
    undamped_modes_by(mass, stiffness, Reduction::TriangularSolves)
}

/// [`undamped_modes`] with a chosen [`Reduction`].
pub fn undamped_modes_by(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>, reduction: Reduction) -> Result<UndampedModes, ModalError> {
    check_square("mass", mass)?;
    check_square("stiffness", stiffness)?;
    check_same_size("mass", mass, stiffness)?;
    let (reduced, to_shape) = match reduction {
        Reduction::TriangularSolves => reduce_by_triangular_solves(mass, stiffness)?,
        Reduction::ExplicitInverseFactor => reduce_by_explicit_inverse(&inverse_mass_factor(mass)?, stiffness),
    };
    modes_of_reduced(reduced, &to_shape)
}

/// L⁻¹ for the Cholesky factor L of `mass` (M = L Lᵀ): what
/// [`undamped_modes_with_inverse_factor`] takes, formed once for a mass that several
/// stiffnesses share (a retune).
pub fn inverse_mass_factor(mass: &DMatrix<f64>) -> Result<DMatrix<f64>, ModalError> {
    let cholesky = mass.clone().cholesky().ok_or(ModalError::MassNotPositiveDefinite)?;
    cholesky.l().try_inverse().ok_or(ModalError::MassNotPositiveDefinite)
}

/// [`undamped_modes_by`] with [`Reduction::ExplicitInverseFactor`] for the factor L⁻¹ of
/// [`inverse_mass_factor`]: the same modes, bit for bit, without factoring M again.
pub fn undamped_modes_with_inverse_factor(inverse_factor: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<UndampedModes, ModalError> {
    check_square("stiffness", stiffness)?;
    check_same_size("the mass factor", inverse_factor, stiffness)?;
    let (reduced, to_shape) = reduce_by_explicit_inverse(inverse_factor, stiffness);
    modes_of_reduced(reduced, &to_shape)
}

/// The modes from the eigenproblem of the reduced matrix L⁻¹ K L⁻ᵀ, ascending, each shape
/// with its largest entry positive.
fn modes_of_reduced(reduced: DMatrix<f64>, to_shape: &BackTransform) -> Result<UndampedModes, ModalError> {
    let n = reduced.nrows();
    let eigen = SymmetricEigen::new(reduced);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let largest = eigen.eigenvalues.amax();

    let mut angular = Vec::with_capacity(n);
    let mut shapes = DMatrix::zeros(n, n);
    for (column, &i) in order.iter().enumerate() {
        let lambda = eigen.eigenvalues[i];
        if lambda < -NEGATIVE_EIGENVALUE_TOLERANCE * largest.max(f64::MIN_POSITIVE) {
            return Err(ModalError::NegativeStiffness { mode_index: column + 1, eigenvalue_rad2_per_s2: lambda });
        }
        angular.push(lambda.max(0.0).sqrt());
        let mut phi = shapes.column_mut(column);
        to_shape.shape_into(&eigen.eigenvectors.as_slice()[i * n..(i + 1) * n], phi.as_mut_slice())?;
        let imax = phi.iamax();
        if phi[imax] < 0.0 {
            phi.neg_mut();
        }
    }
    let natural_frequencies_hz = angular.iter().map(|w| w / (2.0 * PI)).collect();
    Ok(UndampedModes { angular_frequencies_rad_s: angular, natural_frequencies_hz, shapes })
}

/// From an eigenvector v of the reduced problem back to the mode shape φ = L⁻ᵀ v.
enum BackTransform {
    /// Lᵀ, to solve Lᵀ φ = v.
    SolveUpper(DMatrix<f64>),
    /// L⁻ᵀ, to multiply.
    MultiplyInverse(DMatrix<f64>),
}

impl BackTransform {
    /// The mode shape of eigenvector `v` of the reduced problem, into `shape`.
    fn shape_into(&self, v: &[f64], shape: &mut [f64]) -> Result<(), ModalError> {
        match self {
            BackTransform::SolveUpper(lt) => {
                let solved = lt.solve_upper_triangular(&DVector::from_column_slice(v)).ok_or(ModalError::MassNotPositiveDefinite)?;
                shape.copy_from_slice(solved.as_slice());
            }
            BackTransform::MultiplyInverse(l_inv_t) => multiply_into(l_inv_t, v, shape),
        }
        Ok(())
    }
}

/// `out` = A v, summed column by column (out = a₀v₀, then out += aⱼvⱼ: the order of
/// nalgebra's matrix-vector product, so the same numbers) without an allocation.
fn multiply_into(a: &DMatrix<f64>, v: &[f64], out: &mut [f64]) {
    let n = a.nrows();
    for (j, (column, &vj)) in a.as_slice().chunks_exact(n).zip(v).enumerate() {
        if j == 0 {
            for (o, &c) in out.iter_mut().zip(column) {
                *o = vj * c;
            }
        } else {
            for (o, &c) in out.iter_mut().zip(column) {
                *o += vj * c;
            }
        }
    }
}

/// L⁻¹ K L⁻ᵀ (symmetrised) by two triangular solves on the symmetrised M and K:
/// X = L⁻¹ K, then (L⁻¹ Xᵀ)ᵀ = L⁻¹ K L⁻ᵀ (K symmetric).
fn reduce_by_triangular_solves(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<(DMatrix<f64>, BackTransform), ModalError> {
    let mass_sym = (mass + mass.transpose()) * 0.5;
    let stiffness_sym = (stiffness + stiffness.transpose()) * 0.5;
    let cholesky = mass_sym.cholesky().ok_or(ModalError::MassNotPositiveDefinite)?;
    let l = cholesky.l();
    let x = l.solve_lower_triangular(&stiffness_sym).ok_or(ModalError::MassNotPositiveDefinite)?;
    let reduced = l.solve_lower_triangular(&x.transpose()).ok_or(ModalError::MassNotPositiveDefinite)?;
    Ok(((&reduced + reduced.transpose()) * 0.5, BackTransform::SolveUpper(l.transpose())))
}

/// L⁻¹ K L⁻ᵀ (symmetrised) with L⁻¹ formed explicitly, on M and K as given.
fn reduce_by_explicit_inverse(l_inv: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> (DMatrix<f64>, BackTransform) {
    let reduced = l_inv * stiffness * l_inv.transpose();
    ((&reduced + reduced.transpose()) * 0.5, BackTransform::MultiplyInverse(l_inv.transpose()))
}

/// Viscous damping matrix with the given modal damping ratios:
/// C = M Φ diag(2 ζᵢ ωᵢ) Φᵀ M, for mass-normalised shapes Φ (columns) — then ΦᵀCΦ =
/// diag(2 ζᵢ ωᵢ), i.e. each undamped mode gets exactly its ratio ζᵢ.
pub fn modal_damping_matrix(
    mass: &DMatrix<f64>,
    shapes: &DMatrix<f64>,
    angular_frequencies_rad_s: &[f64],
    damping_ratios: &[f64],
) -> Result<DMatrix<f64>, ModalError> {
    let modes = shapes.ncols();
    if angular_frequencies_rad_s.len() != modes || damping_ratios.len() != modes {
        return Err(ModalError::DampingInput(format!(
            "{modes} shapes, {} frequencies and {} damping ratios",
            angular_frequencies_rad_s.len(),
            damping_ratios.len()
        )));
    }
    if mass.nrows() != shapes.nrows() || !mass.is_square() {
        return Err(ModalError::DampingInput(format!(
            "mass is {}×{} but shapes have {} rows",
            mass.nrows(),
            mass.ncols(),
            shapes.nrows()
        )));
    }
    if let Some(z) = damping_ratios.iter().find(|z| !z.is_finite() || **z < 0.0) {
        return Err(ModalError::DampingInput(format!("damping ratio {z} must be finite and non-negative")));
    }
    let m_phi = mass * shapes;
    let mut scaled = m_phi.clone();
    for (i, mut column) in scaled.column_iter_mut().enumerate() {
        column *= 2.0 * damping_ratios[i] * angular_frequencies_rad_s[i];
    }
    let c = &scaled * m_phi.transpose();
    Ok((&c + c.transpose()) * 0.5)
}

/// Share of the kinetic energy of mode `shape` per group of coordinates (each group: a
/// name and the coordinate indices it owns), normalised so the shares of all coordinates
/// sum to 1. Energy of coordinate i: ½ φᵢ (Mφ)ᵢ; coupling terms of M are split evenly
/// between the two coordinates. Sorted largest first.
pub fn kinetic_energy_shares(mass: &DMatrix<f64>, shape: &DVector<f64>, groups: &[(String, Vec<usize>)]) -> Vec<(String, f64)> {
    let m_phi = mass * shape;
    let total = shape.dot(&m_phi);
    let mut shares: Vec<(String, f64)> = groups
        .iter()
        .map(|(name, indices)| {
            let energy: f64 = indices.iter().filter(|&&i| i < shape.len()).map(|&i| shape[i] * m_phi[i]).sum();
            (name.clone(), if total > 0.0 { energy / total } else { 0.0 })
        })
        .collect();
    shares.sort_by(|a, b| b.1.total_cmp(&a.1));
    shares
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_mass_chain_matches_closed_form() {
        // m1 = m2 = 1, k1 = k2 = 1 (ground–1–2): ω² = (3 ∓ √5)/2.
        let m = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]);
        let k = DMatrix::from_row_slice(2, 2, &[2.0, -1.0, -1.0, 1.0]);
        let modes = undamped_modes(&m, &k).unwrap();
        let expected = [((3.0 - 5f64.sqrt()) / 2.0).sqrt(), ((3.0 + 5f64.sqrt()) / 2.0).sqrt()];
        for (w, e) in modes.angular_frequencies_rad_s.iter().zip(expected) {
            assert!((w - e).abs() < 1e-12);
        }
    }
}
