//! Evaluates unit readings of Tables 1–4 of Govindan et al. against the numbers the paper prints
//! (modes, apparent-mass peaks). Every reading of the form "lever arms in unit L, inertias in
//! unit U_I, rotational stiffness in U_kr, rotational damping in U_cr" (translational values
//! in SI) is the SI model with the Table 1 lever arms in metres and I, kr, cr multiplied by
//! f_I = U_I / L², f_kr = U_kr / L², f_cr = U_cr / L² (θ rescaled by L). The example prints a
//! table of discrete readings and a continuous scan over (f_I, f_kr).
//!
//! `mixed` evaluates readings in which the joint and contact lever arms (x and z separately)
//! carry different units, with and without the x/z components exchanged, on Appendix A
//! written out directly (modes, vertical and cross-axis apparent-mass peaks).
//!
//! `cargo run --example semi_supine_unit_readings [-- scan | mixed]`

use nalgebra::{DMatrix, DVector, Vector2};
use seated_human::analysis::frf::{self, FrfSpec};
use seated_human::models::semi_supine::{LeverArmUnit, SemiSupineHuman, SemiSupineParameters};
use seated_human::numerics::modal;

/// Modes [Hz] of the model with the joint lever arms d_J scaled by `s_joint` and the contact
/// lever arms d_C by `s_contact` (x and z components, relative to the true mm → m values), and
/// I, kr, cr multiplied by f_i, f_kr, f_cr: the "mixed" readings (e.g. joints in mm numbers,
/// contacts in m). `swap` exchanges the x and z components of the joint (bit 0) and contact (bit 1) lever arms.
fn mixed_modes(
    f_i: f64,
    f_kr: f64,
    s_joint: Vector2<f64>,
    s_contact: Vector2<f64>,
    swap: u8,
) -> Vec<f64> {
    let p = SemiSupineParameters::default();
    let kr: [f64; 4] = std::array::from_fn(|k| p.joint_rotational_stiffness_nm_per_rad[k] * f_kr);
    let (k, _) = appendix_a(
        &p,
        s_joint,
        s_contact,
        swap,
        &p.contact_horizontal_stiffness_n_per_m,
        &p.contact_vertical_stiffness_n_per_m,
        &p.joint_translational_stiffness_n_per_m,
        &kr,
    );
    let m = DMatrix::from_diagonal(&nalgebra::DVector::from_fn(15, |i, _| {
        if i % 3 == 2 {
            p.segment_inertia_kg_m2[i / 3] * f_i
        } else {
            p.segment_mass_kg[i / 3]
        }
    }));
    match modal::undamped_modes(&m, &k) {
        Ok(modes) => modes.natural_frequencies_hz,
        Err(_) => vec![f64::NAN; 15],
    }
}

/// Appendix A (as in tests/semi_supine_matrices.rs) with the lever arms scaled per kind.
fn appendix_a(
    p: &SemiSupineParameters,
    s_joint: Vector2<f64>,
    s_contact: Vector2<f64>,
    swap: u8,
    horizontal: &[f64; 5],
    vertical: &[f64; 5],
    joint: &[f64; 4],
    rotational: &[f64; 4],
) -> (DMatrix<f64>, DVector<f64>) {
    let g = &p.geometry;
    // d vectors in the appendix unit: dJ(i, k) from G_i to J_k, dC(i) from G_i to C_i (1-based)
    let arm = |d: Vector2<f64>, s: Vector2<f64>, swap: bool| {
        if swap {
            Vector2::new(d.y, d.x).component_mul(&s)
        } else {
            d.component_mul(&s)
        }
    };
    let dj = |i: usize, k: usize| arm(g.joint_m[k - 1] - g.cog_m[i - 1], s_joint, swap & 1 != 0);
    let dc = |i: usize| {
        arm(
            g.contact_m[i - 1] - g.cog_m[i - 1],
            s_contact,
            swap & 2 != 0,
        )
    };
    let (kh, kv, k, kr) = (
        |i: usize| horizontal[i - 1],
        |i: usize| vertical[i - 1],
        |i: usize| joint[i - 1],
        |i: usize| rotational[i - 1],
    );
    let sq = |v: nalgebra::Vector2<f64>| v.x * v.x + v.y * v.y;
    let dot = |a: nalgebra::Vector2<f64>, b: nalgebra::Vector2<f64>| a.x * b.x + a.y * b.y;
    let mut m = DMatrix::<f64>::zeros(15, 15);
    let mut set = |r: usize, c: usize, v: f64| {
        m[(r - 1, c - 1)] = v;
        m[(c - 1, r - 1)] = v;
    };
    // segment 1: head-neck
    set(1, 1, k(1) + kh(1));
    set(1, 3, k(1) * dj(1, 1).y + kh(1) * dc(1).y);
    set(1, 4, -k(1));
    set(1, 6, -k(1) * dj(2, 1).y);
    set(2, 2, k(1) + kv(1));
    set(2, 3, -k(1) * dj(1, 1).x - kv(1) * dc(1).x);
    set(2, 5, -k(1));
    set(2, 6, k(1) * dj(2, 1).x);
    set(
        3,
        3,
        k(1) * sq(dj(1, 1)) + kv(1) * dc(1).x.powi(2) + kh(1) * dc(1).y.powi(2) + kr(1),
    );
    set(3, 4, -k(1) * dj(1, 1).y);
    set(3, 5, k(1) * dj(1, 1).x);
    set(3, 6, -k(1) * dot(dj(1, 1), dj(2, 1)) - kr(1));
    // segment 2: torso-arms
    set(4, 4, k(1) + k(2) + kh(2));
    set(
        4,
        6,
        k(1) * dj(2, 1).y + k(2) * dj(2, 2).y + kh(2) * dc(2).y,
    );
    set(4, 7, -k(2));
    set(4, 9, -k(2) * dj(3, 2).y);
    set(5, 5, k(1) + k(2) + kv(2));
    set(
        5,
        6,
        -k(1) * dj(2, 1).x - k(2) * dj(2, 2).x - kv(2) * dc(2).x,
    );
    set(5, 8, -k(2));
    set(5, 9, k(2) * dj(3, 2).x);
    set(
        6,
        6,
        k(1) * sq(dj(2, 1))
            + k(2) * sq(dj(2, 2))
            + kv(2) * dc(2).x.powi(2)
            + kh(2) * dc(2).y.powi(2)
            + kr(1)
            + kr(2),
    );
    set(6, 7, -k(2) * dj(2, 2).y);
    set(6, 8, k(2) * dj(2, 2).x);
    set(6, 9, -k(2) * dot(dj(2, 2), dj(3, 2)) - kr(2));
    // segment 3: pelvis
    set(7, 7, k(2) + k(3) + kh(3));
    set(
        7,
        9,
        k(2) * dj(3, 2).y + k(3) * dj(3, 3).y + kh(3) * dc(3).y,
    );
    set(7, 10, -k(3));
    set(7, 12, -k(3) * dj(4, 3).y);
    set(8, 8, k(2) + k(3) + kv(3));
    set(
        8,
        9,
        -k(2) * dj(3, 2).x - k(3) * dj(3, 3).x - kv(3) * dc(3).x,
    );
    set(8, 11, -k(3));
    set(8, 12, k(3) * dj(4, 3).x);
    set(
        9,
        9,
        k(2) * sq(dj(3, 2))
            + k(3) * sq(dj(3, 3))
            + kv(3) * dc(3).x.powi(2)
            + kh(3) * dc(3).y.powi(2)
            + kr(2)
            + kr(3),
    );
    set(9, 10, -k(3) * dj(3, 3).y);
    set(9, 11, k(3) * dj(3, 3).x);
    set(9, 12, -k(3) * dot(dj(3, 3), dj(4, 3)) - kr(3));
    // segment 4: thighs
    set(10, 10, k(3) + k(4) + kh(4));
    set(
        10,
        12,
        k(3) * dj(4, 3).y + k(4) * dj(4, 4).y + kh(4) * dc(4).y,
    );
    set(10, 13, -k(4));
    set(10, 15, -k(4) * dj(5, 4).y);
    set(11, 11, k(3) + k(4) + kv(4));
    set(
        11,
        12,
        -k(3) * dj(4, 3).x - k(4) * dj(4, 4).x - kv(4) * dc(4).x,
    );
    set(11, 14, -k(4));
    set(11, 15, k(4) * dj(5, 4).x);
    set(
        12,
        12,
        k(3) * sq(dj(4, 3))
            + k(4) * sq(dj(4, 4))
            + kv(4) * dc(4).x.powi(2)
            + kh(4) * dc(4).y.powi(2)
            + kr(3)
            + kr(4),
    );
    set(12, 13, -k(4) * dj(4, 4).y);
    set(12, 14, k(4) * dj(4, 4).x);
    set(12, 15, -k(4) * dot(dj(4, 4), dj(5, 4)) - kr(4));
    // segment 5: legs
    set(13, 13, k(4) + kh(5));
    set(13, 15, k(4) * dj(5, 4).y + kh(5) * dc(5).y);
    set(14, 14, k(4) + kv(5));
    set(14, 15, -k(4) * dj(5, 4).x - kv(5) * dc(5).x);
    set(
        15,
        15,
        k(4) * sq(dj(5, 4)) + kv(5) * dc(5).x.powi(2) + kh(5) * dc(5).y.powi(2) + kr(4),
    );
    // A1.4: f = (0, kv_i, −kv_i dC_i x) per segment
    let mut f = DVector::zeros(15);
    for i in 1..=5 {
        f[3 * i - 2] = kv(i);
        f[3 * i - 1] = -kv(i) * dc(i).x;
    }
    (m, f)
}

/// Apparent-mass maxima (vertical: highest peak; cross-axis: all local maxima) within
/// 0.5–20 Hz of a mixed reading, equations (15), (16), (19) with z0 = 1.
fn mixed_peaks(
    f_i: f64,
    f_kr: f64,
    s_joint: Vector2<f64>,
    s_contact: Vector2<f64>,
    swap: u8,
) -> (f64, Vec<f64>) {
    use nalgebra::Complex;
    let p = SemiSupineParameters::default();
    let kr: [f64; 4] = std::array::from_fn(|k| p.joint_rotational_stiffness_nm_per_rad[k] * f_kr);
    let cr: [f64; 4] = std::array::from_fn(|k| p.joint_rotational_damping_nm_s_per_rad[k] * f_kr);
    let (k, fk) = appendix_a(
        &p,
        s_joint,
        s_contact,
        swap,
        &p.contact_horizontal_stiffness_n_per_m,
        &p.contact_vertical_stiffness_n_per_m,
        &p.joint_translational_stiffness_n_per_m,
        &kr,
    );
    let (c, fc) = appendix_a(
        &p,
        s_joint,
        s_contact,
        swap,
        &p.contact_horizontal_damping_n_s_per_m,
        &p.contact_vertical_damping_n_s_per_m,
        &p.joint_translational_damping_n_s_per_m,
        &cr,
    );
    let m = DMatrix::from_diagonal(&DVector::from_fn(15, |i, _| {
        if i % 3 == 2 {
            p.segment_inertia_kg_m2[i / 3] * f_i
        } else {
            p.segment_mass_kg[i / 3]
        }
    }));
    let g = &p.geometry;
    let dc: Vec<Vector2<f64>> = (0..5)
        .map(|i| {
            let d = g.contact_m[i] - g.cog_m[i];
            let d = if swap & 2 != 0 {
                Vector2::new(d.y, d.x)
            } else {
                d
            };
            d.component_mul(&s_contact)
        })
        .collect();
    let grid = frf::linear_grid(0.5, 20.0, 1951).unwrap();
    let mut am = Vec::new();
    let mut cross = Vec::new();
    for &f in &grid {
        let w = 2.0 * std::f64::consts::PI * f;
        let a = DMatrix::from_fn(15, 15, |r, cc| {
            Complex::new(k[(r, cc)] - w * w * m[(r, cc)], w * c[(r, cc)])
        });
        let rhs = DVector::from_fn(15, |r, _| Complex::new(fk[r], w * fc[r]));
        let q = a.lu().solve(&rhs).unwrap();
        let mut fv = Complex::new(0.0, 0.0);
        let mut fh = Complex::new(0.0, 0.0);
        for i in 0..5 {
            let (x, z, th) = (q[3 * i], q[3 * i + 1], q[3 * i + 2]);
            let zc = z - th * dc[i].x;
            let xc = x + th * dc[i].y;
            fv += Complex::new(
                p.contact_vertical_stiffness_n_per_m[i],
                w * p.contact_vertical_damping_n_s_per_m[i],
            ) * (zc - 1.0);
            fh += Complex::new(
                p.contact_horizontal_stiffness_n_per_m[i],
                w * p.contact_horizontal_damping_n_s_per_m[i],
            ) * xc;
        }
        am.push(fv.norm() / (w * w));
        cross.push(fh.norm() / (w * w));
    }
    let peak = grid[(0..am.len())
        .max_by(|&x, &y| am[x].total_cmp(&am[y]))
        .unwrap()];
    let maxima = (1..cross.len() - 1)
        .filter(|&i| cross[i] > cross[i - 1] && cross[i] >= cross[i + 1])
        .map(|i| grid[i])
        .collect();
    (peak, maxima)
}

fn freq_cost(freqs: &[f64]) -> (f64, Vec<f64>, usize) {
    let n = freqs.iter().filter(|f| (0.1..=20.0).contains(*f)).count();
    let mut e: Vec<f64> = HORIZONTAL_HZ
        .iter()
        .enumerate()
        .map(|(i, f)| rel(freqs[i], *f))
        .collect();
    for f in VERTICAL_HZ.iter().chain([SECONDARY_HZ].iter()) {
        e.push(rel(nearest(freqs, *f), *f));
    }
    (
        e.iter().map(|x| x * x).sum::<f64>() + 100.0 * (n as f64 - 10.0).powi(2),
        e,
        n,
    )
}

/// Paper modes (section 5) that are printed as numbers: horizontal 1–3, vertical 1–2 and the
/// secondary resonance of the conclusions.
const HORIZONTAL_HZ: [f64; 3] = [1.586, 3.347, 5.327];
const VERTICAL_HZ: [f64; 2] = [8.611, 8.822];
const SECONDARY_HZ: f64 = 12.99;
const AM_PEAK_HZ: f64 = 7.85;
const CROSS_PEAKS_HZ: [f64; 2] = [4.42, 9.11];

fn model(f_i: f64, f_kr: f64, f_cr: f64) -> SemiSupineHuman {
    let mut p = SemiSupineParameters {
        lever_arm_unit: LeverArmUnit::Metre,
        ..SemiSupineParameters::default()
    };
    p.segment_inertia_kg_m2.iter_mut().for_each(|v| *v *= f_i);
    p.joint_rotational_stiffness_nm_per_rad
        .iter_mut()
        .for_each(|v| *v *= f_kr);
    p.joint_rotational_damping_nm_s_per_rad
        .iter_mut()
        .for_each(|v| *v *= f_cr);
    SemiSupineHuman::new(&p).unwrap()
}

fn rel(model: f64, paper: f64) -> f64 {
    100.0 * (model / paper - 1.0)
}

fn nearest(values: &[f64], target: f64) -> f64 {
    values
        .iter()
        .copied()
        .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
        .unwrap_or(f64::NAN)
}

struct Score {
    modes_in_range: usize,
    freqs: Vec<f64>,
    mode_errors_pct: Vec<f64>,
    am_peak_hz: f64,
    cross_maxima: Vec<f64>,
}

fn modal_score(m: &SemiSupineHuman) -> (usize, Vec<f64>, Vec<f64>) {
    let freqs: Vec<f64> = m.modes.iter().map(|m| m.frequency_hz).collect();
    let n = m.modes_in_analysis_range().count();
    // first three modes against the horizontal ones, nearest mode for the others
    let mut e: Vec<f64> = HORIZONTAL_HZ
        .iter()
        .enumerate()
        .map(|(i, f)| rel(freqs[i], *f))
        .collect();
    for f in VERTICAL_HZ.iter().chain([SECONDARY_HZ].iter()) {
        e.push(rel(nearest(&freqs, *f), *f));
    }
    (n, freqs, e)
}

fn score(m: &SemiSupineHuman) -> Score {
    let (modes_in_range, freqs, mode_errors_pct) = modal_score(m);
    let grid = frf::linear_grid(0.5, 20.0, 976).unwrap();
    let specs: Vec<FrfSpec> = vec![
        SemiSupineHuman::vertical_apparent_mass_spec(),
        SemiSupineHuman::cross_axis_apparent_mass_spec(),
    ];
    let r = frf::frequency_responses(&m.state_space, &specs, &grid).unwrap();
    let am = r[0].modulus();
    let am_peak_hz = grid[(0..am.len())
        .max_by(|&a, &b| am[a].total_cmp(&am[b]))
        .unwrap()];
    let c = r[1].modulus();
    let cross_maxima = (1..c.len() - 1)
        .filter(|&i| c[i] > c[i - 1] && c[i] >= c[i + 1])
        .map(|i| grid[i])
        .collect();
    Score {
        modes_in_range,
        freqs,
        mode_errors_pct,
        am_peak_hz,
        cross_maxima,
    }
}

fn print_row(label: &str, f: (f64, f64, f64), s: &Score) {
    let ce: Vec<f64> = CROSS_PEAKS_HZ
        .iter()
        .map(|p| rel(nearest(&s.cross_maxima, *p), *p))
        .collect();
    let e = &s.mode_errors_pct;
    let worst_h = e[..3].iter().fold(0.0f64, |a, b| a.max(b.abs()));
    println!(
        "{label:<34} fI={:8.1e} fkr={:8.1e} fcr={:8.1e} | n={:2} | h {:+6.1} {:+6.1} {:+6.1} | v {:+5.1} {:+5.1} | 12.99 {:+5.1} | AM {:5.2} Hz {:+5.1} | cross {:+5.1} {:+5.1} | worst h {:5.1}",
        f.0, f.1, f.2, s.modes_in_range, e[0], e[1], e[2], e[3], e[4], e[5], s.am_peak_hz, rel(s.am_peak_hz, AM_PEAK_HZ), ce[0], ce[1], worst_h
    );
}

fn main() {
    let scan = std::env::args().any(|a| a == "scan");
    if std::env::args().any(|a| a == "mixed") {
        mixed();
        return;
    }
    // Lever-arm unit L of the Table 1 numbers [m per printed unit], relative to the true mm.
    let lengths: [(&str, f64); 3] = [("L=mm", 1.0), ("L=cm", 10.0), ("L=mm-as-m", 1000.0)];
    let inertias: [(&str, f64); 4] = [
        ("I=kg·m²", 1.0),
        ("I=kg·dm²", 1e-2),
        ("I=kg·cm²", 1e-4),
        ("I=kg·mm²", 1e-6),
    ];
    let rotational: [(&str, f64); 6] = [
        ("r=N·m/rad", 1.0),
        ("r=N·m/deg", 180.0 / std::f64::consts::PI),
        ("r=N·cm/rad", 1e-2),
        ("r=N·mm/rad", 1e-3),
        ("r=N·mm/deg", 1e-3 * 180.0 / std::f64::consts::PI),
        ("r=×π/180", std::f64::consts::PI / 180.0),
    ];
    println!("errors in %: first three modes vs 1.586/3.347/5.327 Hz; nearest mode to 8.611/8.822/12.99 Hz; AM peak vs 7.85 Hz; nearest cross-axis maximum to 4.42/9.11 Hz");
    let mut rows: Vec<(String, (f64, f64, f64), Score, f64)> = Vec::new();
    for (ln, l) in lengths {
        for (iname, iu) in inertias {
            for (rn, ru) in rotational {
                for (cn, cu) in rotational {
                    let f = (iu / (l * l), ru / (l * l), cu / (l * l));
                    let s = score(&model(f.0, f.1, f.2));
                    let e = &s.mode_errors_pct;
                    let ce: Vec<f64> = CROSS_PEAKS_HZ
                        .iter()
                        .map(|p| rel(nearest(&s.cross_maxima, *p), *p))
                        .collect();
                    let cost = e.iter().map(|x| x * x).sum::<f64>()
                        + rel(s.am_peak_hz, AM_PEAK_HZ).powi(2)
                        + ce.iter().map(|x| x * x).sum::<f64>()
                        + 100.0 * (s.modes_in_range as f64 - 10.0).powi(2);
                    rows.push((format!("{ln} {iname} {rn} c{}", &cn[1..]), f, s, cost));
                }
            }
        }
    }
    rows.sort_by(|a, b| a.3.total_cmp(&b.3));
    println!(
        "{} readings; best 25 by rms error (plus 100 per mode count off 10):",
        rows.len()
    );
    for (label, f, s, _) in rows.iter().take(25) {
        print_row(label, *f, s);
    }
    for (label, f, s, _) in rows
        .iter()
        .filter(|r| r.1 == (1.0, 1.0, 1.0) || r.1 == (1e-6, 1e-6, 1e-6))
        .take(2)
    {
        print_row(&format!("reference {label}"), *f, s);
        println!(
            "   modes {:?}",
            s.freqs
                .iter()
                .take(12)
                .map(|f| (f * 1000.0).round() / 1000.0)
                .collect::<Vec<_>>()
        );
    }

    if scan {
        // Continuous scan of (f_I, f_kr) with f_cr = f_kr, modes only: the best horizontal fit.
        println!(
            "\ncontinuous scan, log10 f_I and log10 f_kr in −8…+2 step 0.25; modal errors only"
        );
        let mut best: Vec<(f64, f64, f64, Vec<f64>, usize, Vec<f64>)> = Vec::new();
        let steps: Vec<f64> = (0..=40).map(|i| -8.0 + 0.25 * i as f64).collect();
        for &a in &steps {
            for &b in &steps {
                let m = model(10f64.powf(a), 10f64.powf(b), 10f64.powf(b));
                let (n, freqs, e) = modal_score(&m);
                let cost = e.iter().map(|x| x * x).sum::<f64>() + 100.0 * (n as f64 - 10.0).powi(2);
                best.push((a, b, cost, e, n, freqs));
            }
        }
        best.sort_by(|x, y| x.2.total_cmp(&y.2));
        for (a, b, cost, e, n, freqs) in best.iter().take(15) {
            println!(
                "log fI {a:+5.2} log fkr {b:+5.2} cost {cost:8.1} n={n:2} errors {:?} modes {:?}",
                e.iter()
                    .map(|x| (x * 10.0).round() / 10.0)
                    .collect::<Vec<_>>(),
                freqs
                    .iter()
                    .take(11)
                    .map(|f| (f * 100.0).round() / 100.0)
                    .collect::<Vec<_>>()
            );
        }
        // and horizontal-only: how close can the first three modes get at all?
        best.sort_by(|x, y| {
            let h = |e: &Vec<f64>| e[..3].iter().map(|v| v * v).sum::<f64>();
            h(&x.3).total_cmp(&h(&y.3))
        });
        println!("best by the three horizontal modes alone:");
        for (a, b, _, e, n, freqs) in best.iter().take(8) {
            println!(
                "log fI {a:+5.2} log fkr {b:+5.2} n={n:2} errors {:?} modes {:?}",
                e.iter()
                    .map(|x| (x * 10.0).round() / 10.0)
                    .collect::<Vec<_>>(),
                freqs
                    .iter()
                    .take(11)
                    .map(|f| (f * 100.0).round() / 100.0)
                    .collect::<Vec<_>>()
            );
        }
    }
}

/// Mixed readings: joint and contact lever arms (x, z separately) in mm numbers (×1000),
/// cm numbers (×10), true (×1), or shrunk (×0.1, ×0.001), with and without x/z swapped, over a
/// coarse (f_I, f_kr) grid.
fn mixed() {
    let (am, cross) = mixed_peaks(1.0, 1.0, Vector2::new(1e3, 1e3), Vector2::new(1e3, 1e3), 0);
    println!("check, millimetre reading: AM peak {am:.2} Hz, cross-axis maxima {cross:?}");
    // FINE=1: half-decade arm scales, swap settings 0 and 3 only
    let fine = std::env::var("FINE").is_ok();
    let scales: Vec<f64> = if fine {
        (-6..=6).map(|k| 10f64.powf(k as f64 / 2.0)).collect()
    } else {
        vec![1e-3, 1e-1, 1.0, 10.0, 1e3]
    };
    let mut rows = Vec::new();
    let logs: Vec<f64> = if fine {
        vec![-8.0, -4.0, -2.0, -1.0, 0.0, 1.0]
    } else {
        (0..=10).map(|i| -8.0 + 1.0 * i as f64).collect()
    };
    let swaps: Vec<u8> = if fine { vec![0, 3] } else { vec![0, 1, 2, 3] };
    for &swap in &swaps {
        for &jx in &scales {
            for &jz in &scales {
                for &cx in &scales {
                    for &cz in &scales {
                        for &a in &logs {
                            for &b in if fine {
                                &[-6.0, 0.0][..]
                            } else {
                                &[-8.0, -6.0, -3.0, 0.0, 2.0][..]
                            } {
                                let freqs = mixed_modes(
                                    10f64.powf(a),
                                    10f64.powf(b),
                                    Vector2::new(jx, jz),
                                    Vector2::new(cx, cz),
                                    swap,
                                );
                                let (cost, e, n) = freq_cost(&freqs);
                                rows.push((cost, swap, jx, jz, cx, cz, a, b, e, n, freqs));
                            }
                        }
                    }
                }
            }
        }
    }
    rows.sort_by(|x, y| x.0.total_cmp(&y.0));
    for limit in [2.0, 5.0] {
        let counts: Vec<usize> = swaps
            .iter()
            .copied()
            .map(|sw| {
                rows.iter()
                    .filter(|r| r.1 == sw && r.8[..3].iter().all(|e| e.abs() < limit))
                    .count()
            })
            .collect();
        let with_vertical: Vec<usize> = swaps
            .iter()
            .copied()
            .map(|sw| {
                rows.iter()
                    .filter(|r| r.1 == sw && r.8.iter().all(|e| e.abs() < limit) && r.9 == 10)
                    .count()
            })
            .collect();
        println!("readings (of {} per swap setting) with the three horizontal modes within {limit} %: {counts:?}; with all six modal numbers and ten modes: {with_vertical:?} (swap settings {swaps:?})", rows.len() / swaps.len());
    }
    // the apparent-mass peak of every reading with all six modal numbers within 5 % and ten modes
    let good: Vec<_> = rows
        .iter()
        .filter(|r| r.8.iter().all(|e| e.abs() < 5.0) && r.9 == 10)
        .collect();
    let am_errors: Vec<f64> = good
        .iter()
        .map(|r| {
            rel(
                mixed_peaks(
                    10f64.powf(r.6),
                    10f64.powf(r.7),
                    Vector2::new(r.2, r.3),
                    Vector2::new(r.4, r.5),
                    r.1,
                )
                .0,
                AM_PEAK_HZ,
            )
        })
        .collect();
    let closest = am_errors
        .iter()
        .copied()
        .min_by(|a, b| a.abs().total_cmp(&b.abs()));
    println!("{} readings with all six modal numbers within 5 %: vertical apparent-mass peak error closest to 0: {closest:?} %", good.len());
    // full cost (modes + apparent-mass peaks) of the best by modes
    let mut full: Vec<_> = rows
        .iter()
        .take(if fine { 3000 } else { 400 })
        .map(|r| {
            let (am, cross) = mixed_peaks(
                10f64.powf(r.6),
                10f64.powf(r.7),
                Vector2::new(r.2, r.3),
                Vector2::new(r.4, r.5),
                r.1,
            );
            let ce: f64 = CROSS_PEAKS_HZ
                .iter()
                .map(|p| rel(nearest(&cross, *p), *p).powi(2))
                .sum();
            (r.0 + rel(am, AM_PEAK_HZ).powi(2) + ce, r, am, cross)
        })
        .collect();
    full.sort_by(|x, y| x.0.total_cmp(&y.0));
    println!("best 15 of the best by modes, ranked by modes + AM peak + cross-axis peaks:");
    for (cost, r, am, cross) in full.iter().take(15) {
        println!(
            "full cost {cost:7.1} swap={} joint x{:.2e} z{:.2e} contact x{:.2e} z{:.2e} log fI {:+} log fkr {:+} e {:?} AM {am:.2} Hz ({:+.1} %) cross {:?}",
            r.1, r.2, r.3, r.4, r.5, r.6, r.7,
            r.8.iter().map(|x| (x * 10.0).round() / 10.0).collect::<Vec<_>>(),
            rel(*am, AM_PEAK_HZ),
            cross.iter().map(|f| (f * 100.0).round() / 100.0).collect::<Vec<_>>()
        );
    }
    println!("{} mixed readings; best 30 (errors: modes 1-3 vs 1.586/3.347/5.327, nearest to 8.611/8.822/12.99, %)", rows.len());
    let filter = std::env::var("UNIFORM").is_ok();
    let no_swap = std::env::var("NO_SWAP").is_ok();
    for (cost, swap, jx, jz, cx, cz, a, b, e, n, freqs) in rows
        .iter()
        .filter(|r| !filter || (r.2 == r.3 && r.3 == r.4 && r.4 == r.5))
        .filter(|r| !no_swap || r.1 == 0)
        .take(30)
    {
        let (am, cross) = mixed_peaks(
            10f64.powf(*a),
            10f64.powf(*b),
            Vector2::new(*jx, *jz),
            Vector2::new(*cx, *cz),
            *swap,
        );
        println!(
            "cost {cost:7.1} swap={swap} joint x{jx:.2e} z{jz:.2e} contact x{cx:.2e} z{cz:.2e} log fI {a:+} log fkr {b:+} n={n} e {:?} modes {:?}",
            e.iter().map(|x| (x * 10.0).round() / 10.0).collect::<Vec<_>>(),
            freqs.iter().take(11).map(|f| (f * 100.0).round() / 100.0).collect::<Vec<_>>()
        );
        println!(
            "    AM peak {am:.2} Hz ({:+.1} %), cross-axis maxima {:?}",
            rel(am, AM_PEAK_HZ),
            cross
                .iter()
                .map(|f| (f * 100.0).round() / 100.0)
                .collect::<Vec<_>>()
        );
    }
}
