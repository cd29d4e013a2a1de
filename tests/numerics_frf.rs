//! FRFs, modes and the state-space frequency response against closed forms.

use nalgebra::{Complex, DMatrix, DVector};
use seated_human::analysis::frf::{
    find_peak, frequency_response, frequency_responses, linear_grid, log_grid, peak_of_samples, unwrap_phase_deg, FrfSpec,
};
use seated_human::numerics::modal::{kinetic_energy_shares, modal_damping_matrix, undamped_modes, ModalError};
use seated_human::numerics::state_space::{Signal, StateSpace};
use std::f64::consts::PI;

fn signals(names: &[&str], unit: &str) -> Vec<Signal> {
    names.iter().map(|n| Signal::new(*n, unit, "")).collect()
}

/// Mass m on spring k and damper c on a base with acceleration input `seat_az`; states
/// [z, ż] relative to the base. Outputs: support force on the body, absolute acceleration.
fn one_dof(m: f64, c: f64, k: f64) -> StateSpace {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -k / m, -c / m]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, -1.0]);
    let cm = DMatrix::from_row_slice(2, 2, &[-k, -c, -k / m, -c / m]);
    StateSpace {
        a,
        b,
        c: cm,
        d: DMatrix::zeros(2, 1),
        output_offset: DVector::from_row_slice(&[m * 9.81, 0.0]),
        states: signals(&["z", "dz"], "m"),
        inputs: signals(&["seat_az"], "m/s2"),
        outputs: signals(&["seat_Fz", "head_az"], "N"),
    }
}

fn one_dof_apparent_mass(m: f64, c: f64, k: f64, f: f64) -> Complex<f64> {
    let w = 2.0 * PI * f;
    let num = Complex::new(k, w * c);
    num / Complex::new(k - w * w * m, w * c) * m
}

#[test]
fn one_dof_apparent_mass_impedance_and_transmissibility() {
    let (m, c, k) = (50.0, 900.0, 5.0e4);
    let model = one_dof(m, c, k);
    let grid = log_grid(0.1, 40.0, 200).unwrap();
    let specs = vec![
        FrfSpec::new("apparent_mass", "kg", "", &["seat_Fz"], "seat_az"),
        FrfSpec::new("impedance", "N.s/m", "", &["seat_Fz"], "seat_az").times_j_omega(),
        FrfSpec::new("head_z_transmissibility", "1", "", &["head_az"], "seat_az"),
    ];
    let r = frequency_responses(&model, &specs, &grid).unwrap();
    for (i, &f) in grid.iter().enumerate() {
        let expected = one_dof_apparent_mass(m, c, k, f);
        assert!((r[0].values[i] - expected).norm() < 1e-9 * expected.norm(), "f={f}");
        let z = expected * Complex::new(0.0, 2.0 * PI * f);
        assert!((r[1].values[i] - z).norm() < 1e-9 * z.norm());
        let t = expected / m;
        assert!((r[2].values[i] - t).norm() < 1e-9 * t.norm());
    }
    // Low-frequency limit: the whole mass.
    assert!((r[0].modulus()[0] - m).abs() < 1e-3 * m);
    // Transmissibility phase lies in (−180°, 0°) here, so unwrapping must not change it.
    let phase = r[2].phase_deg();
    for (i, &f) in grid.iter().enumerate() {
        let t = one_dof_apparent_mass(m, c, k, f) / m;
        assert!((phase[i] - t.im.atan2(t.re).to_degrees()).abs() < 1e-7, "f={f}");
    }
}

#[test]
fn refined_peak_matches_closed_form_resonance() {
    let (m, c, k) = (50.0, 300.0, 5.0e4);
    let model = one_dof(m, c, k);
    let spec = FrfSpec::new("apparent_mass", "kg", "", &["seat_Fz"], "seat_az");
    // Closed form maximum of |M(jω)| by a dense scan of the formula.
    let (mut best_f, mut best) = (0.0, 0.0);
    for i in 0..2_000_001 {
        let f = 3.0 + 2.0 * i as f64 / 2.0e6;
        let v = one_dof_apparent_mass(m, c, k, f).norm();
        if v > best {
            best = v;
            best_f = f;
        }
    }
    let peak = find_peak(&model, &spec, 0.5, 40.0, 60).unwrap();
    assert!((peak.frequency_hz - best_f).abs() < 1e-5 * best_f, "{} vs {best_f}", peak.frequency_hz);
    assert!((peak.modulus - best).abs() < 1e-6 * best, "{} vs {best}", peak.modulus);
    // The parabola beats the raw grid maximum on a coarse grid.
    let grid = linear_grid(1.0, 10.0, 46).unwrap();
    let response = frequency_response(&model, &spec, &grid).unwrap();
    let coarse = response.peak().unwrap();
    assert!((coarse.frequency_hz - best_f).abs() < 0.02 * best_f);
}

#[test]
fn two_dof_apparent_mass_matches_direct_solution() {
    // Base – k1,c1 – m1 – k2,c2 – m2, base acceleration a. Absolute motion amplitudes X for
    // unit base acceleration: (K − ω²M + jωC) X = (k1 + jωc1) e1 · X_base, X_base = −1/ω².
    let (m1, m2, k1, k2, c1, c2) = (30.0, 20.0, 6.0e4, 2.0e4, 800.0, 200.0);
    // Relative coordinates z = X − X_base: M z̈ + C ż + K z = −M 1 a.
    let mut a = DMatrix::zeros(4, 4);
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    let kk = DMatrix::from_row_slice(2, 2, &[k1 + k2, -k2, -k2, k2]);
    let cc = DMatrix::from_row_slice(2, 2, &[c1 + c2, -c2, -c2, c2]);
    let minv = DMatrix::from_row_slice(2, 2, &[1.0 / m1, 0.0, 0.0, 1.0 / m2]);
    a.view_mut((2, 0), (2, 2)).copy_from(&(-&minv * &kk));
    a.view_mut((2, 2), (2, 2)).copy_from(&(-&minv * &cc));
    let b = DMatrix::from_row_slice(4, 1, &[0.0, 0.0, -1.0, -1.0]);
    // Support force on the body: −(k1 z1 + c1 ż1).
    let cm = DMatrix::from_row_slice(1, 4, &[-k1, 0.0, -c1, 0.0]);
    let model = StateSpace {
        a,
        b,
        c: cm,
        d: DMatrix::zeros(1, 1),
        output_offset: DVector::zeros(1),
        states: signals(&["z1", "z2", "dz1", "dz2"], "m"),
        inputs: signals(&["seat_az"], "m/s2"),
        outputs: signals(&["seat_Fz"], "N"),
    };
    let spec = FrfSpec::new("apparent_mass", "kg", "", &["seat_Fz"], "seat_az");
    let grid = log_grid(0.2, 50.0, 120).unwrap();
    let r = frequency_response(&model, &spec, &grid).unwrap();
    for (i, &f) in grid.iter().enumerate() {
        let w = 2.0 * PI * f;
        let jw = Complex::new(0.0, w);
        // Dynamic stiffness of the absolute coordinates, solved by Cramer's rule.
        let s11 = Complex::new(k1 + k2 - w * w * m1, 0.0) + jw * (c1 + c2);
        let s12 = -(Complex::new(k2, 0.0) + jw * c2);
        let s22 = Complex::new(k2 - w * w * m2, 0.0) + jw * c2;
        let base = Complex::new(-1.0 / (w * w), 0.0);
        let rhs1 = (Complex::new(k1, 0.0) + jw * c1) * base;
        let det = s11 * s22 - s12 * s12;
        let x1 = rhs1 * s22 / det;
        let x2 = -s12 * rhs1 / det;
        // Apparent mass = Σ mᵢ·(absolute acceleration amplitude) = Σ mᵢ (−ω² Xᵢ).
        let expected = (x1 * m1 + x2 * m2) * (-w * w);
        assert!((r.values[i] - expected).norm() < 1e-9 * expected.norm(), "f={f}: {} vs {expected}", r.values[i]);
    }
}

#[test]
fn static_gain_equals_low_frequency_response() {
    let model = one_dof(50.0, 900.0, 5.0e4);
    let h0 = model.static_gain().unwrap();
    let h = model.frequency_response(1e-6).unwrap();
    assert!((h[(0, 0)].re - h0[(0, 0)]).abs() < 1e-6);
    assert!((h0[(0, 0)] - 50.0).abs() < 1e-9);
}

#[test]
fn unknown_names_and_bad_grids_are_errors() {
    let model = one_dof(50.0, 900.0, 5.0e4);
    let spec = FrfSpec::new("x", "1", "", &["nope"], "seat_az");
    let e = frequency_response(&model, &spec, &[1.0]).unwrap_err();
    assert!(e.to_string().contains("nope"));
    assert!(log_grid(0.0, 10.0, 10).is_err());
    assert!(log_grid(1.0, 0.5, 10).is_err());
    assert!(linear_grid(0.0, 10.0, 1).is_err());
    assert!(frequency_response(&model, &FrfSpec::new("a", "kg", "", &["seat_Fz"], "seat_az"), &[f64::NAN]).is_err());
}

#[test]
fn phase_unwrapping_and_edge_peaks() {
    let unwrapped = unwrap_phase_deg(&[170.0, -175.0, -160.0, 175.0]);
    assert_eq!(unwrapped, vec![170.0, 185.0, 200.0, 175.0]);
    let p = peak_of_samples(&[1.0, 2.0, 3.0], &[5.0, 4.0, 3.0]).unwrap();
    assert_eq!(p.frequency_hz, 1.0);
    assert_eq!(p.modulus, 5.0);
    // Exact parabola in ln f is recovered exactly.
    let f: Vec<f64> = [0.5f64, 1.0, 2.0].to_vec();
    let y: Vec<f64> = f.iter().map(|x: &f64| 3.0 - (x.ln() - 0.2).powi(2)).collect();
    let p = peak_of_samples(&f, &y).unwrap();
    assert!((p.frequency_hz.ln() - 0.2).abs() < 1e-12);
    assert!((p.modulus - 3.0).abs() < 1e-12);
}

#[test]
fn modes_are_mass_normalised_and_damping_is_modal() {
    let m = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.0, 1.0, 3.0, 0.5, 0.0, 0.5, 2.0]);
    let k = DMatrix::from_row_slice(3, 3, &[900.0, -300.0, 0.0, -300.0, 700.0, -200.0, 0.0, -200.0, 200.0]);
    let modes = undamped_modes(&m, &k).unwrap();
    let phi = &modes.shapes;
    let ptmp = phi.transpose() * &m * phi;
    assert!((ptmp - DMatrix::<f64>::identity(3, 3)).amax() < 1e-12);
    let ptkp = phi.transpose() * &k * phi;
    for i in 0..3 {
        let w2 = modes.angular_frequencies_rad_s[i].powi(2);
        assert!((ptkp[(i, i)] - w2).abs() < 1e-10 * w2);
        assert!((modes.natural_frequencies_hz[i] - modes.angular_frequencies_rad_s[i] / (2.0 * PI)).abs() < 1e-14);
        // K φ = ω² M φ.
        let residual = &k * phi.column(i) - &m * phi.column(i) * w2;
        assert!(residual.amax() < 1e-9 * w2);
    }
    assert!(modes.angular_frequencies_rad_s.windows(2).all(|w| w[0] <= w[1]));
    let ratios = [0.1, 0.35, 0.05];
    let c = modal_damping_matrix(&m, phi, &modes.angular_frequencies_rad_s, &ratios).unwrap();
    let ptcp = phi.transpose() * &c * phi;
    for i in 0..3 {
        for j in 0..3 {
            let expected = if i == j { 2.0 * ratios[i] * modes.angular_frequencies_rad_s[i] } else { 0.0 };
            assert!((ptcp[(i, j)] - expected).abs() < 1e-10, "({i},{j})");
        }
    }
    assert!(modal_damping_matrix(&m, phi, &modes.angular_frequencies_rad_s, &ratios[..2]).is_err());
    let shares = kinetic_energy_shares(&m, &modes.shape(0), &[("a".into(), vec![0]), ("bc".into(), vec![1, 2])]);
    assert!((shares.iter().map(|s| s.1).sum::<f64>() - 1.0).abs() < 1e-12);
}

#[test]
fn modal_analysis_rejects_bad_matrices() {
    let k = DMatrix::from_row_slice(2, 2, &[2.0, -1.0, -1.0, 1.0]);
    let not_pd = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
    assert_eq!(undamped_modes(&not_pd, &k).unwrap_err(), ModalError::MassNotPositiveDefinite);
    let negative = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, 1.0]);
    assert!(matches!(undamped_modes(&DMatrix::identity(2, 2), &negative), Err(ModalError::NegativeStiffness { mode_index: 1, .. })));
    let asym = DMatrix::from_row_slice(2, 2, &[2.0, -1.0, -0.5, 1.0]);
    assert!(matches!(undamped_modes(&DMatrix::identity(2, 2), &asym), Err(ModalError::NotSymmetric { .. })));
    assert!(undamped_modes(&DMatrix::identity(3, 3), &k).is_err());
    // A free (rigid-body) mode is allowed: ω = 0.
    let free = DMatrix::from_row_slice(2, 2, &[1.0, -1.0, -1.0, 1.0]);
    let modes = undamped_modes(&DMatrix::identity(2, 2), &free).unwrap();
    assert!(modes.angular_frequencies_rad_s[0].abs() < 1e-7);
}
