//! Undamped modes of M q̈ + K q = 0 and the modal damping matrix.
//!
//! The generalised symmetric eigenproblem K φ = ω² M φ is reduced to a standard one with
//! the Cholesky factor of M (M = L Lᵀ): (L⁻¹ K L⁻ᵀ) v = ω² v, φ = L⁻ᵀ v. This keeps the
//! problem symmetric, so the eigenvalues are real and the shapes come out M-orthonormal
//! (ΦᵀMΦ = I) without a separate normalisation pass.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use std::f64::consts::PI;
use std::sync::{Mutex, MutexGuard};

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

/// Refuses an empty or non-square matrix, NaN or Inf, and asymmetry beyond
/// [`SYMMETRY_TOLERANCE`] relative to the largest entry; one pass over the pairs.
fn check_square(name: &'static str, a: &DMatrix<f64>) -> Result<(), ModalError> {
    if a.is_empty() || !a.is_square() {
        return Err(ModalError::Shape(format!("{name} matrix is {}×{}, expected square and non-empty", a.nrows(), a.ncols())));
    }
    let (n, values) = (a.nrows(), a.as_slice());
    // v − v is 0 for a finite v and NaN otherwise: summed, NaN if any entry is not finite.
    let (mut not_finite, mut scale, mut largest) = (0.0f64, 0.0f64, 0.0f64);
    for j in 0..n {
        let column = &values[j * n..(j + 1) * n];
        for (i, &upper) in column[..j].iter().enumerate() {
            let lower = values[i * n + j];
            not_finite += (upper - upper) + (lower - lower);
            scale = scale.max(upper.abs()).max(lower.abs());
            largest = largest.max((upper - lower).abs());
        }
        not_finite += column[j] - column[j];
        scale = scale.max(column[j].abs());
    }
    if not_finite != 0.0 {
        return Err(ModalError::Shape(format!("{name} matrix contains NaN or Inf")));
    }
    let asym = if scale == 0.0 { 0.0 } else { largest / scale };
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
    match reduction {
        Reduction::TriangularSolves => {
            let (reduced, to_shape) = reduce_by_triangular_solves(mass, stiffness)?;
            modes_of_reduced(reduced, &to_shape)
        }
        Reduction::ExplicitInverseFactor => {
            let factor = inverse_mass_factor(mass)?;
            let (reduced, to_shape) = reduce_by_explicit_inverse(&factor, stiffness);
            modes_of_reduced(reduced, &to_shape)
        }
    }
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

/// The undamped modes last solved by [`undamped_modes_with_inverse_factor`], kept with the
/// mass factor and stiffness they were solved for. A rebuild whose factor and stiffness are
/// the same, bit for bit (a retune of a damping ratio or of a static load, which leave the
/// stiffness as it was), gets these modes back instead of solving the eigenproblem again.
/// The modes are a function of those bits, so they are the modes solved afresh, bit for bit.
#[derive(Debug, Default)]
pub struct LastModes(Mutex<Option<SolvedModes>>);

/// Modes with the factor and stiffness they are of.
#[derive(Debug, Clone)]
struct SolvedModes {
    inverse_factor: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    modes: UndampedModes,
}

impl Clone for LastModes {
    fn clone(&self) -> Self {
        LastModes(Mutex::new(self.lock().clone()))
    }
}

impl LastModes {
    /// [`undamped_modes_with_inverse_factor`] of `inverse_factor` and `stiffness`: the modes
    /// kept if they are of these very matrices, else solved (and kept when solved).
    pub fn undamped_modes_with_inverse_factor(&self, inverse_factor: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<UndampedModes, ModalError> {
        if let Some(solved) = &*self.lock() {
            if same_bits(&solved.stiffness, stiffness) && same_bits(&solved.inverse_factor, inverse_factor) {
                return Ok(solved.modes.clone());
            }
        }
        // Solved outside the lock: another user of the same kinematics is not held up.
        let modes = undamped_modes_with_inverse_factor(inverse_factor, stiffness)?;
        *self.lock() = Some(SolvedModes { inverse_factor: inverse_factor.clone(), stiffness: stiffness.clone(), modes: modes.clone() });
        Ok(modes)
    }

    /// The kept modes (a panic elsewhere while they were being replaced leaves a complete
    /// value or none: the lock's poisoning is of no matter).
    fn lock(&self) -> MutexGuard<'_, Option<SolvedModes>> {
        self.0.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

/// Whether two matrices have the same shape and every entry the same bits.
fn same_bits(a: &DMatrix<f64>, b: &DMatrix<f64>) -> bool {
    a.shape() == b.shape() && a.as_slice().iter().zip(b.as_slice()).all(|(x, y)| x.to_bits() == y.to_bits())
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
    for (column, &i) in order.iter().enumerate() {
        let lambda = eigen.eigenvalues[i];
        if lambda < -NEGATIVE_EIGENVALUE_TOLERANCE * largest.max(f64::MIN_POSITIVE) {
            return Err(ModalError::NegativeStiffness { mode_index: column + 1, eigenvalue_rad2_per_s2: lambda });
        }
        angular.push(lambda.max(0.0).sqrt());
    }
    // The eigenvectors in ascending order, back to shapes all at once.
    let mut shapes = to_shape.shapes(eigen.eigenvectors.select_columns(&order))?;
    for mut phi in shapes.column_iter_mut() {
        let imax = phi.iamax();
        if phi[imax] < 0.0 {
            phi.neg_mut();
        }
    }
    let natural_frequencies_hz = angular.iter().map(|w| w / (2.0 * PI)).collect();
    Ok(UndampedModes { angular_frequencies_rad_s: angular, natural_frequencies_hz, shapes })
}

/// From the eigenvectors V of the reduced problem back to the mode shapes Φ = L⁻ᵀ V.
enum BackTransform<'a> {
    /// Lᵀ, to solve Lᵀ Φ = V.
    SolveUpper(DMatrix<f64>),
    /// L⁻¹, whose transpose multiplies.
    MultiplyInverse(&'a DMatrix<f64>),
}

impl BackTransform<'_> {
    /// The mode shapes of eigenvectors `v` (columns) of the reduced problem.
    fn shapes(&self, mut v: DMatrix<f64>) -> Result<DMatrix<f64>, ModalError> {
        match self {
            BackTransform::SolveUpper(lt) => {
                if !lt.solve_upper_triangular_mut(&mut v) {
                    return Err(ModalError::MassNotPositiveDefinite);
                }
                Ok(v)
            }
            BackTransform::MultiplyInverse(l_inv) => Ok(l_inv.transpose() * v),
        }
    }
}

/// (A + Aᵀ)/2 in place: each pair (a_ij + a_ji)/2 once, written to both, the diagonal kept
/// (the same numbers as the sum with the transpose: a + a halved is a, short of overflow).
pub fn symmetrise_in_place(a: &mut DMatrix<f64>) {
    for j in 0..a.ncols() {
        for i in 0..j {
            let mean = (a[(i, j)] + a[(j, i)]) * 0.5;
            a[(i, j)] = mean;
            a[(j, i)] = mean;
        }
    }
}

/// L⁻¹ K L⁻ᵀ (symmetrised) by two triangular solves on the symmetrised M and K:
/// X = L⁻¹ K, then (L⁻¹ Xᵀ)ᵀ = L⁻¹ K L⁻ᵀ (K symmetric).
fn reduce_by_triangular_solves(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Result<(DMatrix<f64>, BackTransform<'static>), ModalError> {
    let (mut mass_sym, mut stiffness_sym) = (mass.clone(), stiffness.clone());
    symmetrise_in_place(&mut mass_sym);
    symmetrise_in_place(&mut stiffness_sym);
    let cholesky = mass_sym.cholesky().ok_or(ModalError::MassNotPositiveDefinite)?;
    let l = cholesky.l();
    let x = l.solve_lower_triangular(&stiffness_sym).ok_or(ModalError::MassNotPositiveDefinite)?;
    let mut reduced = l.solve_lower_triangular(&x.transpose()).ok_or(ModalError::MassNotPositiveDefinite)?;
    symmetrise_in_place(&mut reduced);
    Ok((reduced, BackTransform::SolveUpper(l.transpose())))
}

/// L⁻¹ K L⁻ᵀ (symmetrised) with L⁻¹ formed explicitly, on M and K as given.
fn reduce_by_explicit_inverse<'a>(l_inv: &'a DMatrix<f64>, stiffness: &DMatrix<f64>) -> (DMatrix<f64>, BackTransform<'a>) {
    let mut reduced = l_inv * stiffness * l_inv.transpose();
    symmetrise_in_place(&mut reduced);
    (reduced, BackTransform::MultiplyInverse(l_inv))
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
    modal_damping_of_mass_shapes(&(mass * shapes), angular_frequencies_rad_s, damping_ratios)
}

/// [`modal_damping_matrix`] from MΦ formed already (the product whose transpose is the
/// projection ΦᵀM of a symmetric M).
pub fn modal_damping_of_mass_shapes(mass_shapes: &DMatrix<f64>, angular_frequencies_rad_s: &[f64], damping_ratios: &[f64]) -> Result<DMatrix<f64>, ModalError> {
    let modes = mass_shapes.ncols();
    if angular_frequencies_rad_s.len() != modes || damping_ratios.len() != modes {
        return Err(ModalError::DampingInput(format!("{modes} shapes, {} frequencies and {} damping ratios", angular_frequencies_rad_s.len(), damping_ratios.len())));
    }
    if let Some(z) = damping_ratios.iter().find(|z| !z.is_finite() || **z < 0.0) {
        return Err(ModalError::DampingInput(format!("damping ratio {z} must be finite and non-negative")));
    }
    let mut scaled = mass_shapes.clone();
    for (i, mut column) in scaled.column_iter_mut().enumerate() {
        column *= 2.0 * damping_ratios[i] * angular_frequencies_rad_s[i];
    }
    let mut c = &scaled * mass_shapes.transpose();
    symmetrise_in_place(&mut c);
    Ok(c)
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

    /// The kept modes are those solved afresh, bit for bit, for the same factor and
    /// stiffness; another stiffness or factor is solved anew (and its modes differ); a
    /// stiffness refused is refused again and keeps the modes kept before.
    #[test]
    fn last_modes_are_the_modes_solved_afresh() {
        let (mass, stiffness) = (DMatrix::from_row_slice(2, 2, &[2.0, 0.0, 0.0, 1.0]), DMatrix::from_row_slice(2, 2, &[3e4, -1e4, -1e4, 1e4]));
        let factor = inverse_mass_factor(&mass).unwrap();
        let bits = |m: &UndampedModes| (m.shapes.as_slice().iter().map(|v| v.to_bits()).collect::<Vec<_>>(), m.angular_frequencies_rad_s.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
        let fresh = bits(&undamped_modes_with_inverse_factor(&factor, &stiffness).unwrap());
        let last = LastModes::default();
        for _ in 0..2 {
            assert_eq!(bits(&last.undamped_modes_with_inverse_factor(&factor, &stiffness).unwrap()), fresh);
        }
        let stiffer = &stiffness * 1.5;
        let other = last.undamped_modes_with_inverse_factor(&factor, &stiffer).unwrap();
        assert_eq!(bits(&other), bits(&undamped_modes_with_inverse_factor(&factor, &stiffer).unwrap()));
        assert_ne!(bits(&other), fresh);
        let heavier = inverse_mass_factor(&(&mass * 2.0)).unwrap();
        assert_eq!(bits(&last.undamped_modes_with_inverse_factor(&heavier, &stiffer).unwrap()), bits(&undamped_modes_with_inverse_factor(&heavier, &stiffer).unwrap()));
        let unstable = DMatrix::from_row_slice(2, 2, &[-3e4, 1e4, 1e4, -1e4]);
        assert!(matches!(last.undamped_modes_with_inverse_factor(&factor, &unstable), Err(ModalError::NegativeStiffness { .. })));
        assert_eq!(bits(&last.clone().undamped_modes_with_inverse_factor(&heavier, &stiffer).unwrap()), bits(&undamped_modes_with_inverse_factor(&heavier, &stiffer).unwrap()));
    }
}
