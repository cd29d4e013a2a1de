//! StandingHuman (Barbu): the assembled chain against the paper's printed equations of
//! motion, its eigen-solution, the printed decoupled reduction and the apparent mass.

use nalgebra::DMatrix;
use seated_human::models::standing::{self, StandingHumanParameters, HEAD, PELVIS};
use seated_human::numerics::modal::undamped_modes;

/// The printed equations of motion (Barbu, section 2.2), coded term by term from the
/// paper: rows are equations 1 … 6, columns the displacements y1 … y6. `g` is a
/// coefficient (k or c) vector; `double_2` doubles the second one (the equations carry
/// 2 k2 but c2 once).
fn printed_matrix(g: &[f64; 6], double_2: bool) -> DMatrix<f64> {
    let g2 = if double_2 { 2.0 * g[1] } else { g[1] };
    let (g1, g3, g4, g5, g6) = (g[0], g[2], g[3], g[4], g[5]);
    #[rustfmt::skip]
    let rows = [
        //  y1    y2    y3                     y4         y5    y6
        [   g1,  0.0,  -g1,                    0.0,       0.0,  0.0      ], // m1 ÿ1 + c1 ẏ1 − c1 ẏ3 + k1 y1 − k1 y3
        [  0.0,   g2,  -g2,                    0.0,       0.0,  0.0      ], // m2 ÿ2 + c2 ẏ2 − c2 ẏ3 + 2k2 y2 − 2k2 y3
        [  -g1,  -g2,   g5 + g2 + g1 + g3,     -g3,       0.0,  -g5      ], // m3 ÿ3 + (c5 + c2 + c1 + c3) ẏ3 − c5 ẏ6 − c2 ẏ2 − c1 ẏ1 − c3 ẏ4
        [  0.0,  0.0,  -g3,                    g3 + g4,   -g4,  0.0      ], // m4 ÿ4 + (c3 + c4) ẏ4 − c3 ẏ3 − c4 ẏ5
        [  0.0,  0.0,  0.0,                    -g4,       g4,   0.0      ], // m5 ÿ5 + c4 ẏ5 − c4 ẏ4
        [  0.0,  0.0,  -g5,                    0.0,       0.0,  g5 + g6  ], // m6 ÿ6 + (c5 + c6) ẏ6 − c5 ẏ3
    ];
    DMatrix::from_fn(6, 6, |i, j| rows[i][j])
}

/// Reduced matrices mapped back to the segment displacements y (z of each body): with
/// z = T_z η and T_z orthogonal, the physical matrix is T_z X T_zᵀ.
fn physical(p: &StandingHumanParameters) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let r = standing::assembly(p).reduce().unwrap();
    assert_eq!(r.kinematics.mass.nrows(), 6, "six vertical degrees of freedom");
    let z_rows: Vec<usize> = r.kinematics.coordinate_offsets.iter().map(|o| o + 1).collect();
    let x_rows: Vec<usize> = r.kinematics.coordinate_offsets.clone();
    let tz = DMatrix::from_fn(6, 6, |i, j| r.kinematics.basis[(z_rows[i], j)]);
    for &x in &x_rows {
        assert!(r.kinematics.basis.row(x).amax() < 1e-12, "the sliders keep the segments vertical");
    }
    let back = |m: &DMatrix<f64>| &tz * m * tz.transpose();
    (back(&r.kinematics.mass), back(&r.damping), back(&r.stiffness))
}

fn relative_difference(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

#[test]
fn assembled_mass_damping_and_stiffness_are_the_printed_equations() {
    // the literature subject and an arbitrary parameter set (all coefficients distinct, so
    // a swapped connection would show)
    let arbitrary = StandingHumanParameters {
        masses_kg: [5.1, 9.3, 17.7, 3.9, 2.8, 31.0],
        stiffnesses_n_per_m: [1.1e5, 8.3e3, 6.7e3, 5.9e4, 2.3e5, 9.1e4],
        dampings_n_s_per_m: [410.0, 230.0, 150.0, 270.0, 1500.0, 2900.0],
    };
    for p in [StandingHumanParameters::default(), arbitrary] {
        let (m, c, k) = physical(&p);
        let m_printed = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&p.masses_kg));
        let k_printed = printed_matrix(&p.stiffnesses_n_per_m, true);
        let c_printed = printed_matrix(&p.dampings_n_s_per_m, false);
        assert!(relative_difference(&m, &m_printed) < 1e-12, "M {m} vs printed {m_printed}");
        assert!(relative_difference(&k, &k_printed) < 1e-12, "K {k} vs printed {k_printed}");
        assert!(relative_difference(&c, &c_printed) < 1e-12, "C {c} vs printed {c_printed}");
    }
}

/// [M]{ÿ} + [K]{y} = 0 (Barbu, section 3.1): the eigen-solution of the assembled model
/// is that of the printed matrices, and each pair satisfies K φ = ω² M φ.
#[test]
fn eigen_solution_of_the_model_is_that_of_the_printed_equations() {
    let p = StandingHumanParameters::default();
    let m_printed = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&p.masses_kg));
    let k_printed = printed_matrix(&p.stiffnesses_n_per_m, true);
    let printed = undamped_modes(&m_printed, &k_printed).unwrap();
    let r = standing::assembly(&p).reduce().unwrap();
    let model = undamped_modes(&r.kinematics.mass, &r.stiffness).unwrap();
    for (i, (a, b)) in model.natural_frequencies_hz.iter().zip(&printed.natural_frequencies_hz).enumerate() {
        assert!((a / b - 1.0).abs() < 1e-10, "mode {}: {a} Hz vs {b} Hz", i + 1);
        let phi = printed.shape(i);
        let residual = &k_printed * &phi - &m_printed * &phi * (2.0 * std::f64::consts::PI * b).powi(2);
        assert!(residual.amax() < 1e-8 * (&k_printed * &phi).amax(), "mode {} residual {residual}", i + 1);
    }
    println!("natural frequencies [Hz]: {:?}", model.natural_frequencies_hz);
    // literature subject: all modes within the 1–80 Hz band of whole-body vibration, the
    // lowest at or below the standing principal resonance of 5.5 Hz
    assert!(model.natural_frequencies_hz[0] > 1.0 && model.natural_frequencies_hz[0] <= 5.5);
    assert!(model.natural_frequencies_hz[5] < 80.0);
}

/// Barbu, section 3.2: reduced masses = segment masses, reduced rigidities
/// k_r = (k1, 2k2, k1+2k2+k3+k5, k3+k4, k4, k5+k6) — the diagonal of the printed K, i.e.
/// each segment oscillating with its neighbours held; p_r = √(k_r/m_r).
#[test]
fn printed_reduction_is_the_diagonal_of_the_stiffness_and_bounds_the_spectrum() {
    let p = StandingHumanParameters::default();
    let (m, _, k) = physical(&p);
    let kr = p.reduced_rigidities_n_per_m();
    let pr = p.reduced_angular_frequencies_rad_s();
    for i in 0..6 {
        assert!((k[(i, i)] / kr[i] - 1.0).abs() < 1e-12, "k_r{} = {} vs K[{i},{i}] = {}", i + 1, kr[i], k[(i, i)]);
        assert!((m[(i, i)] / p.masses_kg[i] - 1.0).abs() < 1e-12);
        assert!((pr[i] - (kr[i] / p.masses_kg[i]).sqrt()).abs() < 1e-12);
    }
    // The decoupled p_r are Rayleigh quotients of unit vectors: they lie between the
    // lowest and highest coupled natural frequency (a property the reduction must have).
    let modes = undamped_modes(&m, &k).unwrap();
    let (w_min, w_max) = (modes.angular_frequencies_rad_s[0], modes.angular_frequencies_rad_s[5]);
    let mut sorted = pr;
    sorted.sort_by(f64::total_cmp);
    for w in sorted {
        assert!(w >= w_min * (1.0 - 1e-12) && w <= w_max * (1.0 + 1e-12), "p_r {w} outside [{w_min}, {w_max}]");
    }
    println!("decoupled p_r [Hz]: {:?}", sorted.map(|w| w / std::f64::consts::TAU));
    println!("coupled     [Hz]: {:?}", modes.natural_frequencies_hz);
    // the decoupled single-oscillator response x = q/(p²−ω²) sin ωt, q = F0/m (printed)
    let (f0, omega) = (30.0, 6.0);
    let q = f0 / p.masses_kg[HEAD];
    let printed_amplitude = q / (pr[HEAD] * pr[HEAD] - omega * omega);
    assert!((p.reduced_response_amplitude_m(HEAD, f0, omega) / printed_amplitude - 1.0).abs() < 1e-12);
}

#[test]
fn low_frequency_apparent_mass_is_the_total_mass() {
    let p = StandingHumanParameters::default();
    let am = standing::apparent_mass(&p, &[0.01, 0.1]).unwrap();
    assert!((p.total_mass_kg() - 75.0).abs() < 1e-9, "the literature subject weighs 75 kg");
    assert!((am[0].norm() / p.total_mass_kg() - 1.0).abs() < 1e-4, "|AM(0.01 Hz)| = {}", am[0].norm());
    assert!((am[1].norm() / p.total_mass_kg() - 1.0).abs() < 2e-3, "|AM(0.1 Hz)| = {}", am[1].norm());
    // effective modal masses sum to the total mass
    let modes = standing::modes_with_effective_mass(&p).unwrap();
    let sum: f64 = modes.iter().map(|m| m.1).sum();
    assert!((sum / p.total_mass_kg() - 1.0).abs() < 1e-9, "Σ effective masses = {sum}");
    let peak = standing::apparent_mass_peak_hz(&p).unwrap();
    let at_peak = standing::apparent_mass(&p, &[peak]).unwrap()[0].norm();
    println!("apparent mass peak {peak} Hz, |AM| = {at_peak} kg = {} × static", at_peak / p.total_mass_kg());
    // Matsumoto & Griffin (1998): standing principal resonance near 5.5 Hz with a peak of
    // roughly 1.3–2 × the static mass; the literature chain must resonate in 3–7 Hz.
    assert!((3.0..7.0).contains(&peak), "apparent-mass peak at {peak} Hz");
    assert!(at_peak / p.total_mass_kg() > 1.1 && at_peak / p.total_mass_kg() < 2.5);
    let _ = PELVIS;
}

/// Static part: the floor carries the weight; the relative displacements and accelerations
/// are zero at rest.
#[test]
fn at_rest_the_floor_carries_the_weight() {
    let p = StandingHumanParameters::default();
    let ss = standing::state_space(&p).unwrap();
    let weight = p.total_mass_kg() * seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
    assert!((ss.output_offset[0] / weight - 1.0).abs() < 1e-12, "static floor_Fz {} vs weight {weight}", ss.output_offset[0]);
    assert!(ss.output_offset.rows(1, 12).amax() < 1e-12);
    // the state-space apparent mass (floor_Fz per floor_az) is the direct one
    for f in [0.5, 3.7, 5.5, 12.0] {
        let h = ss.frequency_response(f).unwrap()[(0, 0)];
        let direct = standing::apparent_mass(&p, &[f]).unwrap()[0];
        assert!((h - direct).norm() < 1e-9 * direct.norm(), "{f} Hz: {h} vs {direct}");
    }
}

/// Barbu, section 3.2, sine excitation: after the transient the time response of the
/// exactly discretised model is the steady state H(jω)·A·sin(ωt + ∠H) of its FRF.
#[test]
fn sine_response_settles_on_the_frequency_response() {
    use seated_human::numerics::discretisation::Simulator;
    let p = StandingHumanParameters::default();
    let ss = standing::state_space(&p).unwrap();
    let (f_hz, amplitude, h) = (4.0, 1.0, 1e-3);
    let w = 2.0 * std::f64::consts::PI * f_hz;
    let response = ss.frequency_response(f_hz).unwrap();
    let mut sim = Simulator::new(ss.clone()).unwrap();
    let mut worst = 0.0f64;
    let outputs = ss.output_count();
    for n in 0..20_000 {
        let t = n as f64 * h;
        let u = [amplitude * (w * t).sin()];
        if t >= 18.0 {
            let y = sim.output(&u).unwrap();
            for o in 0..outputs {
                let hz = response[(o, 0)];
                let expected = ss.output_offset[o] + amplitude * hz.norm() * (w * t + hz.arg()).sin();
                let scale = amplitude * hz.norm() + 1e-12;
                worst = worst.max((y[o] - expected).abs() / scale);
            }
        }
        let (u1, u2) = (amplitude * w * (w * t).cos(), -amplitude * w * w * (w * t).sin());
        sim.step(&u, &[u1], &[u2], h).unwrap();
    }
    assert!(worst < 1e-4, "largest deviation from the FRF steady state: {worst} of the amplitude");
    let names = standing::output_names();
    let head = names.iter().position(|n| n == "head_az").unwrap();
    println!("4 Hz floor sine: head/floor transmissibility {:.3}, deviation {worst:.2e}", response[(head, 0)].norm());
}

/// The paper's printed case (section 4): F_p = F0 sin ωt on the pelvis, F0 = 30 N,
/// ω = 6 … 50 rad/s. With literature parameters the steady displacement amplitudes are far
/// below the paper's ±80 mm head motion (which its unprinted parameters produce); the
/// measured values are reported in docs/models/standing.md.
#[test]
fn printed_force_case_steady_amplitudes() {
    use nalgebra::{Complex, DVector};
    let p = StandingHumanParameters::default();
    let m = DMatrix::from_diagonal(&DVector::from_row_slice(&p.masses_kg));
    let k = printed_matrix(&p.stiffnesses_n_per_m, true);
    let c = printed_matrix(&p.dampings_n_s_per_m, false);
    let mut largest = [0.0f64; 6];
    for i in 0..=440 {
        let w = 6.0 + 0.1 * i as f64;
        let dynamic = DMatrix::from_fn(6, 6, |r, s| Complex::new(k[(r, s)] - w * w * m[(r, s)], w * c[(r, s)]));
        let mut force = DVector::from_element(6, Complex::new(0.0, 0.0));
        force[PELVIS] = Complex::new(-30.0, 0.0);
        let y = dynamic.lu().solve(&force).unwrap();
        for s in 0..6 {
            largest[s] = largest[s].max(y[s].norm());
        }
    }
    println!("largest steady amplitude for 6..50 rad/s, F0 = 30 N [mm]: {:?}", largest.map(|y| y * 1e3));
    // static compliance bound: no segment moves more than F0 (1/k6 + 1/k5) amplified by the
    // resonance of the whole-body mode (damping ratio 0.475 → at most ~1.2×)
    let bound = 30.0 * (1.0 / p.stiffnesses_n_per_m[5] + 1.0 / p.stiffnesses_n_per_m[4]) * 3.0;
    assert!(largest.iter().all(|&y| y < bound), "{largest:?} vs {bound}");
    assert!(largest[HEAD] < 0.080, "head amplitude {} m", largest[HEAD]);
}
