//! Adaptive explicit Runge–Kutta integration with the Dormand–Prince 5(4) pair
//! (Dormand & Prince 1980; the coefficients as in Hairer, Nørsett & Wanner, *Solving
//! Ordinary Differential Equations I*, table II.5.2), for nonlinear models ẏ = f(t, y).
//!
//! The fifth-order solution is propagated (local extrapolation); the embedded fourth-order
//! solution gives the local error estimate, measured in the weighted RMS norm
//! `sqrt(mean((err_i / (atol + rtol·max(|y_i|, |y_new_i|)))²))`. A step is accepted when
//! that norm is ≤ 1; the next step size follows from a PI controller (Gustafsson), clamped
//! to [0.2, 5] times the current one. The first stage of a step equals the last stage of
//! the previous accepted step (FSAL), so an accepted step costs six evaluations of `f`.

/// Settings of the error control.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance per component (dimensionless).
    pub relative: f64,
    /// Absolute tolerance per component, in the unit of that component.
    pub absolute: f64,
    /// Largest step size [s] (also bounds the first step).
    pub max_step_s: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances { relative: 1e-8, absolute: 1e-10, max_step_s: 1e-2 }
    }
}

/// Counters of one or more calls of [`DormandPrince::integrate`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Statistics {
    pub accepted_steps: u64,
    pub rejected_steps: u64,
    pub evaluations: u64,
}

/// Why an integration stopped before its end time.
#[derive(Debug, Clone, PartialEq)]
pub enum IntegrationError {
    /// The step size fell below the floating-point resolution of the time.
    StepSizeUnderflow { time_s: f64, step_s: f64 },
    /// The right-hand side returned a non-finite value.
    NotFinite { time_s: f64 },
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::StepSizeUnderflow { time_s, step_s } => {
                write!(f, "step size {step_s:e} s too small at t = {time_s} s")
            }
            IntegrationError::NotFinite { time_s } => write!(f, "state derivative not finite at t = {time_s} s"),
        }
    }
}

impl std::error::Error for IntegrationError {}

// Butcher tableau of DOPRI5: the nodes c₂…c₆, each with its row a_i1…a_i,i−1.
const STAGES: [(f64, &[f64]); 5] = [
    (1.0 / 5.0, &[1.0 / 5.0]),
    (3.0 / 10.0, &[3.0 / 40.0, 9.0 / 40.0]),
    (4.0 / 5.0, &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0]),
    (8.0 / 9.0, &[19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0]),
    (1.0, &[9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0]),
];
// Fifth-order weights b₁, b₃, b₄, b₅, b₆ (b₂ = b₇ = 0; also row 7 of the tableau: FSAL).
const B: [f64; 5] = [35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0];
// Fifth minus fourth order weights e₁, e₃, e₄, e₅, e₆, e₇ (e₂ = 0): the error estimate.
const E: [f64; 6] = [71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

/// The integrator with its work buffers and the step size it would take next, so that
/// consecutive calls (communication steps) continue with the step size found so far.
#[derive(Debug, Clone)]
pub struct DormandPrince {
    pub tolerances: Tolerances,
    /// The step size proposed for the next step [s]; 0 lets the first call choose one.
    pub next_step_s: f64,
    /// Error norm of the last accepted step (for the PI controller).
    pub previous_error: f64,
    pub statistics: Statistics,
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
    y_new: Vec<f64>,
}

impl DormandPrince {
    pub fn new(dimension: usize, tolerances: Tolerances) -> Self {
        DormandPrince {
            tolerances,
            next_step_s: 0.0,
            previous_error: 1e-4,
            statistics: Statistics::default(),
            k: std::array::from_fn(|_| vec![0.0; dimension]),
            stage: vec![0.0; dimension],
            y_new: vec![0.0; dimension],
        }
    }

    fn weight(&self, a: f64, b: f64) -> f64 {
        self.tolerances.absolute + self.tolerances.relative * a.abs().max(b.abs())
    }

    /// An initial step size from the size of y and ẏ (Hairer et al., section II.4).
    fn initial_step(&self, y: &[f64], dy: &[f64], span: f64) -> f64 {
        let n = y.len().max(1) as f64;
        let (mut d0, mut d1) = (0.0, 0.0);
        for (yi, di) in y.iter().zip(dy) {
            let w = self.weight(*yi, *yi);
            d0 += (yi / w).powi(2);
            d1 += (di / w).powi(2);
        }
        let (d0, d1) = ((d0 / n).sqrt(), (d1 / n).sqrt());
        let h = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
        h.min(span).min(self.tolerances.max_step_s)
    }

    /// Integrate `y` from `t0` to `t1` (> t0) in place; `f(t, y, dy)` writes ẏ.
    /// The last step is shortened to end exactly at `t1`; the step size the controller
    /// wanted is kept for the next call.
    pub fn integrate(
        &mut self,
        mut f: impl FnMut(f64, &[f64], &mut [f64]),
        t0: f64,
        t1: f64,
        y: &mut [f64],
    ) -> Result<(), IntegrationError> {
        let n = y.len();
        assert_eq!(n, self.stage.len(), "state dimension differs from the integrator's");
        if t1 <= t0 || t1.is_nan() || t0.is_nan() {
            return Ok(());
        }
        let mut t = t0;
        f(t, y, &mut self.k[0]);
        self.statistics.evaluations += 1;
        if self.k[0].iter().any(|v| !v.is_finite()) {
            return Err(IntegrationError::NotFinite { time_s: t });
        }
        let mut h = if self.next_step_s > 0.0 { self.next_step_s } else { self.initial_step(y, &self.k[0], t1 - t0) };
        h = h.min(self.tolerances.max_step_s);
        loop {
            if h <= 4.0 * f64::EPSILON * t.abs().max(1e-300) {
                return Err(IntegrationError::StepSizeUnderflow { time_s: t, step_s: h });
            }
            // Stretch the step to t1 rather than leave a sliver of less than 1 % of h.
            let remaining = t1 - t;
            let last = 1.01 * h >= remaining;
            let step = if last { remaining } else { h };
            let error = self.try_step(&mut f, t, step, y);
            if error.is_nan() {
                // A stage was not finite: retry with a much smaller step.
                self.statistics.rejected_steps += 1;
                h = step * 0.1;
                continue;
            }
            // PI controller, exponents 0.7/5 and 0.4/5 (Hairer et al., II.4).
            let factor = if error == 0.0 {
                5.0
            } else {
                (0.9 * error.powf(-0.7 / 5.0) * self.previous_error.powf(0.4 / 5.0)).clamp(0.2, 5.0)
            };
            if error <= 1.0 {
                self.statistics.accepted_steps += 1;
                self.previous_error = error.max(1e-4);
                y.copy_from_slice(&self.y_new);
                self.k.swap(0, 6);
                t = if last { t1 } else { t + step };
                let proposed = (step * factor).min(self.tolerances.max_step_s);
                if last {
                    // Keep the controller's size unless this step was cut short to hit t1.
                    if step < h {
                        self.next_step_s = h;
                    } else {
                        self.next_step_s = proposed;
                    }
                    return Ok(());
                }
                h = proposed;
            } else {
                self.statistics.rejected_steps += 1;
                h = step * factor.min(1.0);
            }
        }
    }

    /// One trial step of size h from (t, y) with k[0] = f(t, y); writes y_new and k[6] and
    /// returns the error norm (NaN when a stage is not finite).
    #[allow(clippy::needless_range_loop)] // the stages combine several arrays per component
    fn try_step(&mut self, f: &mut impl FnMut(f64, &[f64], &mut [f64]), t: f64, h: f64, y: &[f64]) -> f64 {
        let n = y.len();
        for (s, (c, a)) in STAGES.iter().enumerate() {
            for i in 0..n {
                let mut sum = 0.0;
                for (j, aj) in a.iter().enumerate() {
                    sum += aj * self.k[j][i];
                }
                self.stage[i] = y[i] + h * sum;
            }
            let (_, rest) = self.k.split_at_mut(s + 1);
            f(t + c * h, &self.stage, &mut rest[0]);
        }
        let [b1, b3, b4, b5, b6] = B;
        for i in 0..n {
            self.y_new[i] =
                y[i] + h * (b1 * self.k[0][i] + b3 * self.k[2][i] + b4 * self.k[3][i] + b5 * self.k[4][i] + b6 * self.k[5][i]);
        }
        f(t + h, &self.y_new, &mut self.k[6]);
        self.statistics.evaluations += 6;
        let [e1, e3, e4, e5, e6, e7] = E;
        let mut sum = 0.0;
        for i in 0..n {
            let e = h
                * (e1 * self.k[0][i] + e3 * self.k[2][i] + e4 * self.k[3][i] + e5 * self.k[4][i] + e6 * self.k[5][i]
                    + e7 * self.k[6][i]);
            let w = self.weight(y[i], self.y_new[i]);
            sum += (e / w).powi(2);
        }
        let error = (sum / n.max(1) as f64).sqrt();
        if error.is_finite() && self.y_new.iter().all(|v| v.is_finite()) && self.k[6].iter().all(|v| v.is_finite()) {
            error
        } else {
            f64::NAN
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tolerances(rtol: f64) -> Tolerances {
        Tolerances { relative: rtol, absolute: rtol * 1e-2, max_step_s: 1.0 }
    }

    #[test]
    fn exponential_decay_matches_the_analytic_solution() {
        let mut dp = DormandPrince::new(1, tolerances(1e-10));
        let mut y = [1.0];
        dp.integrate(|_, y, dy| dy[0] = -2.0 * y[0], 0.0, 3.0, &mut y).unwrap();
        let exact = (-6.0f64).exp();
        assert!((y[0] - exact).abs() < 1e-10, "{} vs {exact}", y[0]);
    }

    #[test]
    fn harmonic_oscillator_matches_the_analytic_solution_over_many_periods() {
        // ẍ = −ω² x, x(0) = 1, ẋ(0) = 0: x = cos ωt.
        let omega = 2.0 * std::f64::consts::PI * 10.0;
        let mut dp = DormandPrince::new(2, tolerances(1e-9));
        let mut y = [1.0, 0.0];
        let t_end = 5.0;
        dp.integrate(|_, y, dy| {
            dy[0] = y[1];
            dy[1] = -omega * omega * y[0];
        }, 0.0, t_end, &mut y)
        .unwrap();
        let exact = (omega * t_end).cos();
        assert!((y[0] - exact).abs() < 1e-5, "{} vs {exact}", y[0]);
        // Energy ½ẋ² + ½ω²x² stays at ½ω².
        let energy = 0.5 * y[1] * y[1] + 0.5 * omega * omega * y[0] * y[0];
        assert!((energy / (0.5 * omega * omega) - 1.0).abs() < 1e-5);
    }

    #[test]
    fn the_error_shrinks_with_the_tolerance_at_about_fifth_order() {
        // ẏ = y cos t, y(0) = 1: y = exp(sin t).
        let error_at = |rtol: f64| {
            let mut dp = DormandPrince::new(1, Tolerances { relative: rtol, absolute: rtol, max_step_s: 1.0 });
            let mut y = [1.0];
            dp.integrate(|t, y, dy| dy[0] = y[0] * t.cos(), 0.0, 10.0, &mut y).unwrap();
            ((y[0] - 10f64.sin().exp()).abs(), dp.statistics.accepted_steps)
        };
        let (coarse, n_coarse) = error_at(1e-5);
        let (fine, n_fine) = error_at(1e-9);
        assert!(fine < coarse / 100.0, "error {coarse:e} → {fine:e}");
        assert!(fine < 1e-8, "{fine:e}");
        // Four decades of tolerance cost about 10^(4/5) ≈ 6 times the steps for a 5th-order method.
        let ratio = n_fine as f64 / n_coarse as f64;
        assert!((3.0..12.0).contains(&ratio), "steps {n_coarse} → {n_fine}");
    }

    #[test]
    fn splitting_the_interval_gives_the_same_result_within_tolerance() {
        let rhs = |_: f64, y: &[f64], dy: &mut [f64]| {
            dy[0] = y[1];
            dy[1] = -y[0] - 0.1 * y[1] - y[0].powi(3);
        };
        let mut whole = [1.0, 0.0];
        DormandPrince::new(2, tolerances(1e-10)).integrate(rhs, 0.0, 4.0, &mut whole).unwrap();
        let mut split = [1.0, 0.0];
        let mut dp = DormandPrince::new(2, tolerances(1e-10));
        for k in 0..400 {
            dp.integrate(rhs, k as f64 * 0.01, (k + 1) as f64 * 0.01, &mut split).unwrap();
        }
        assert!((whole[0] - split[0]).abs() < 1e-8 && (whole[1] - split[1]).abs() < 1e-8, "{whole:?} vs {split:?}");
    }

    #[test]
    fn a_non_finite_derivative_is_reported() {
        let mut dp = DormandPrince::new(1, tolerances(1e-6));
        let mut y = [1.0];
        let r = dp.integrate(|_, _, dy| dy[0] = f64::NAN, 0.0, 1.0, &mut y);
        assert!(matches!(r, Err(IntegrationError::NotFinite { .. })), "{r:?}");
    }
}
