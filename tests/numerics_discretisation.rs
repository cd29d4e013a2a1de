//! Exact discretisation against closed-form solutions of damped oscillators.

use nalgebra::{DMatrix, DVector};
use seated_human::numerics::discretisation::{discretise, DiscretisationError, Simulator, DISCRETISATION_CACHE_CAPACITY};
use seated_human::numerics::state_space::StateSpace;
use std::f64::consts::PI;

/// 1-DOF q̈ + 2ζω q̇ + ω² q = u, states [q, q̇], output q.
fn oscillator(omega: f64, zeta: f64) -> StateSpace {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -omega * omega, -2.0 * zeta * omega]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let c = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
    StateSpace::unnamed(a, b, c, DMatrix::zeros(1, 1))
}

/// e^{At} of the 1-DOF oscillator (underdamped).
fn oscillator_exp(omega: f64, zeta: f64, t: f64) -> [[f64; 2]; 2] {
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let decay = (-zeta * omega * t).exp();
    let (s, c) = (wd * t).sin_cos();
    let r = zeta * omega / wd;
    [[decay * (c + r * s), decay * s / wd], [-decay * omega * omega / wd * s, decay * (c - r * s)]]
}

/// Exact [q, q̇](t) for u(t) = u0 + u1 t + u2 t²/2 from x0: polynomial particular solution
/// plus the homogeneous solution matching the initial state.
fn oscillator_solution(omega: f64, zeta: f64, x0: [f64; 2], u: [f64; 3], t: f64) -> [f64; 2] {
    let w2 = omega * omega;
    let c2 = u[2] / (2.0 * w2);
    let c1 = (u[1] - 4.0 * zeta * omega * c2) / w2;
    let c0 = (u[0] - 2.0 * c2 - 2.0 * zeta * omega * c1) / w2;
    let particular = |t: f64| [c0 + c1 * t + c2 * t * t, c1 + 2.0 * c2 * t];
    let p0 = particular(0.0);
    let e = oscillator_exp(omega, zeta, t);
    let d = [x0[0] - p0[0], x0[1] - p0[1]];
    let pt = particular(t);
    [pt[0] + e[0][0] * d[0] + e[0][1] * d[1], pt[1] + e[1][0] * d[0] + e[1][1] * d[1]]
}

fn relative_error(actual: f64, expected: f64, scale: f64) -> f64 {
    (actual - expected).abs() / scale
}

#[test]
fn one_dof_step_ramp_and_quadratic_inputs_match_closed_form() {
    let (omega, zeta) = (2.0 * PI * 4.0, 0.12);
    let model = oscillator(omega, zeta);
    let x0 = [0.01, -0.3];
    for (label, u) in [("step", [2.0, 0.0, 0.0]), ("ramp", [0.5, 3.0, 0.0]), ("quadratic", [0.5, -1.0, 7.0])] {
        for h in [1e-4, 1e-3, 1e-2, 0.1, 1.0] {
            let d = discretise(&model.a, &model.b, h).unwrap();
            let x = DVector::from_row_slice(&x0);
            let next = &d.phi * x + &d.gamma0 * u[0] + &d.gamma1 * u[1] + &d.gamma2 * u[2];
            let exact = oscillator_solution(omega, zeta, x0, u, h);
            let q_scale = exact[0].abs().max(1e-3);
            let v_scale = exact[1].abs().max(1e-3 * omega);
            assert!(relative_error(next[0], exact[0], q_scale) < 1e-11, "{label} h={h}: q {} vs {}", next[0], exact[0]);
            assert!(relative_error(next[1], exact[1], v_scale) < 1e-11, "{label} h={h}: v {} vs {}", next[1], exact[1]);
        }
    }
}

#[test]
fn stiff_two_dof_at_long_step_matches_closed_form() {
    // Coupled 2-DOF: M = I, K = R diag(ω²) Rᵀ, C = R diag(2ζω) Rᵀ with a rotation R; modes
    // at 2 Hz and 1 kHz. One step of 0.1 s spans 100 periods of the stiff mode.
    let omegas = [2.0 * PI * 2.0, 2.0 * PI * 1000.0];
    let zetas = [0.1, 0.002];
    let angle: f64 = 0.6;
    let r = DMatrix::from_row_slice(2, 2, &[angle.cos(), -angle.sin(), angle.sin(), angle.cos()]);
    let k = &r * DMatrix::from_diagonal(&DVector::from_iterator(2, omegas.iter().map(|w| w * w))) * r.transpose();
    let c = &r * DMatrix::from_diagonal(&DVector::from_iterator(2, (0..2).map(|i| 2.0 * zetas[i] * omegas[i]))) * r.transpose();
    let mut a = DMatrix::zeros(4, 4);
    a.view_mut((0, 2), (2, 2)).fill_with_identity();
    a.view_mut((2, 0), (2, 2)).copy_from(&(-k));
    a.view_mut((2, 2), (2, 2)).copy_from(&(-c));
    let mut b = DMatrix::zeros(4, 2);
    b.view_mut((2, 0), (2, 2)).fill_with_identity();

    let q0 = DVector::from_row_slice(&[1e-3, -2e-3]);
    let v0 = DVector::from_row_slice(&[0.5, 0.2]);
    let u = [DVector::from_row_slice(&[3.0, -1.0]), DVector::from_row_slice(&[10.0, 4.0]), DVector::from_row_slice(&[-50.0, 80.0])];
    for h in [1e-3, 1e-2, 0.1] {
        let d = discretise(&a, &b, h).unwrap();
        let mut x = DVector::zeros(4);
        x.rows_mut(0, 2).copy_from(&q0);
        x.rows_mut(2, 2).copy_from(&v0);
        let next = &d.phi * &x + &d.gamma0 * &u[0] + &d.gamma1 * &u[1] + &d.gamma2 * &u[2];
        // Modal coordinates η = Rᵀ q, forcing Rᵀ u.
        let eta0 = r.transpose() * &q0;
        let deta0 = r.transpose() * &v0;
        let f: Vec<DVector<f64>> = u.iter().map(|ui| r.transpose() * ui).collect();
        let mut eta = DVector::zeros(2);
        let mut deta = DVector::zeros(2);
        for i in 0..2 {
            let s = oscillator_solution(omegas[i], zetas[i], [eta0[i], deta0[i]], [f[0][i], f[1][i], f[2][i]], h);
            eta[i] = s[0];
            deta[i] = s[1];
        }
        let q = &r * eta;
        let v = &r * deta;
        let q_scale = q.amax().max(1e-4);
        let v_scale = v.amax().max(1e-2);
        for i in 0..2 {
            assert!(relative_error(next[i], q[i], q_scale) < 1e-10, "h={h} q{i}: {} vs {}", next[i], q[i]);
            assert!(relative_error(next[2 + i], v[i], v_scale) < 1e-10, "h={h} v{i}: {} vs {}", next[2 + i], v[i]);
        }
    }
}

#[test]
fn transition_matrix_has_the_semigroup_property() {
    let model = oscillator(2.0 * PI * 1000.0, 0.01);
    let d1 = discretise(&model.a, &model.b, 0.003).unwrap();
    let d2 = discretise(&model.a, &model.b, 0.007).unwrap();
    let d12 = discretise(&model.a, &model.b, 0.010).unwrap();
    let composed = &d2.phi * &d1.phi;
    // Compare in a scaling where q and q̇/ω have the same size.
    let w = 2.0 * PI * 1000.0;
    let s = DMatrix::from_diagonal(&DVector::from_row_slice(&[1.0, 1.0 / w]));
    let s_inv = DMatrix::from_diagonal(&DVector::from_row_slice(&[1.0, w]));
    let err = (&s * (&composed - &d12.phi) * &s_inv).amax();
    assert!(err < 1e-11, "semigroup error {err}");
    // Γ₀ composes as Γ₀(h1+h2) = Φ(h2) Γ₀(h1) + Γ₀(h2).
    let g = &d2.phi * &d1.gamma0 + &d2.gamma0;
    let err = (&s * (g - &d12.gamma0)).amax() * w * w;
    assert!(err < 1e-10, "Γ₀ composition error {err}");
}

/// Step `count` times by `h` with the input polynomial re-expanded at each step start.
fn simulate_quadratic(sim: &mut Simulator, u: [f64; 3], h: f64, count: usize) {
    for i in 0..count {
        let t = i as f64 * h;
        let u0 = u[0] + u[1] * t + 0.5 * u[2] * t * t;
        let u1 = u[1] + u[2] * t;
        sim.step(&[u0], &[u1], &[u[2]], h).unwrap();
    }
}

#[test]
fn result_does_not_depend_on_the_communication_step() {
    for omega in [2.0 * PI * 3.0, 2.0 * PI * 1000.0] {
        let model = oscillator(omega, 0.05);
        let u = [0.3, 2.0, -5.0];
        let mut fine = Simulator::new(model.clone()).unwrap();
        fine.set_state(&[1e-3, 0.1]).unwrap();
        let mut coarse = fine.clone();
        simulate_quadratic(&mut fine, u, 1e-3, 10);
        simulate_quadratic(&mut coarse, u, 1e-2, 1);
        let exact = oscillator_solution(omega, 0.05, [1e-3, 0.1], u, 1e-2);
        let (xf, xc) = (fine.state(), coarse.state());
        for i in 0..2 {
            let scale = exact[i].abs().max(if i == 0 { 1e-6 } else { 1e-6 * omega });
            assert!(relative_error(xf[i], xc[i], scale) < 1e-12 * 10.0, "ω={omega} x{i}: {} vs {}", xf[i], xc[i]);
            assert!(relative_error(xc[i], exact[i], scale) < 1e-10, "ω={omega} x{i}: {} vs exact {}", xc[i], exact[i]);
        }
    }
}

#[test]
fn cache_keeps_recent_step_sizes_and_tolerates_roundoff() {
    let mut sim = Simulator::new(oscillator(10.0, 0.1)).unwrap();
    sim.step(&[1.0], &[0.0], &[0.0], 0.01).unwrap();
    sim.step(&[1.0], &[0.0], &[0.0], 0.01 * (1.0 + 1e-14)).unwrap();
    assert_eq!(sim.cached_step_sizes().len(), 1);
    for i in 1..=20 {
        sim.step(&[1.0], &[0.0], &[0.0], 1e-3 * i as f64).unwrap();
    }
    assert_eq!(sim.cached_step_sizes().len(), DISCRETISATION_CACHE_CAPACITY);
    let newest = sim.cached_step_sizes();
    assert!(newest.iter().any(|h| (h - 0.020).abs() < 1e-15));
    assert!(!newest.iter().any(|h| (h - 0.001).abs() < 1e-15));
}

#[test]
fn zero_order_hold_equals_zero_derivatives_and_zero_step_is_identity() {
    let mut a = Simulator::new(oscillator(30.0, 0.2)).unwrap();
    let mut b = a.clone();
    a.step(&[2.0], &[0.0], &[0.0], 0.05).unwrap();
    b.step_zero_order_hold(&[2.0], 0.05).unwrap();
    assert_eq!(a.state(), b.state());
    let before = a.state().clone();
    a.step(&[5.0], &[1.0], &[1.0], 0.0).unwrap();
    assert_eq!(&before, a.state());
}

#[test]
fn invalid_arguments_are_errors() {
    let mut sim = Simulator::new(oscillator(30.0, 0.2)).unwrap();
    assert!(matches!(sim.step(&[1.0], &[0.0], &[0.0], -1e-3), Err(DiscretisationError::InvalidStepSize(_))));
    assert!(matches!(sim.step(&[1.0], &[0.0], &[0.0], f64::NAN), Err(DiscretisationError::InvalidStepSize(_))));
    assert!(matches!(sim.step(&[f64::NAN], &[0.0], &[0.0], 1e-3), Err(DiscretisationError::NonFiniteInput { .. })));
    assert!(matches!(sim.step(&[1.0, 2.0], &[0.0], &[0.0], 1e-3), Err(DiscretisationError::InputLength { .. })));
    assert!(sim.set_state(&[1.0]).is_err());
    assert!(sim.set_state(&[1.0, f64::INFINITY]).is_err());
    let mut y = [0.0; 2];
    assert!(sim.output_into(&[0.0], &mut y).is_err());
}

#[test]
fn output_includes_offset_and_feedthrough() {
    let mut model = oscillator(30.0, 0.2);
    model.d[(0, 0)] = 2.0;
    model.output_offset[0] = 10.0;
    let mut sim = Simulator::new(model).unwrap();
    sim.set_state(&[0.5, 0.0]).unwrap();
    let y = sim.output(&[3.0]).unwrap();
    assert!((y[0] - (10.0 + 0.5 + 6.0)).abs() < 1e-15);
}

/// A 28-DOF base-excited chain with modes from ≈ 1 Hz to ≈ 1 kHz and modal damping,
/// the size and stiffness spread of the seated-human model (56 states).
fn stiff_chain() -> StateSpace {
    use seated_human::numerics::modal::{modal_damping_matrix, undamped_modes};
    let n = 28;
    let masses: Vec<f64> = (0..n).map(|i| if i % 3 == 0 { 0.08 } else { 2.0 + i as f64 * 0.5 }).collect();
    let springs: Vec<f64> = (0..n).map(|i| if i % 4 == 1 { 8e5 } else { 4e3 + 1e3 * i as f64 }).collect();
    let mut k = DMatrix::zeros(n, n);
    for i in 0..n {
        k[(i, i)] += springs[i];
        if i > 0 {
            k[(i - 1, i - 1)] += springs[i];
            k[(i - 1, i)] -= springs[i];
            k[(i, i - 1)] -= springs[i];
        }
    }
    let m = DMatrix::from_diagonal(&DVector::from_vec(masses.clone()));
    let modes = undamped_modes(&m, &k).unwrap();
    let ratios: Vec<f64> = (0..n).map(|i| if i < 8 { 0.1 + 0.02 * i as f64 } else { 0.15 }).collect();
    let c = modal_damping_matrix(&m, &modes.shapes, &modes.angular_frequencies_rad_s, &ratios).unwrap();
    assert!(modes.natural_frequencies_hz[n - 1] > 300.0, "{:?}", modes.natural_frequencies_hz);
    // Relative coordinates to a base with acceleration input a: M q̈ + C q̇ + K q = −M 1 a.
    let m_inv = m.clone().try_inverse().unwrap();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-&m_inv * &k));
    a.view_mut((n, n), (n, n)).copy_from(&(-&m_inv * &c));
    let mut b = DMatrix::zeros(2 * n, 1);
    b.view_mut((n, 0), (n, 1)).fill(-1.0);
    // Outputs: spring forces.
    let mut out = DMatrix::zeros(n, 2 * n);
    for i in 0..n {
        out[(i, i)] = springs[i];
        if i > 0 {
            out[(i, i - 1)] = -springs[i];
        }
    }
    StateSpace::unnamed(a, b, out, DMatrix::zeros(n, 1))
}

#[test]
fn stiff_chain_result_does_not_depend_on_the_communication_step() {
    let model = stiff_chain();
    let u = [1.5, -20.0, 300.0];
    let reference = {
        let mut sim = Simulator::new(model.clone()).unwrap();
        simulate_quadratic(&mut sim, u, 1e-4, 1000);
        sim.output(&[0.0]).unwrap()
    };
    let scale = reference.amax();
    for (h, count) in [(1e-3, 100), (1e-2, 10), (0.1, 1)] {
        let mut sim = Simulator::new(model.clone()).unwrap();
        simulate_quadratic(&mut sim, u, h, count);
        let y = sim.output(&[0.0]).unwrap();
        let err = (&y - &reference).amax() / scale;
        assert!(err < 1e-11, "h={h}: relative output difference {err:e}");
    }
}

/// Steady-state response to a sine, stepped with the input's Taylor polynomial (value,
/// first and second derivative at each step start, as a master passes them), equals the
/// frequency response — for communication steps of 0.1 ms, 1 ms and 10 ms. The state
/// starts on the steady-state orbit x(0) = Im((jωI − A)⁻¹B), so no transient has to decay.
#[test]
fn sine_response_equals_frequency_response_for_any_step() {
    use nalgebra::Complex;
    let model = stiff_chain();
    let output = 0;
    for (frequency_hz, steps) in [(2.0, [1e-4, 1e-3, 1e-2]), (5.0, [1e-4, 1e-3, 1e-2])] {
        let expected = model.frequency_response(frequency_hz).unwrap()[(output, 0)];
        let w = 2.0 * PI * frequency_hz;
        let n = model.state_count();
        let mut resolvent = model.a.map(|v| Complex::new(-v, 0.0));
        for i in 0..n {
            resolvent[(i, i)].im += w;
        }
        let x_amplitude = resolvent.lu().solve(&model.b.map(|v| Complex::new(v, 0.0))).unwrap();
        let x0: Vec<f64> = x_amplitude.column(0).iter().map(|v| v.im).collect();
        for h in steps {
            let mut sim = Simulator::new(model.clone()).unwrap();
            sim.set_state(&x0).unwrap();
            let total = (1.0_f64 / h).round() as usize;
            let (mut s, mut c) = (0.0, 0.0);
            for k in 0..total {
                let t = k as f64 * h;
                let (sin, cos) = (w * t).sin_cos();
                let y = sim.output(&[sin]).unwrap()[output];
                s += y * sin;
                c += y * cos;
                sim.step(&[sin], &[w * cos], &[-w * w * sin], h).unwrap();
            }
            let measured = Complex::new(2.0 * s / total as f64, 2.0 * c / total as f64);
            let modulus_error = (measured.norm() - expected.norm()).abs() / expected.norm();
            let phase_error_deg = (measured / expected).arg().to_degrees().abs();
            assert!(modulus_error < 0.01, "f={frequency_hz} h={h}: modulus error {modulus_error}");
            assert!(phase_error_deg < 0.5, "f={frequency_hz} h={h}: phase error {phase_error_deg}°");
        }
    }
}

/// A state driven past the largest double is refused by the held step as by the full one
/// (not handed on as infinity), and the state stays as it was.
#[test]
fn a_held_step_refuses_a_state_that_overflows() {
    let grow = StateSpace::unnamed(DMatrix::from_element(1, 1, 1.0), DMatrix::from_element(1, 1, 1.0), DMatrix::from_element(1, 1, 1.0), DMatrix::zeros(1, 1));
    let mut held = Simulator::new(grow).unwrap();
    held.set_state(&[1e308]).unwrap();
    let mut full = held.clone();
    assert!(matches!(full.step(&[0.0], &[0.0], &[0.0], 1.0), Err(DiscretisationError::NonFiniteExponential { .. })));
    assert!(matches!(held.step_zero_order_hold(&[0.0], 1.0), Err(DiscretisationError::NonFiniteExponential { .. })));
    assert_eq!(held.state().as_slice(), &[1e308]);
}
