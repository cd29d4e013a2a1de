//! A compact bounded Levenberg–Marquardt least-squares solver.
//!
//! Minimises ½‖r(u)‖² over a box u ∈ [0, 1]ⁿ (callers map physical parameters to unit
//! coordinates, linearly or logarithmically). Jacobian by forward differences, carried
//! between them by Broyden's rank-1 update over a few accepted steps; step from
//! (JᵀJ + λ diag(JᵀJ) + λ·1e-9 I) δ = −Jᵀr; steps are projected onto the box; λ is divided by 3
//! on success and multiplied by 4 on failure (Marquardt's scaling, Nielsen-like update).

use nalgebra::{DMatrix, DVector};

pub struct LmResult {
    pub u: Vec<f64>,
    pub cost: f64,
    pub evaluations: usize,
    pub iterations: usize,
}

/// Iterations a Jacobian is carried by Broyden's rank-1 update before it is computed
/// again by finite differences (see [`minimise`]).
pub const BROYDEN_ITERATIONS: usize = 2;

/// `residual(u)` returns None when the model cannot be evaluated there (treated as a failed step).
///
/// The forward-difference Jacobian (n evaluations) is computed at the start and then every
/// [`BROYDEN_ITERATIONS`] + 1 accepted steps; in between it follows each accepted step δ by
/// Broyden's update J += (Δr − Jδ)δᵀ/δᵀδ (one evaluation an iteration instead of n + 1).
/// An updated Jacobian is never the last word: when no step lowers the cost, or the gradient
/// vanishes, the Jacobian is computed afresh and the iteration repeated before the fit stops.
pub fn minimise(residual: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>, u0: &[f64], max_iterations: usize) -> Option<LmResult> {
    minimise_carrying(residual, u0, max_iterations, BROYDEN_ITERATIONS)
}

/// [`minimise`] with the Jacobian carried over `broyden_iterations` accepted steps (0: a
/// finite-difference Jacobian at every iteration).
fn minimise_carrying(residual: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>, u0: &[f64], max_iterations: usize, broyden_iterations: usize) -> Option<LmResult> {
    let n = u0.len();
    let mut u: Vec<f64> = u0.iter().map(|v| v.clamp(0.0, 1.0)).collect();
    let mut r = residual(&u)?;
    let mut evaluations = 1;
    let mut cost = cost_of(&r);
    let mut lambda = 1e-2;
    let mut iterations = 0;
    if n == 0 {
        return Some(LmResult { u, cost, evaluations, iterations });
    }
    // (Jacobian, accepted steps since it was computed by finite differences)
    let mut carried: Option<(DMatrix<f64>, usize)> = None;
    while iterations < max_iterations {
        iterations += 1;
        let (j, age) = match carried.take() {
            Some((j, age)) if age <= broyden_iterations => (j, age),
            _ => {
                evaluations += n;
                (jacobian(residual, &u, &r)?, 0)
            }
        };
        let (jtj, g) = normal_equations(&j, &r, &u);
        if g.amax() < 1e-12 {
            if age == 0 {
                break;
            }
            continue;
        }
        let (outcome, tried) = damped_step(residual, &u, cost, &jtj, &g, &mut lambda);
        evaluations += tried;
        let Some((trial, rt, step)) = outcome else {
            // No step lowered the cost: stop on a fresh Jacobian, else compute one and retry.
            if age == 0 {
                break;
            }
            continue;
        };
        let ct = cost_of(&rt);
        let gain = (cost - ct) / cost.max(1e-300);
        carried = Some((broyden_update(j, &u, &trial, &r, &rt), age + 1));
        (u, r, cost) = (trial, rt, ct);
        if gain < 1e-6 || step < 1e-7 {
            break;
        }
    }
    Some(LmResult { u, cost, evaluations, iterations })
}

fn cost_of(r: &[f64]) -> f64 {
    0.5 * r.iter().map(|v| v * v).sum::<f64>()
}

/// JᵀJ and Jᵀr, with a coordinate on a bound that the descent −g pushes outwards held for
/// this step (active set): left in, its clamped share of the step would spoil the others'.
fn normal_equations(j: &DMatrix<f64>, r: &[f64], u: &[f64]) -> (DMatrix<f64>, DVector<f64>) {
    let n = u.len();
    let rv = DVector::from_column_slice(r);
    let mut jtj = j.transpose() * j;
    let mut g = j.transpose() * &rv;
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
    (jtj, g)
}

/// Up to 8 damped steps from `u`, λ divided by 3 on the first that lowers the cost and
/// multiplied by 4 on each that does not: (the accepted point, its residual and the step's
/// largest coordinate change), or None; and the evaluations spent.
fn damped_step(residual: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>, u: &[f64], cost: f64, jtj: &DMatrix<f64>, g: &DVector<f64>, lambda: &mut f64) -> (Option<(Vec<f64>, Vec<f64>, f64)>, usize) {
    let n = u.len();
    let mut evaluations = 0;
    for _ in 0..8 {
        let mut a = jtj.clone();
        for k in 0..n {
            a[(k, k)] += *lambda * (jtj[(k, k)] + 1e-9);
        }
        let Some(delta) = a.lu().solve(&(-g)) else {
            *lambda *= 4.0;
            continue;
        };
        let trial: Vec<f64> = (0..n).map(|k| (u[k] + delta[k]).clamp(0.0, 1.0)).collect();
        let step: f64 = (0..n).map(|k| (trial[k] - u[k]).abs()).fold(0.0, f64::max);
        evaluations += 1;
        if let Some(rt) = residual(&trial) {
            if cost_of(&rt) < cost {
                *lambda = (*lambda / 3.0).max(1e-7);
                return (Some((trial, rt, step)), evaluations);
            }
        }
        *lambda *= 4.0;
        if step < 1e-9 {
            break;
        }
    }
    (None, evaluations)
}

/// Broyden's rank-1 update of the Jacobian `j` at `u` (residual `r`) to the accepted point
/// `next` (residual `r_next`): the secant condition J·δ = Δr holds after it.
fn broyden_update(mut j: DMatrix<f64>, u: &[f64], next: &[f64], r: &[f64], r_next: &[f64]) -> DMatrix<f64> {
    let delta = DVector::from_iterator(u.len(), u.iter().zip(next).map(|(a, b)| b - a));
    let dd = delta.dot(&delta);
    if dd > 0.0 {
        let dr = DVector::from_iterator(r.len(), r.iter().zip(r_next).map(|(a, b)| b - a));
        let defect = dr - &j * &delta;
        j.ger(1.0 / dd, &defect, &delta, 1.0);
    }
    j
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

    /// Broyden's updates between finite-difference Jacobians reach the optimum of a
    /// two-exponential fit (4 parameters, coupled and curved) to the same precision as a
    /// fresh Jacobian every iteration, with fewer evaluations of the residual.
    #[test]
    fn broyden_updates_reach_the_same_optimum_with_fewer_evaluations() {
        let ts: Vec<f64> = (0..40).map(|i| i as f64 * 0.25).collect();
        let model = |u: &[f64], t: f64| u[0] * (-2.0 * u[1] * t).exp() + u[2] * (-0.2 * u[3] * t).exp();
        let truth = [0.6, 0.7, 0.4, 0.3];
        let data: Vec<f64> = ts.iter().map(|&t| model(&truth, t)).collect();
        let mut res = |u: &[f64]| Some(ts.iter().zip(&data).map(|(&t, y)| model(u, t) - y).collect());
        let start = [0.3, 0.4, 0.7, 0.6];
        let fresh = super::minimise_carrying(&mut res, &start, 200, 0).unwrap();
        let carried = super::minimise_carrying(&mut res, &start, 200, super::BROYDEN_ITERATIONS).unwrap();
        for (k, t) in truth.iter().enumerate() {
            assert!((fresh.u[k] - t).abs() < 1e-4 && (carried.u[k] - t).abs() < 1e-4, "fresh {:?}, carried {:?}", fresh.u, carried.u);
        }
        assert!(carried.evaluations < fresh.evaluations, "evaluations: carried {}, fresh {}", carried.evaluations, fresh.evaluations);
    }
}
