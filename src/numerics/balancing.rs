//! Diagonal balancing of a state matrix by powers of two (exact in floating point), for the
//! dense and the modal discretisation alike.

use nalgebra::DMatrix;

/// Powers of two dᵢ such that D⁻¹AD has rows and columns of like norms (Parlett & Reinsch's
/// balancing; exact in floating point). A mechanical state matrix mixes positions and
/// velocities, its entries spanning ω² ≈ 1e8 to 1: unbalanced, the Schur form's backward
/// error ε‖A‖ would swamp the slow modes.
pub fn balancing_scales(a: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut d = vec![1.0f64; n];
    let mut b = a.clone();
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let (column, row) = off_diagonal_sums(&mut b, i);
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
                // Column i times f, row i divided by f.
                // (1/f is exact for a power of two: a product, not a division per entry.)
                b.column_mut(i).scale_mut(f);
                b.row_mut(i).scale_mut(1.0 / f);
            }
        }
        if converged {
            break;
        }
    }
    d
}

/// Σ_{k≠i} |b_ki| and Σ_{k≠i} |b_ik|, each in four interleaved partial sums (independent
/// additions, not one chain of n), with the diagonal entry set aside meanwhile (adding its
/// zero changes no sum). The matrix is stored by columns: the column is one slice, the row a
/// stride through them.
fn off_diagonal_sums(b: &mut DMatrix<f64>, i: usize) -> (f64, f64) {
    let n = b.nrows();
    let diagonal = std::mem::replace(&mut b[(i, i)], 0.0);
    let entries = b.as_slice();
    let (mut column, mut row) = ([0.0f64; 4], [0.0f64; 4]);
    for (chunk, start) in entries[i * n..(i + 1) * n].chunks(4).zip((0..n).step_by(4)) {
        for (lane, (&v, k)) in chunk.iter().zip(start..).enumerate() {
            column[lane] += v.abs();
            row[lane] += entries[k * n + i].abs();
        }
    }
    b[(i, i)] = diagonal;
    let total = |s: [f64; 4]| (s[0] + s[1]) + (s[2] + s[3]);
    (total(column), total(row))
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
}
