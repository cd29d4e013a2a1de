//! The modal form of a classically damped second-order system, in closed form from its
//! undamped modes: no Schur decomposition.
//!
//! For M ÿ + C ẏ + K y = F with mass-normalised shapes Φ (ΦᵀMΦ = I, ΦᵀKΦ = diag(ωᵢ²)) and
//! damping that the modes diagonalise (ΦᵀCΦ = diag(2ζᵢωᵢ), as the modal damping of
//! [`crate::numerics::modal::modal_damping_matrix`]), the state x = [y; ẏ] has
//! A = [0 I; −M⁻¹K −M⁻¹C], and each mode is one 2×2 block in the modal state
//! (ωᵢηᵢ, η̇ᵢ):
//!
//!   Jᵢ = [0 ωᵢ; −ωᵢ −2ζᵢωᵢ],  X columns (φᵢ/ωᵢ; 0) and (0; φᵢ),
//!   X⁻¹ rows (ωᵢ φᵢᵀM, 0) and (0, φᵢᵀM).
//!
//! The scaling by ωᵢ keeps both entries of a block of the same size, so the block's step
//! map ([`crate::numerics::modal_form::block_step`]) is as accurate as for a Schur block.
//! A retune that changes a stiffness then costs the undamped modes (a symmetric eigenproblem
//! of the degrees of freedom) instead of the Schur form of the full state matrix.
//!
//! The claim A X = X J is checked on probe vectors (O(n²), no matrix product): a model whose
//! state matrix is not the classically damped one of these modes (an added discrete damper,
//! extra states) is refused, and the caller takes the general modal form.

use super::balancing::balancing_scales;
use super::modal_form::{ModalBlock, ModalForm, ModalFormError};
use super::state_space::all_finite;
use nalgebra::{DMatrix, DVector, Matrix2};

/// Largest residual of A X v = X J v and X⁻¹ X v = v on the probes, relative to the sizes of
/// the terms, for the modes to be taken as the modal form of A.
pub const SECOND_ORDER_TOLERANCE: f64 = 1e-10;

/// The undamped modes of a classically damped system with their damping ratios.
#[derive(Debug, Clone, PartialEq)]
pub struct SecondOrderModes {
    /// Mass-normalised shapes as columns (n × n).
    pub shapes: DMatrix<f64>,
    /// Φᵀ M (n × n): the rows that project a state on the modes.
    pub shapes_transpose_mass: DMatrix<f64>,
    /// ωᵢ [rad/s], positive.
    pub angular_frequencies_rad_s: Vec<f64>,
    /// ζᵢ, non-negative.
    pub damping_ratios: Vec<f64>,
}

impl SecondOrderModes {
    /// The modes of mass `mass` with `shapes`, `angular_frequencies_rad_s` and ratios.
    pub fn new(mass: &DMatrix<f64>, shapes: DMatrix<f64>, angular_frequencies_rad_s: Vec<f64>, damping_ratios: Vec<f64>) -> Result<Self, ModalFormError> {
        check_sizes("mass", mass, &shapes, &angular_frequencies_rad_s, &damping_ratios)?;
        let shapes_transpose_mass = shapes.transpose() * mass;
        Self::with_projection(shapes, shapes_transpose_mass, angular_frequencies_rad_s, damping_ratios)
    }

    /// [`SecondOrderModes::new`] with ΦᵀM formed already (e.g. as (MΦ)ᵀ of a symmetric M,
    /// the product the modal damping matrix shares).
    pub fn with_projection(shapes: DMatrix<f64>, shapes_transpose_mass: DMatrix<f64>, angular_frequencies_rad_s: Vec<f64>, damping_ratios: Vec<f64>) -> Result<Self, ModalFormError> {
        check_sizes("ΦᵀM", &shapes_transpose_mass, &shapes, &angular_frequencies_rad_s, &damping_ratios)?;
        let valid = |w: &f64| w.is_finite() && *w > 0.0;
        if !angular_frequencies_rad_s.iter().all(valid) || !damping_ratios.iter().all(|z| z.is_finite() && *z >= 0.0) {
            return Err(ModalFormError::Shape("second-order modes: frequencies must be positive and damping ratios non-negative".into()));
        }
        Ok(SecondOrderModes { shapes, shapes_transpose_mass, angular_frequencies_rad_s, damping_ratios })
    }

    pub fn len(&self) -> usize {
        self.angular_frequencies_rad_s.len()
    }

    pub fn is_empty(&self) -> bool {
        self.angular_frequencies_rad_s.is_empty()
    }
}

/// Refuses shapes that are not square, or a mass-side matrix (`what`), frequencies or ratios
/// that do not fit them.
fn check_sizes(what: &str, mass_side: &DMatrix<f64>, shapes: &DMatrix<f64>, frequencies: &[f64], ratios: &[f64]) -> Result<(), ModalFormError> {
    let n = shapes.nrows();
    let sizes_fit = shapes.is_square() && mass_side.shape() == (n, n) && frequencies.len() == n && ratios.len() == n;
    if n == 0 || !sizes_fit {
        return Err(ModalFormError::Shape(format!(
            "second-order modes: {}×{} shapes, {}×{} {what}, {} frequencies, {} damping ratios",
            shapes.nrows(),
            shapes.ncols(),
            mass_side.nrows(),
            mass_side.ncols(),
            frequencies.len(),
            ratios.len()
        )));
    }
    Ok(())
}

/// The basis X, X⁻¹ of the module documentation (written entry by entry into the zeros).
fn assemble(modes: &SecondOrderModes) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = modes.len();
    let mut basis = DMatrix::zeros(2 * n, 2 * n);
    let mut inverse_basis = DMatrix::zeros(2 * n, 2 * n);
    let projection = &modes.shapes_transpose_mass;
    for (i, &omega) in modes.angular_frequencies_rad_s.iter().enumerate() {
        let o = 2 * i;
        let shape = &modes.shapes.as_slice()[i * n..(i + 1) * n];
        let columns = &mut basis.as_mut_slice()[2 * n * o..2 * n * (o + 2)];
        for (r, &phi) in shape.iter().enumerate() {
            columns[r] = phi / omega;
            columns[3 * n + r] = phi;
        }
    }
    // X⁻¹ by its columns (contiguous in storage): column c < n holds ωᵢ (ΦᵀM)ᵢc in the
    // position rows 2i, column n + c holds (ΦᵀM)ᵢc in the rate rows 2i + 1.
    let omegas = &modes.angular_frequencies_rad_s;
    let (position_half, rate_half) = inverse_basis.as_mut_slice().split_at_mut(2 * n * n);
    for (c, projection_column) in projection.as_slice().chunks_exact(n).enumerate() {
        let position_column = &mut position_half[2 * n * c..2 * n * (c + 1)];
        let rate_column = &mut rate_half[2 * n * c..2 * n * (c + 1)];
        for (i, (&p, &omega)) in projection_column.iter().zip(omegas).enumerate() {
            position_column[2 * i] = p * omega;
            rate_column[2 * i + 1] = p;
        }
    }
    (basis, inverse_basis)
}

/// The diagonal blocks of X⁻¹ A X, projected from A itself (≈ [0 ω; −ω −2ζω]): their
/// error is second order in that of the shapes, so the static gains in modal coordinates
/// agree with the physical ones as closely as with the general modal form.
fn projected_blocks(a: &DMatrix<f64>, modes: &SecondOrderModes) -> Vec<ModalBlock> {
    let n = modes.len();
    // Aₖₗ Φ for the four n × n quarters of A (A₁₁ = 0, A₁₂ = I for the classical form, whose
    // products are Φ·0 and Φ exactly: not multiplied out).
    let quarter = |r: usize, c: usize| {
        if is_zero(a, (r * n, c * n), n) {
            Quarter::Zero
        } else if is_identity(a, (r * n, c * n), n) {
            Quarter::Identity
        } else {
            Quarter::Product(a.view((r * n, c * n), (n, n)) * &modes.shapes)
        }
    };
    let products = [quarter(0, 0), quarter(0, 1), quarter(1, 0), quarter(1, 1)];
    // Column i is row i of ΦᵀM: contiguous.
    let projection_rows = modes.shapes_transpose_mass.transpose();
    (0..n)
        .map(|i| {
            let omega = modes.angular_frequencies_rad_s[i];
            let row = &projection_rows.as_slice()[i * n..(i + 1) * n];
            // Row i of ΦᵀM times column i of the product (of a zero quarter: the terms p·0).
            let diagonal = |p: &Quarter| match p {
                Quarter::Zero => row.iter().map(|p| p * 0.0).sum::<f64>(),
                Quarter::Identity => row.iter().zip(&modes.shapes.as_slice()[i * n..(i + 1) * n]).map(|(p, c)| p * c).sum::<f64>(),
                Quarter::Product(product) => row.iter().zip(&product.as_slice()[i * n..(i + 1) * n]).map(|(p, c)| p * c).sum::<f64>(),
            };
            let matrix = Matrix2::new(diagonal(&products[0]), omega * diagonal(&products[1]), diagonal(&products[2]) / omega, diagonal(&products[3]));
            ModalBlock { offset: 2 * i, size: 2, matrix }
        })
        .collect()
}

/// A quarter Aₖₗ of the state matrix times Φ: 0, Φ itself, or the product.
enum Quarter {
    Zero,
    Identity,
    Product(DMatrix<f64>),
}

/// Column j of the `size` × `size` block of `a` at (row, column) `corner`, as a slice of
/// `a`'s storage (by columns: a block's column is contiguous).
fn block_column(a: &DMatrix<f64>, corner: (usize, usize), size: usize, j: usize) -> &[f64] {
    let start = (corner.1 + j) * a.nrows() + corner.0;
    &a.as_slice()[start..start + size]
}

/// Whether every entry of the `size` × `size` block of `a` at `corner` is exactly zero (a
/// quarter of a second-order state matrix).
pub(crate) fn is_zero(a: &DMatrix<f64>, corner: (usize, usize), size: usize) -> bool {
    (0..size).all(|j| block_column(a, corner, size, j).iter().all(|&v| v == 0.0))
}

/// Whether the `size` × `size` block of `a` at `corner` is exactly the identity.
pub(crate) fn is_identity(a: &DMatrix<f64>, corner: (usize, usize), size: usize) -> bool {
    (0..size).all(|j| block_column(a, corner, size, j).iter().enumerate().all(|(i, &v)| v == if i == j { 1.0 } else { 0.0 }))
}

/// max |vᵢ| of a slice (0 for an empty one).
fn largest_magnitude(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// J v for the block-diagonal J.
fn block_product(blocks: &[ModalBlock], v: &DVector<f64>) -> DVector<f64> {
    let mut out = DVector::zeros(v.len());
    for b in blocks {
        let (o, m) = (b.offset, &b.matrix);
        out[o] = m[(0, 0)] * v[o] + m[(0, 1)] * v[o + 1];
        out[o + 1] = m[(1, 0)] * v[o] + m[(1, 1)] * v[o + 1];
    }
    out
}

/// Reproducible probe vectors with entries of mixed sign and size in [0.5, 1.5].
fn probes(size: usize) -> [DVector<f64>; 2] {
    let entry = |i: usize, k: usize| {
        let phase = ((i * 7 + k * 13 + 3) % 17) as f64 / 17.0;
        (if (i + k) % 3 == 0 { -1.0 } else { 1.0 }) * (0.5 + phase)
    };
    [DVector::from_fn(size, |i, _| entry(i, 0)), DVector::from_fn(size, |i, _| entry(i, 1))]
}

/// The largest relative residual of A X v = X J v and X⁻¹ X v = v over the probes.
fn residual(a: &DMatrix<f64>, blocks: &[ModalBlock], basis: &DMatrix<f64>, inverse_basis: &DMatrix<f64>) -> f64 {
    let a_scale = largest_magnitude(a.as_slice()).max(f64::MIN_POSITIVE);
    probes(a.nrows())
        .iter()
        .map(|v| {
            let x = basis_product(basis, v);
            let (left, right) = (a * &x, basis_product(basis, &block_product(blocks, v)));
            let scale = a_scale * x.amax() * a.nrows() as f64;
            let eigen = (left - &right).amax() / scale.max(right.amax()).max(f64::MIN_POSITIVE);
            let inverse = (inverse_basis_product(inverse_basis, &x) - v).amax() / v.amax();
            eigen.max(inverse)
        })
        .fold(0.0, f64::max)
}

/// X v for X as [`assemble`] lays it out, over the nonzero halves only (a pair's position
/// column in the position half, its rate column in the rate half), column by column as a
/// matrix-vector product sums.
fn basis_product(basis: &DMatrix<f64>, v: &DVector<f64>) -> DVector<f64> {
    let (n, half) = (basis.nrows(), basis.nrows() / 2);
    let mut x = DVector::zeros(n);
    let (top, bottom) = x.as_mut_slice().split_at_mut(half);
    for (o, pair) in basis.as_slice().chunks_exact(2 * n).enumerate() {
        let (position, rate) = (&pair[..half], &pair[n + half..]);
        for (t, p) in top.iter_mut().zip(position) {
            *t += p * v[2 * o];
        }
        for (b, r) in bottom.iter_mut().zip(rate) {
            *b += r * v[2 * o + 1];
        }
    }
    x
}

/// X⁻¹ x for X⁻¹ as [`assemble`] lays it out: a pair's position row reads the position half,
/// its rate row the rate half.
fn inverse_basis_product(inverse_basis: &DMatrix<f64>, x: &DVector<f64>) -> DVector<f64> {
    let (n, half) = (inverse_basis.nrows(), inverse_basis.nrows() / 2);
    let mut z = DVector::zeros(n);
    for (j, column) in inverse_basis.as_slice().chunks_exact(n).enumerate() {
        // The rows of one parity, as pairs of rows (the state count is even).
        let (parity, value) = (usize::from(j >= half), x[j]);
        for (target, entries) in z.as_mut_slice().chunks_exact_mut(2).zip(column.chunks_exact(2)) {
            target[parity] += entries[parity] * value;
        }
    }
    z
}

/// Scale each block column pair of X to unit norm in the balanced coordinates D⁻¹X (D the
/// power-of-two balancing of A), as the general modal form does (J is unchanged by a scalar
/// per block), and return ‖D⁻¹X‖₁ ‖X⁻¹D‖₁, the condition number it reports: positions and
/// rates in their own units would otherwise show the spread of the frequencies. X is laid
/// out as [`assemble`] makes it: a pair's position column is zero in the rate half, its rate
/// column in the position half, and so are the rows of X⁻¹.
fn normalise(a: &DMatrix<f64>, basis: &mut DMatrix<f64>, inverse_basis: &mut DMatrix<f64>) -> f64 {
    // 1/d is exact for a power of two: products instead of divisions, the same numbers.
    let scales = balancing_scales(a);
    let inverse_scales: Vec<f64> = scales.iter().map(|d| 1.0 / d).collect();
    let (n, half) = (basis.nrows(), basis.nrows() / 2);
    for o in (0..basis.ncols()).step_by(2) {
        // The pair's nonzero halves: (φ/ω; 0) and (0; φ) (the zeros add nothing).
        let position = &basis.as_slice()[o * n..o * n + half];
        let rate = &basis.as_slice()[(o + 1) * n + half..(o + 2) * n];
        let balanced_squares = add_squares(add_squares(0.0, position, &inverse_scales[..half]), rate, &inverse_scales[half..]);
        let norm = balanced_squares.sqrt() / std::f64::consts::SQRT_2;
        // The nonzero halves only (0 / norm is 0).
        basis.view_mut((0, o), (half, 1)).unscale_mut(norm);
        basis.view_mut((half, o + 1), (half, 1)).unscale_mut(norm);
        inverse_basis.view_mut((o, 0), (1, half)).scale_mut(norm);
        inverse_basis.view_mut((o + 1, half), (1, half)).scale_mut(norm);
    }
    // ‖D⁻¹X‖₁ ‖X⁻¹D‖₁, without forming D⁻¹X and X⁻¹D, over the nonzero halves (the zeros
    // add +0): a pair's position column is its first half, its rate column the second; a
    // position row of X⁻¹ (even) lies in the first half of the columns, a rate row in the second.
    let column_sum = |c: &[f64], weights: &[f64]| c.iter().zip(weights).map(|(v, d)| (v * d).abs()).sum::<f64>();
    let balanced = basis
        .as_slice()
        .chunks_exact(n)
        .enumerate()
        .map(|(j, c)| if j % 2 == 0 { column_sum(&c[..half], &inverse_scales[..half]) } else { column_sum(&c[half..], &inverse_scales[half..]) })
        .fold(0.0, f64::max);
    let balanced_inverse = inverse_basis
        .as_slice()
        .chunks_exact(n)
        .zip(&scales)
        .enumerate()
        .map(|(j, (c, d))| {
            let parity = usize::from(j >= half);
            c.chunks_exact(2).map(|pair| (pair[parity] * d).abs()).sum::<f64>()
        })
        .fold(0.0, f64::max);
    balanced * balanced_inverse
}

/// `sum` + Σ (vᵢ wᵢ)², added in order.
fn add_squares(mut sum: f64, values: &[f64], weights: &[f64]) -> f64 {
    for (v, w) in values.iter().zip(weights) {
        let scaled = v * w;
        sum += scaled * scaled;
    }
    sum
}

/// The modal form of state matrix `a` from the modes of its second-order system (see the
/// module documentation); refused when `a` is not that system's state matrix.
pub fn second_order_modal_form(a: &DMatrix<f64>, modes: &SecondOrderModes) -> Result<ModalForm, ModalFormError> {
    let n = modes.len();
    if a.shape() != (2 * n, 2 * n) {
        return Err(ModalFormError::Shape(format!("state matrix is {}×{}, the {n} modes need {}×{}", a.nrows(), a.ncols(), 2 * n, 2 * n)));
    }
    if !all_finite(a.as_slice()) {
        return Err(ModalFormError::Shape("state matrix holds NaN or Inf".into()));
    }
    let (mut basis, mut inverse_basis) = assemble(modes);
    let blocks = projected_blocks(a, modes);
    let condition_number = normalise(a, &mut basis, &mut inverse_basis);
    let relative_residual = residual(a, &blocks, &basis, &inverse_basis);
    if !(relative_residual <= SECOND_ORDER_TOLERANCE) {
        return Err(ModalFormError::NotTheseModes { relative_residual });
    }
    Ok(ModalForm { blocks, basis, inverse_basis, condition_number })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::modal::{modal_damping_matrix, undamped_modes};
    use crate::numerics::modal_form::modal_form;

    /// A three-mass chain with modal damping, and its state matrix.
    fn chain(extra_damper_ns_per_m: f64) -> (DMatrix<f64>, SecondOrderModes) {
        let mass = DMatrix::from_diagonal(&DVector::from_vec(vec![2.0, 1.0, 0.5]));
        let stiffness = DMatrix::from_row_slice(3, 3, &[3e4, -1e4, 0.0, -1e4, 2e4, -1e4, 0.0, -1e4, 1e4]);
        let undamped = undamped_modes(&mass, &stiffness).unwrap();
        let ratios = vec![0.05, 0.3, 1.4];
        let mut damping = modal_damping_matrix(&mass, &undamped.shapes, &undamped.angular_frequencies_rad_s, &ratios).unwrap();
        damping[(0, 0)] += extra_damper_ns_per_m;
        let minv = mass.clone().try_inverse().unwrap();
        let mut a = DMatrix::zeros(6, 6);
        a.view_mut((0, 3), (3, 3)).copy_from(&DMatrix::identity(3, 3));
        a.view_mut((3, 0), (3, 3)).copy_from(&(-&minv * &stiffness));
        a.view_mut((3, 3), (3, 3)).copy_from(&(-&minv * &damping));
        let modes = SecondOrderModes::new(&mass, undamped.shapes, undamped.angular_frequencies_rad_s, ratios).unwrap();
        (a, modes)
    }

    /// X J X⁻¹ reproduces A (an underdamped and an overdamped mode among them), and the
    /// eigenvalues are those of the general modal form.
    #[test]
    fn reproduces_the_state_matrix() {
        let (a, modes) = chain(0.0);
        let form = second_order_modal_form(&a, &modes).unwrap();
        let mut j = DMatrix::zeros(6, 6);
        for b in &form.blocks {
            j.view_mut((b.offset, b.offset), (2, 2)).copy_from(&b.matrix);
        }
        let rebuilt = &form.basis * j * &form.inverse_basis;
        assert!((&rebuilt - &a).amax() <= 1e-12 * a.amax(), "difference {:.3e}", (&rebuilt - &a).amax());
        let mut ours: Vec<f64> = a.complex_eigenvalues().iter().map(|l| l.re).collect();
        let general = modal_form(&a).unwrap();
        let block_eigenvalues = |b: &ModalBlock| if b.size == 1 { vec![b.matrix[(0, 0)]] } else { b.matrix.complex_eigenvalues().iter().map(|l| l.re).collect() };
        let mut theirs: Vec<f64> = general.blocks.iter().flat_map(block_eigenvalues).collect();
        ours.sort_by(f64::total_cmp);
        theirs.sort_by(f64::total_cmp);
        for (x, y) in ours.iter().zip(&theirs) {
            assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{x} vs {y}");
        }
        assert!(form.condition_number < 1e4, "condition {}", form.condition_number);
    }

    /// A damper that the modes do not diagonalise, or a state matrix of another size, is
    /// refused.
    #[test]
    fn a_non_classical_damper_is_refused() {
        let (a, modes) = chain(50.0);
        assert!(matches!(second_order_modal_form(&a, &modes), Err(ModalFormError::NotTheseModes { .. })));
        let (a, _) = chain(0.0);
        let bigger = DMatrix::from_fn(7, 7, |i, j| if i < 6 && j < 6 { a[(i, j)] } else { 0.0 });
        assert!(matches!(second_order_modal_form(&bigger, &modes), Err(ModalFormError::Shape(_))));
    }
}
