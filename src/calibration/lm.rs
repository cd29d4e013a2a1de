//! A compact bounded Levenberg–Marquardt least-squares solver.
//!
//! Minimises ½‖r(u)‖² over a box u ∈ [0, 1]ⁿ (callers map physical parameters to unit
//! coordinates, linearly or logarithmically). Jacobian by forward differences; step from
//! (JᵀJ + λ diag(JᵀJ) + λ·1e-9 I) δ = −Jᵀr; steps are projected onto the box; λ is divided by 3
//! on success and multiplied by 4 on failure (Marquardt's scaling, Nielsen-like update).

use nalgebra::{DMatrix, DVector};

pub struct LmResult {
    pub u: Vec<f64>,
    pub cost: f64,
    pub evaluations: usize,
    pub iterations: usize,
}

/// `residual(u)` returns None when the model cannot be evaluated there (treated as a failed step).
pub fn minimise(residual: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>, u0: &[f64], max_iterations: usize) -> Option<LmResult> {
    let n = u0.len();
    let mut u: Vec<f64> = u0.iter().map(|v| v.clamp(0.0, 1.0)).collect();
    let mut r = residual(&u)?;
    let mut evaluations = 1;
    let cost_of = |r: &[f64]| 0.5 * r.iter().map(|v| v * v).sum::<f64>();
    let mut cost = cost_of(&r);
    let mut lambda = 1e-2;
    let mut iterations = 0;
    if n == 0 {
        return Some(LmResult { u, cost, evaluations, iterations });
    }
    'outer: for _ in 0..max_iterations {
        iterations += 1;
        let j = jacobian(residual, &u, &r)?;
        evaluations += n;
        let rv = DVector::from_column_slice(&r);
        let mut jtj = j.transpose() * &j;
        let mut g = j.transpose() * &rv;
        // A coordinate on a bound that the descent −g pushes outwards is held for this step
        // (active set): left in, its clamped share of the step would spoil the others'.
        for k in 0..n {
            if (u[k] <= 0.0 && g[k] > 0.0) || (u[k] >= 1.0 && g[k] < 0.0) {
                g[k] = 0.0;
                for i in 0..n {
                    jtj[(k, i)] = 0.0;
                    jtj[(i, k)] = 0.0;
                }
                jtj[(k, k)] = 1.0;
            }
        }
        if g.amax() < 1e-12 {
            break;
        }
        for _ in 0..8 {
            let mut a = jtj.clone();
            for k in 0..n {
                a[(k, k)] += lambda * (jtj[(k, k)] + 1e-9);
            }
            let Some(delta) = a.lu().solve(&(-&g)) else {
                lambda *= 4.0;
                continue;
            };
            let trial: Vec<f64> = (0..n).map(|k| (u[k] + delta[k]).clamp(0.0, 1.0)).collect();
            let step: f64 = (0..n).map(|k| (trial[k] - u[k]).abs()).fold(0.0, f64::max);
            match residual(&trial) {
                Some(rt) => {
                    evaluations += 1;
                    let ct = cost_of(&rt);
                    if ct < cost {
                        let gain = (cost - ct) / cost.max(1e-300);
                        u = trial;
                        r = rt;
                        cost = ct;
                        lambda = (lambda / 3.0).max(1e-7);
                        if gain < 1e-6 || step < 1e-7 {
                            break 'outer;
                        }
                        continue 'outer;
                    }
                    lambda *= 4.0;
                }
                None => {
                    evaluations += 1;
                    lambda *= 4.0;
                }
            }
            if step < 1e-9 {
                break 'outer;
            }
        }
        break;
    }
    Some(LmResult { u, cost, evaluations, iterations })
}

/// Jacobian of `residual` at `u` (where it is `r`) by forward differences in unit
/// coordinates, step 1e-4 (backwards at the upper bound).
pub fn jacobian(residual: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>, u: &[f64], r: &[f64]) -> Option<DMatrix<f64>> {
    let (m, n) = (r.len(), u.len());
    let mut j = DMatrix::zeros(m, n);
    for k in 0..n {
        let h = 1e-4;
        let mut up = u.to_vec();
        let sign = if up[k] + h > 1.0 { -1.0 } else { 1.0 };
        up[k] += sign * h;
        let rk = residual(&up)?;
        for i in 0..m {
            j[(i, k)] = (rk[i] - r[i]) / (sign * h);
        }
    }
    Some(j)
}

#[cfg(test)]
mod tests {
    #[test]
    fn fits_an_exponential_within_bounds() {
        // y = a·exp(−b t), a = 0.7, b = 0.3 in unit coordinates.
        let ts: Vec<f64> = (0..20).map(|i| i as f64 * 0.5).collect();
        let data: Vec<f64> = ts.iter().map(|t| 0.7 * (-0.3 * t).exp()).collect();
        let mut res = |u: &[f64]| Some(ts.iter().zip(&data).map(|(t, y)| u[0] * (-u[1] * t).exp() - y).collect());
        let out = super::minimise(&mut res, &[0.2, 0.9], 100).unwrap();
        assert!((out.u[0] - 0.7).abs() < 1e-5 && (out.u[1] - 0.3).abs() < 1e-5, "{:?}", out.u);
    }
}
