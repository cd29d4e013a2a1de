//! The frequency response of a state-space model at many frequencies from one Hessenberg
//! reduction: A = Q H Qᵀ with Q orthogonal and H upper Hessenberg (zero below the first
//! subdiagonal), so
//!
//! H(jω) = (C Q) (jωI − H)⁻¹ (Qᵀ B) + D,
//!
//! and each frequency is an elimination on a Hessenberg matrix (one row pair per column,
//! pivoting between the two) and a back substitution: about 1.5 n² complex products per
//! input, against n³/3 for the LU of [`StateSpace::frequency_response`]. The reduction (a
//! fixed number of Householder reflections, it cannot fail) costs about two of those LU
//! solves. A is balanced first (exact power-of-2 scaling of the states), so the
//! orthogonal reduction's rounding is relative to each state's own scale.
//!
//! `benches/step.rs` (`calibration_frf/…`) measures it against the per-frequency solves.

use super::state_space::{StateSpace, StateSpaceError};
use nalgebra::{Complex, DMatrix};

/// The factors of one model for the chosen outputs and inputs (see the module documentation).
#[derive(Debug, Clone)]
pub struct FrequencySweep {
    /// States.
    n: usize,
    /// −H by rows, of S⁻¹AS = Q H Qᵀ (H upper Hessenberg; S the balancing scale).
    minus_h_by_rows: Vec<f64>,
    /// (C S Q)ᵀ of the chosen outputs: one contiguous column per output (states × outputs).
    output_map_t: DMatrix<f64>,
    /// Qᵀ S⁻¹ B of the chosen inputs (states × inputs).
    input_map: DMatrix<f64>,
    /// D of the chosen outputs and inputs.
    feedthrough: DMatrix<f64>,
}

impl FrequencySweep {
    /// Decomposes the model's A once, for the outputs and inputs given by index.
    pub fn new(model: &StateSpace, outputs: &[usize], inputs: &[usize]) -> Result<FrequencySweep, StateSpaceError> {
        let n = model.state_count();
        if let Some(&bad) = outputs.iter().find(|&&o| o >= model.output_count()) {
            return Err(StateSpaceError::Dimensions(format!("output index {bad} of {} outputs", model.output_count())));
        }
        if let Some(&bad) = inputs.iter().find(|&&i| i >= model.input_count()) {
            return Err(StateSpaceError::Dimensions(format!("input index {bad} of {} inputs", model.input_count())));
        }
        let (a, scale) = balanced(&model.a);
        // H = C (jωI − A)⁻¹ B = (C S)(jωI − S⁻¹AS)⁻¹(S⁻¹B)
        let mut c = model.c.select_rows(outputs);
        let mut b = model.b.select_columns(inputs);
        for (i, &s) in scale.iter().enumerate() {
            c.column_mut(i).scale_mut(s);
            b.row_mut(i).scale_mut(1.0 / s);
        }
        let (q, hessenberg) = if n == 0 { (a.clone(), a) } else { nalgebra::linalg::Hessenberg::new(a).unpack() };
        Ok(FrequencySweep {
            n,
            minus_h_by_rows: hessenberg.transpose().iter().map(|v| -v).collect(),
            output_map_t: (c * &q).transpose(),
            input_map: q.transpose() * b,
            feedthrough: model.d.select_rows(outputs).select_columns(inputs),
        })
    }

    /// H(jω) at `frequency_hz` (chosen outputs × chosen inputs).
    pub fn response(&self, frequency_hz: f64) -> Result<DMatrix<Complex<f64>>, StateSpaceError> {
        self.response_with(frequency_hz, &mut vec![Complex::new(0.0, 0.0); self.n * self.n])
    }

    /// H(jω) at each of `frequencies_hz`, with one work space for all of them.
    pub fn responses(&self, frequencies_hz: &[f64]) -> Result<Vec<DMatrix<Complex<f64>>>, StateSpaceError> {
        let mut system = vec![Complex::new(0.0, 0.0); self.n * self.n];
        frequencies_hz.iter().map(|&f| self.response_with(f, &mut system)).collect()
    }

    /// H(jω) at `frequency_hz`, `system` the n×n work space of [`FrequencySweep::solve`].
    fn response_with(&self, frequency_hz: f64, system: &mut [Complex<f64>]) -> Result<DMatrix<Complex<f64>>, StateSpaceError> {
        let jw = Complex::new(0.0, 2.0 * std::f64::consts::PI * frequency_hz);
        let singular = StateSpaceError::SingularAtFrequency { frequency_hz };
        let (outputs, inputs) = self.feedthrough.shape();
        let mut h = self.feedthrough.map(|v| Complex::new(v, 0.0));
        let mut z: Vec<Complex<f64>> = Vec::with_capacity(self.n);
        for input in 0..inputs {
            z.clear();
            z.extend(self.input_map.column(input).iter().map(|&v| Complex::new(v, 0.0)));
            self.solve(jw, system, &mut z).ok_or(singular.clone())?;
            for output in 0..outputs {
                let row = self.output_map_t.column(output);
                h[(output, input)] += row.iter().zip(&z).map(|(&c, &x)| x * c).sum::<Complex<f64>>();
            }
        }
        if h.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
            return Err(singular);
        }
        Ok(h)
    }

    /// Solves (jωI − H) z = r in place: Gaussian elimination down the subdiagonal (each
    /// column has one entry to eliminate; the larger of the two rows is the pivot), then back
    /// substitution. `system` is the n×n work space (row-major; only the Hessenberg part is
    /// written and read). None where jωI − H is singular.
    fn solve(&self, jw: Complex<f64>, system: &mut [Complex<f64>], r: &mut [Complex<f64>]) -> Option<()> {
        let n = self.n;
        for i in 0..n {
            let first = i.saturating_sub(1);
            for (target, &v) in system[i * n + first..(i + 1) * n].iter_mut().zip(&self.minus_h_by_rows[i * n + first..(i + 1) * n]) {
                *target = Complex::new(v, 0.0);
            }
            system[i * n + i] += jw;
        }
        for i in 0..n.saturating_sub(1) {
            let (upper, lower) = system.split_at_mut((i + 1) * n);
            let (pivot_row, next_row) = (&mut upper[i * n..], &mut lower[..n]);
            if next_row[i].norm_sqr() > pivot_row[i].norm_sqr() {
                pivot_row[i..].swap_with_slice(&mut next_row[i..]);
                r.swap(i, i + 1);
            }
            if pivot_row[i].norm_sqr() == 0.0 {
                return None;
            }
            let f = next_row[i] / pivot_row[i];
            for (target, &v) in next_row[i + 1..].iter_mut().zip(&pivot_row[i + 1..]) {
                *target -= f * v;
            }
            r[i + 1] = r[i + 1] - f * r[i];
        }
        for i in (0..n).rev() {
            let row = &system[i * n..(i + 1) * n];
            if row[i].norm_sqr() == 0.0 {
                return None;
            }
            let s = row[i + 1..].iter().zip(&r[i + 1..]).fold(r[i], |s, (&a, &z)| s - a * z);
            r[i] = s / row[i];
        }
        Some(())
    }
}

/// S⁻¹AS with S = diag(scale) of powers of 2 (so exact) that make each state's row and column
/// of comparable size (the balancing of Parlett and Reinsch, as LAPACK's dgebal without
/// permutations). The seated body's A spans eight decades (displacement rows hold 1, the
/// acceleration rows stiffness over mass up to 3·10⁸ 1/s²); unbalanced, an orthogonal
/// reduction's rounding, relative to the largest entry, showed in its FRF at 10⁻⁷.
fn balanced(a: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    const RADIX: f64 = 2.0;
    let n = a.nrows();
    let mut a = a.clone();
    let mut scale = vec![1.0; n];
    for _ in 0..BALANCING_SWEEPS {
        let mut converged = true;
        for i in 0..n {
            let column: f64 = (0..n).filter(|&j| j != i).map(|j| a[(j, i)].abs()).sum();
            let row: f64 = (0..n).filter(|&j| j != i).map(|j| a[(i, j)].abs()).sum();
            if column == 0.0 || row == 0.0 {
                continue;
            }
            let (mut f, mut c) = (1.0, column);
            while c < row / RADIX {
                f *= RADIX;
                c *= RADIX * RADIX;
            }
            while c > row * RADIX {
                f /= RADIX;
                c /= RADIX * RADIX;
            }
            if (c + row) / f < 0.95 * (column + row) {
                converged = false;
                scale[i] *= f;
                a.row_mut(i).scale_mut(1.0 / f);
                a.column_mut(i).scale_mut(f);
            }
        }
        if converged {
            break;
        }
    }
    (a, scale)
}

/// At most this many balancing sweeps over the states (it converges in a few).
const BALANCING_SWEEPS: usize = 50;

#[cfg(test)]
mod tests {
    use super::*;

    /// Two masses on springs and dampers (complex pairs), a first-order lag (real pole) and a
    /// double integrator (a defective pole at 0): the sweep equals the LU path.
    #[test]
    fn equals_the_lu_frequency_response() {
        let a = DMatrix::from_row_slice(
            7,
            7,
            &[
                0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, //
                0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, //
                -2000.0, 1000.0, -3.0, 1.0, 0.0, 0.0, 0.0, //
                1000.0, -1500.0, 1.0, -2.0, 0.0, 0.0, 0.5, //
                0.0, 0.0, 0.0, 0.0, -40.0, 0.0, 0.0, //
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, //
                0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            ],
        );
        let b = DMatrix::from_row_slice(7, 2, &[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.3, 40.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        let c = DMatrix::from_fn(3, 7, |i, j| ((i * 7 + j) as f64 * 0.37).sin());
        let d = DMatrix::from_row_slice(3, 2, &[0.1, 0.0, 0.0, -0.2, 0.0, 0.0]);
        let model = StateSpace::unnamed(a, b, c, d);
        let sweep = FrequencySweep::new(&model, &[2, 0], &[1, 0]).unwrap();
        for f in [0.01, 0.5, 5.0, 5.6, 7.1, 30.0, 400.0] {
            let lu = model.frequency_response(f).unwrap();
            let h = sweep.response(f).unwrap();
            for (r, o) in [2, 0].into_iter().enumerate() {
                for (k, i) in [1, 0].into_iter().enumerate() {
                    let (got, want) = (h[(r, k)], lu[(o, i)]);
                    assert!((got - want).norm() <= 1e-12 * want.norm().max(1e-12), "{f} Hz y{o}/u{i}: {got} vs {want}");
                }
            }
        }
    }

    #[test]
    fn refuses_indices_out_of_range_and_a_pole_on_the_axis() {
        let model = StateSpace::unnamed(DMatrix::from_element(1, 1, 0.0), DMatrix::from_element(1, 1, 1.0), DMatrix::from_element(1, 1, 1.0), DMatrix::zeros(1, 1));
        assert!(matches!(FrequencySweep::new(&model, &[1], &[0]), Err(StateSpaceError::Dimensions(_))));
        assert!(matches!(FrequencySweep::new(&model, &[0], &[3]), Err(StateSpaceError::Dimensions(_))));
        let sweep = FrequencySweep::new(&model, &[0], &[0]).unwrap();
        assert!(matches!(sweep.response(0.0), Err(StateSpaceError::SingularAtFrequency { .. })));
        assert!((sweep.response(1.0).unwrap()[(0, 0)] - Complex::new(0.0, -1.0 / (2.0 * std::f64::consts::PI))).norm() < 1e-15);
    }
}
