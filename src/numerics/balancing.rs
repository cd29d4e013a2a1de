//! Diagonal balancing of a state matrix by powers of two (exact in floating point), for the
//! dense and the modal discretisation alike.

use super::second_order_form::{is_identity, is_zero};
use nalgebra::DMatrix;

/// Powers of two dᵢ such that D⁻¹AD has rows and columns of like norms (Parlett & Reinsch's
/// balancing; exact in floating point). A mechanical state matrix mixes positions and
/// velocities, its entries spanning ω² ≈ 1e8 to 1: unbalanced, the Schur form's backward
/// error ε‖A‖ would swamp the slow modes. A second-order state matrix [0 I; A₂₁ A₂₂] has
/// its sums formed from the lower half (the same numbers: the zeros add nothing).
pub fn balancing_scales(a: &DMatrix<f64>) -> Vec<f64> {
    let half = a.nrows() / 2;
    if a.nrows() % 2 == 0 && half > 0 && is_zero(a, (0, 0), half) && is_identity(a, (0, half), half) {
        balance(&SecondOrderSums::new(a))
    } else {
        balance(&GeneralSums::new(a))
    }
}

/// The off-diagonal sums of |A|'s column i and row i, weighted by 1/d and d (before the
/// factors dᵢ and 1/dᵢ).
trait WeightedSums {
    fn size(&self) -> usize;
    fn column(&self, i: usize, inverse: &[f64]) -> f64;
    fn row(&self, i: usize, d: &[f64]) -> f64;
}

/// The Parlett–Reinsch sweeps over the sums of `sums`.
fn balance(sums: &impl WeightedSums) -> Vec<f64> {
    let n = sums.size();
    let mut d = vec![1.0f64; n];
    let mut inverse = vec![1.0f64; n];
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            // The sums of D⁻¹AD's column and row i: d_i Σ_k |a_ki| / d_k and Σ_k |a_ik| d_k / d_i
            // (powers of two: the same numbers as the sums of the scaled matrix, bit for bit).
            let column = d[i] * sums.column(i, &inverse);
            let row = inverse[i] * sums.row(i, &d);
            if column == 0.0 || row == 0.0 {
                continue;
            }
            // Column i scaled by f, row i by 1/f: f² ≈ row/column.
            let (mut c, mut r, mut f) = (column, row, 1.0);
            while c < r / 2.0 {
                c *= 2.0;
                r /= 2.0;
                f *= 2.0;
            }
            while c >= r * 2.0 {
                c /= 2.0;
                r *= 2.0;
                f /= 2.0;
            }
            if c + r < 0.95 * (column + row) {
                converged = false;
                d[i] *= f;
                inverse[i] = 1.0 / d[i];
            }
        }
        if converged {
            break;
        }
    }
    d
}

/// |A| and |A|ᵀ without their diagonals, both by columns: column i of the one is the column
/// of A, of the other its row, each a contiguous slice.
struct GeneralSums {
    magnitudes: DMatrix<f64>,
    transposed: DMatrix<f64>,
}

impl GeneralSums {
    fn new(a: &DMatrix<f64>) -> Self {
        GeneralSums { magnitudes: off_diagonal_magnitudes(a), transposed: off_diagonal_magnitudes(&a.transpose()) }
    }
}

impl WeightedSums for GeneralSums {
    fn size(&self) -> usize {
        self.magnitudes.nrows()
    }

    fn column(&self, i: usize, inverse: &[f64]) -> f64 {
        let n = self.size();
        weighted_sum(&self.magnitudes.as_slice()[i * n..(i + 1) * n], inverse)
    }

    fn row(&self, i: usize, d: &[f64]) -> f64 {
        let n = self.size();
        weighted_sum(&self.transposed.as_slice()[i * n..(i + 1) * n], d)
    }
}

/// The sums of A = [0 I; A₂₁ A₂₂] (h × h quarters) from its lower half: position column
/// i < h holds A₂₁'s column, rate column h + j the 1 of row j and A₂₂'s column; position
/// row i holds the 1 at h + i only, rate rows are whole rows. Each entry goes to the lane of
/// its index in the full column or row, in order, so the sums are those of [`GeneralSums`].
struct SecondOrderSums {
    half: usize,
    /// |[A₂₁ A₂₂]| (h × 2h) without A's diagonal, by columns.
    lower: DMatrix<f64>,
    /// Its transpose: column j is rate row h + j.
    lower_rows: DMatrix<f64>,
}

impl SecondOrderSums {
    fn new(a: &DMatrix<f64>) -> Self {
        let half = a.nrows() / 2;
        let mut lower = DMatrix::zeros(half, 2 * half);
        for (target, source) in lower.as_mut_slice().chunks_exact_mut(half).zip(a.as_slice().chunks_exact(2 * half)) {
            for (t, s) in target.iter_mut().zip(&source[half..]) {
                *t = s.abs();
            }
        }
        for j in 0..half {
            lower[(j, half + j)] = 0.0;
        }
        let lower_rows = lower.transpose();
        SecondOrderSums { half, lower, lower_rows }
    }
}

impl WeightedSums for SecondOrderSums {
    fn size(&self) -> usize {
        2 * self.half
    }

    fn column(&self, i: usize, inverse: &[f64]) -> f64 {
        let h = self.half;
        let mut lanes = [0.0f64; 4];
        if i >= h {
            // The identity's 1 in row i − h (1 · w is w).
            lanes[(i - h) % 4] = inverse[i - h];
        }
        add_lanes(&mut lanes, h, &self.lower.as_slice()[i * h..(i + 1) * h], &inverse[h..]);
        combine(lanes)
    }

    fn row(&self, i: usize, d: &[f64]) -> f64 {
        let h = self.half;
        if i < h {
            return d[h + i];
        }
        weighted_sum(&self.lower_rows.as_slice()[(i - h) * 2 * h..(i - h + 1) * 2 * h], d)
    }
}

/// |A| with its diagonal set to zero (adding a zero changes no sum).
fn off_diagonal_magnitudes(a: &DMatrix<f64>) -> DMatrix<f64> {
    let mut magnitudes = a.abs();
    magnitudes.fill_diagonal(0.0);
    magnitudes
}

/// Σ_k v_k w_k in four interleaved partial sums (independent additions, not one chain of n);
/// with w_k powers of two each product is exact.
fn weighted_sum(values: &[f64], weights: &[f64]) -> f64 {
    let mut lanes = [0.0f64; 4];
    add_lanes(&mut lanes, 0, values, weights);
    combine(lanes)
}

/// Adds v_k w_k to lane (first + k) mod 4, in the order of k: entries of a longer vector
/// from index `first` on, each in the lane and place [`weighted_sum`] gives it.
fn add_lanes(lanes: &mut [f64; 4], first: usize, values: &[f64], weights: &[f64]) {
    let lead = ((4 - first % 4) % 4).min(values.len());
    for k in 0..lead {
        lanes[(first + k) % 4] += values[k] * weights[k];
    }
    let (values_4, weights_4) = (values[lead..].chunks_exact(4), weights[lead..].chunks_exact(4));
    let tail = values_4.remainder().iter().zip(weights_4.remainder());
    for (v, w) in values_4.zip(weights_4) {
        lanes[0] += v[0] * w[0];
        lanes[1] += v[1] * w[1];
        lanes[2] += v[2] * w[2];
        lanes[3] += v[3] * w[3];
    }
    for (lane, (v, w)) in lanes.iter_mut().zip(tail) {
        *lane += v * w;
    }
}

/// The four partial sums added pairwise.
fn combine(lanes: [f64; 4]) -> f64 {
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])
}

/// D⁻¹AD for the scales d of [`balancing_scales`].
pub fn balanced(a: &DMatrix<f64>, scales: &[f64]) -> DMatrix<f64> {
    DMatrix::from_fn(a.nrows(), a.ncols(), |r, c| a[(r, c)] * scales[c] / scales[r])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A position–velocity matrix of an oscillator at 1 kHz: ω² = 4e7 beside 1. Balanced,
    /// its off-diagonal entries are within a factor 2 of each other, and the similarity is
    /// exact (the eigenvalues are unchanged bit for bit in the trace and determinant).
    #[test]
    fn balances_a_stiff_oscillator_exactly() {
        let w2 = (2.0 * std::f64::consts::PI * 1000.0f64).powi(2);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w2, -60.0]);
        let d = balancing_scales(&a);
        assert!(d.iter().all(|s| s.log2().fract() == 0.0), "powers of two: {d:?}");
        let b = balanced(&a, &d);
        let ratio = (b[(1, 0)] / b[(0, 1)]).abs();
        assert!(ratio > 0.25 && ratio < 4.0, "balanced {b}");
        assert_eq!(b[(0, 0)], a[(0, 0)]);
        assert_eq!(b[(1, 1)], a[(1, 1)]);
        assert_eq!(b[(0, 1)] * b[(1, 0)], a[(0, 1)] * a[(1, 0)]);
    }

    /// A second-order state matrix's scales from its lower half equal those of the general
    /// sums, bit for bit (sizes whose halves do and do not start at a lane boundary).
    #[test]
    fn second_order_sums_are_the_general_ones() {
        for n in [5, 6, 8] {
            let mut a = DMatrix::zeros(2 * n, 2 * n);
            for i in 0..n {
                a[(i, n + i)] = 1.0;
                for j in 0..n {
                    let w2 = (2.0 * std::f64::consts::PI * 0.7 * 3.0f64.powi(i as i32)).powi(2);
                    a[(n + i, j)] = if i == j { -w2 } else { 0.1 * w2 / (1 + i + 2 * j) as f64 };
                    a[(n + i, n + j)] = if i == j { -0.05 * w2.sqrt() } else { 0.01 * (i as f64 - j as f64) };
                }
            }
            assert_eq!(balancing_scales(&a), balance(&GeneralSums::new(&a)), "n = {n}");
            assert!(balancing_scales(&a).iter().any(|&s| s != 1.0));
        }
    }

    /// On a chain of oscillators from 0.5 Hz to 2 kHz (a mechanical state matrix with
    /// couplings), the scales are converged: no index's column and row sums of D⁻¹AD would
    /// shrink by 5 % if it were scaled by 2 or 1/2 (the stopping rule of Parlett & Reinsch).
    #[test]
    fn balanced_sums_are_converged() {
        let n = 5;
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            let w2 = (2.0 * std::f64::consts::PI * 0.5 * 15.0f64.powi(i as i32)).powi(2);
            a[(i, n + i)] = 1.0;
            a[(n + i, i)] = -w2;
            a[(n + i, n + i)] = -0.1 * w2.sqrt();
            if i + 1 < n {
                a[(n + i, i + 1)] = 0.3 * w2;
                a[(n + i + 1, i)] = 0.2 * w2;
            }
        }
        let d = balancing_scales(&a);
        let b = balanced(&a, &d);
        for i in 0..2 * n {
            let column: f64 = (0..2 * n).filter(|&k| k != i).map(|k| b[(k, i)].abs()).sum();
            let row: f64 = (0..2 * n).filter(|&k| k != i).map(|k| b[(i, k)].abs()).sum();
            for f in [2.0, 0.5] {
                assert!(column * f + row / f >= 0.95 * (column + row) * (1.0 - 1e-12), "index {i}: scaling by {f} would shrink {column} + {row}");
            }
        }
        assert!(d.iter().any(|&s| s != 1.0), "the spread of frequencies needs scaling: {d:?}");
    }
}
