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

/// The test of the semi-supine matrices, for its transcription of Appendix A.
#[path = "../tests/semi_supine_matrices.rs"]
#[allow(dead_code)]
mod matrices;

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
    let (k, _) = mixed_stiffness(&p, f_kr, s_joint, s_contact, swap);
    let m = mass_matrix(&p, f_i);
    match modal::undamped_modes(&m, &k) {
        Ok(modes) => modes.natural_frequencies_hz,
        Err(_) => vec![f64::NAN; 15],
    }
}

/// The stiffness matrix and f_k of a mixed reading, the rotational stiffnesses multiplied by
/// `f_kr`.
fn mixed_stiffness(p: &SemiSupineParameters, f_kr: f64, s_joint: Vector2<f64>, s_contact: Vector2<f64>, swap: u8) -> (DMatrix<f64>, DVector<f64>) {
    let kr: [f64; 4] = std::array::from_fn(|k| p.joint_rotational_stiffness_nm_per_rad[k] * f_kr);
    appendix_a(
        p,
        s_joint,
        s_contact,
        swap,
        &p.contact_horizontal_stiffness_n_per_m,
        &p.contact_vertical_stiffness_n_per_m,
        &p.joint_translational_stiffness_n_per_m,
        &kr,
    )
}

/// The diagonal mass matrix of Appendix A with the inertias multiplied by `f_i`.
fn mass_matrix(p: &SemiSupineParameters, f_i: f64) -> DMatrix<f64> {
    DMatrix::from_diagonal(&DVector::from_fn(15, |i, _| {
        if i % 3 == 2 {
            p.segment_inertia_kg_m2[i / 3] * f_i
        } else {
            p.segment_mass_kg[i / 3]
        }
    }))
}

/// A lever arm `d` of a mixed reading: scaled per component by `s`, x and z exchanged first
/// when `swap`.
fn arm(d: Vector2<f64>, s: Vector2<f64>, swap: bool) -> Vector2<f64> {
    if swap {
        Vector2::new(d.y, d.x).component_mul(&s)
    } else {
        d.component_mul(&s)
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
    let dj = |i: usize, k: usize| arm(g.joint_m[k - 1] - g.cog_m[i - 1], s_joint, swap & 1 != 0);
    let dc = |i: usize| arm(g.contact_m[i - 1] - g.cog_m[i - 1], s_contact, swap & 2 != 0);
    matrices::appendix_a_with(dj, dc, horizontal, vertical, joint, rotational)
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
    let cr: [f64; 4] = std::array::from_fn(|k| p.joint_rotational_damping_nm_s_per_rad[k] * f_kr);
    let (k, fk) = mixed_stiffness(&p, f_kr, s_joint, s_contact, swap);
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
    let m = mass_matrix(&p, f_i);
    let g = &p.geometry;
    let dc: Vec<Vector2<f64>> = (0..5)
        .map(|i| arm(g.contact_m[i] - g.cog_m[i], s_contact, swap & 2 != 0))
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
    (highest_peak_hz(&grid, &am), local_maxima_hz(&grid, &cross))
}

/// The frequency [Hz] of the largest of `values` on `grid`.
fn highest_peak_hz(grid: &[f64], values: &[f64]) -> f64 {
    grid[(0..values.len())
        .max_by(|&x, &y| values[x].total_cmp(&values[y]))
        .unwrap()]
}

/// The frequencies [Hz] of the local maxima of `values` on `grid`.
fn local_maxima_hz(grid: &[f64], values: &[f64]) -> Vec<f64> {
    (1..values.len() - 1)
        .filter(|&i| values[i] > values[i - 1] && values[i] >= values[i + 1])
        .map(|i| grid[i])
        .collect()
}

fn freq_cost(freqs: &[f64]) -> (f64, Vec<f64>, usize) {
    let n = freqs.iter().filter(|f| (0.1..=20.0).contains(*f)).count();
    let e = mode_errors_pct(freqs);
    (
        e.iter().map(|x| x * x).sum::<f64>() + 100.0 * (n as f64 - 10.0).powi(2),
        e,
        n,
    )
}

/// Errors [%] of the first three modes against the horizontal ones, and of the nearest mode
/// against each vertical one and the secondary resonance.
fn mode_errors_pct(freqs: &[f64]) -> Vec<f64> {
    let mut e: Vec<f64> = HORIZONTAL_HZ
        .iter()
        .enumerate()
        .map(|(i, f)| rel(freqs[i], *f))
        .collect();
    for f in VERTICAL_HZ.iter().chain([SECONDARY_HZ].iter()) {
        e.push(rel(nearest(freqs, *f), *f));
    }
    e
}

/// Errors [%] of the nearest of `maxima` against each printed cross-axis peak.
fn cross_errors_pct(maxima: &[f64]) -> Vec<f64> {
    CROSS_PEAKS_HZ
        .iter()
        .map(|p| rel(nearest(maxima, *p), *p))
        .collect()
}

/// `values` rounded to multiples of 1 / `per_unit`, for printing.
fn rounded(values: &[f64], per_unit: f64) -> Vec<f64> {
    values.iter().map(|x| (x * per_unit).round() / per_unit).collect()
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
    let e = mode_errors_pct(&freqs);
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
    Score {
        modes_in_range,
        freqs,
        mode_errors_pct,
        am_peak_hz: highest_peak_hz(&grid, &r[0].modulus()),
        cross_maxima: local_maxima_hz(&grid, &r[1].modulus()),
    }
}

fn print_row(label: &str, f: (f64, f64, f64), s: &Score) {
    let ce = cross_errors_pct(&s.cross_maxima);
    let e = &s.mode_errors_pct;
    let worst_h = e[..3].iter().fold(0.0f64, |a, b| a.max(b.abs()));
    println!(
        "{label:<34} fI={:8.1e} fkr={:8.1e} fcr={:8.1e} | n={:2} | h {:+6.1} {:+6.1} {:+6.1} | v {:+5.1} {:+5.1} | 12.99 {:+5.1} | AM {:5.2} Hz {:+5.1} | cross {:+5.1} {:+5.1} | worst h {:5.1}",
        f.0, f.1, f.2, s.modes_in_range, e[0], e[1], e[2], e[3], e[4], e[5], s.am_peak_hz, rel(s.am_peak_hz, AM_PEAK_HZ), ce[0], ce[1], worst_h
    );
}

/// One row of the continuous scan: log10 f_I, log10 f_kr, the cost when given, the modal
/// errors [%] and the first eleven modes [Hz].
fn print_scan_row(a: f64, b: f64, cost: Option<f64>, e: &[f64], n: usize, freqs: &[f64]) {
    let cost = cost.map(|c| format!(" cost {c:8.1}")).unwrap_or_default();
    println!(
        "log fI {a:+5.2} log fkr {b:+5.2}{cost} n={n:2} errors {:?} modes {:?}",
        rounded(e, 10.0),
        rounded(&freqs[..freqs.len().min(11)], 100.0)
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
                    let ce = cross_errors_pct(&s.cross_maxima);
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
        println!("   modes {:?}", rounded(&s.freqs[..s.freqs.len().min(12)], 1000.0));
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
            print_scan_row(*a, *b, Some(*cost), e, *n, freqs);
        }
        // and horizontal-only: how close can the first three modes get at all?
        best.sort_by(|x, y| {
            let h = |e: &Vec<f64>| e[..3].iter().map(|v| v * v).sum::<f64>();
            h(&x.3).total_cmp(&h(&y.3))
        });
        println!("best by the three horizontal modes alone:");
        for (a, b, _, e, n, freqs) in best.iter().take(8) {
            print_scan_row(*a, *b, None, e, *n, freqs);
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
            let ce: f64 = cross_errors_pct(&cross).iter().map(|e| e.powi(2)).sum();
            (r.0 + rel(am, AM_PEAK_HZ).powi(2) + ce, r, am, cross)
        })
        .collect();
    full.sort_by(|x, y| x.0.total_cmp(&y.0));
    println!("best 15 of the best by modes, ranked by modes + AM peak + cross-axis peaks:");
    for (cost, r, am, cross) in full.iter().take(15) {
        println!(
            "full cost {cost:7.1} swap={} joint x{:.2e} z{:.2e} contact x{:.2e} z{:.2e} log fI {:+} log fkr {:+} e {:?} AM {am:.2} Hz ({:+.1} %) cross {:?}",
            r.1, r.2, r.3, r.4, r.5, r.6, r.7,
            rounded(&r.8, 10.0),
            rel(*am, AM_PEAK_HZ),
            rounded(cross, 100.0)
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
            rounded(e, 10.0),
            rounded(&freqs[..freqs.len().min(11)], 100.0)
        );
        println!(
            "    AM peak {am:.2} Hz ({:+.1} %), cross-axis maxima {:?}",
            rel(am, AM_PEAK_HZ),
            rounded(&cross, 100.0)
        );
    }
}
