//! Reproduces the reconstruction of the geometry Pankoke et al. does not print: a bounded
//! Nelder–Mead search over the anatomical unknowns (within their anatomical ranges) that
//! matches the Table 3 natural frequencies by mode character for the 82 kg / 1.76 m subject
//! and keeps torso and pelvis level under gravity with the Table 4 F₀/M₀.
//! Run: `cargo run --release --example fit_geometry`; it prints the geometry to put into
//! `ReconstructedGeometry::default()`.
use nalgebra::Vector2;
use seated_human::models::seated_human::geometry::ReconstructedGeometry;
use seated_human::models::seated_human::linear::TABLE3_FREQUENCIES_HZ;
use seated_human::models::seated_human::{Posture, SeatedHuman, SeatedHumanParameters};

/// (name, lower, upper) of each unknown, in mm or degrees.
const BOUNDS: [(&str, f64, f64); 15] = [
    ("l5s1_x_mm", -60.0, 10.0),
    ("l5s1_z_mm", 20.0, 80.0),
    ("spine_tilt_deg", 0.0, 30.0),
    ("lordosis_deg", 0.0, 10.0),
    ("back_muscle_offset_mm", 40.0, 80.0),
    ("back_muscle_torso_height_mm", 120.0, 260.0),
    ("back_muscle_pelvis_height_mm", -40.0, 30.0),
    ("viscera_offset_mm", 50.0, 100.0),
    ("seat_x_mm", -40.0, 40.0),
    ("seat_z_mm", -110.0, -60.0),
    ("hip_x_mm", 30.0, 110.0),
    ("hip_z_mm", -70.0, 0.0),
    ("shoulder_dx_mm", -80.0, 0.0),
    ("contact_angle_deg", 0.0, 180.0),
    ("spinous_offset_mm", 34.0, 38.0),
];

fn geometry(x: &[f64]) -> ReconstructedGeometry {
    let mut g = ReconstructedGeometry::default();
    g.l5s1_centre_m = Vector2::new(x[0], x[1]) * 1e-3;
    g.spine_tilt_l5s1_rad = x[2].to_radians();
    g.lordosis_per_level_rad = x[3].to_radians();
    g.back_muscle_offset_m = x[4] * 1e-3;
    g.back_muscle_torso_height_m = x[5] * 1e-3;
    g.back_muscle_pelvis_height_m = x[6] * 1e-3;
    g.viscera_offset_m = x[7] * 1e-3;
    g.seat_contact_from_pelvis_m = Vector2::new(x[8], x[9]) * 1e-3;
    g.hip_from_pelvis_m = Vector2::new(x[10], x[11]) * 1e-3;
    // Shoulder 144 mm from the upper-arm centre of gravity (0.436 × 0.186 × 1.742 m ≈ 141 mm).
    let dx = x[12];
    let dz = (144.0f64 * 144.0 - dx * dx).max(0.0).sqrt();
    g.shoulder_from_upper_arm_m = Vector2::new(dx, dz) * 1e-3;
    g.forearm_contact_angle_rad = x[13].to_radians();
    g.spinous_offset_m = x[14] * 1e-3;
    g
}

fn cost(x: &[f64], verbose: bool) -> f64 {
    let mut penalty = 0.0;
    for (i, (_, lo, hi)) in BOUNDS.iter().enumerate() {
        let span = hi - lo;
        if x[i] < *lo {
            penalty += ((lo - x[i]) / span).powi(2) * 100.0;
        }
        if x[i] > *hi {
            penalty += ((x[i] - hi) / span).powi(2) * 100.0;
        }
    }
    let p = SeatedHumanParameters { body_height_m: 1.76, body_mass_kg: 82.0, posture: Posture::Standard, ..Default::default() };
    let m = match SeatedHuman::with_geometry(&p, &geometry(x)) {
        Ok(m) => m,
        Err(_) => return 1e6,
    };
    let mut c = penalty;
    for (t, f) in TABLE3_FREQUENCIES_HZ.iter().enumerate() {
        match m.diagnostics.table3_match[t] {
            Some(i) => {
                let e = (m.linear.modes[i].frequency_hz / f).ln();
                // Least squares, plus a steep hinge beyond ±5 % so that no mode is left far off.
                c += e * e + 10.0 * (e.abs() - 0.05).max(0.0).powi(2);
                if verbose {
                    println!("mode {}: {:.3} Hz vs {f} ({:+.1} %) {}", t + 1, m.linear.modes[i].frequency_hz, (m.linear.modes[i].frequency_hz / f - 1.0) * 100.0, m.linear.modes[i].description);
                }
            }
            None => c += 1.0,
        }
    }
    let tp = m.diagnostics.static_torso_pitch_rad;
    let pp = m.diagnostics.static_pelvis_pitch_rad;
    c += 20.0 * (tp * tp + pp * pp);
    if verbose {
        println!("torso pitch {:.2}°, pelvis pitch {:.2}°, L5S1 Fc {:.0} N", tp.to_degrees(), pp.to_degrees(), m.static_output("L5S1_Fc").unwrap());
    }
    c
}

fn nelder_mead(start: Vec<f64>, steps: &[f64], iterations: usize) -> Vec<f64> {
    let n = start.len();
    let mut simplex: Vec<Vec<f64>> = vec![start.clone()];
    for i in 0..n {
        let mut v = start.clone();
        v[i] += steps[i];
        simplex.push(v);
    }
    let mut values: Vec<f64> = simplex.iter().map(|v| cost(v, false)).collect();
    for _ in 0..iterations {
        let mut idx: Vec<usize> = (0..=n).collect();
        idx.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
        simplex = idx.iter().map(|&i| simplex[i].clone()).collect();
        values = idx.iter().map(|&i| values[i]).collect();
        let centroid: Vec<f64> = (0..n).map(|j| simplex[..n].iter().map(|v| v[j]).sum::<f64>() / n as f64).collect();
        let point = |t: f64| -> Vec<f64> { (0..n).map(|j| centroid[j] + t * (simplex[n][j] - centroid[j])).collect() };
        let xr = point(-1.0);
        let fr = cost(&xr, false);
        if fr < values[0] {
            let xe = point(-2.0);
            let fe = cost(&xe, false);
            if fe < fr { simplex[n] = xe; values[n] = fe; } else { simplex[n] = xr; values[n] = fr; }
        } else if fr < values[n - 1] {
            simplex[n] = xr;
            values[n] = fr;
        } else {
            let xc = point(0.5);
            let fc = cost(&xc, false);
            if fc < values[n] {
                simplex[n] = xc;
                values[n] = fc;
            } else {
                for i in 1..=n {
                    simplex[i] = (0..n).map(|j| simplex[0][j] + 0.5 * (simplex[i][j] - simplex[0][j])).collect();
                    values[i] = cost(&simplex[i], false);
                }
            }
        }
    }
    let best = (0..=n).min_by(|&a, &b| values[a].total_cmp(&values[b])).unwrap();
    simplex[best].clone()
}

fn main() {
    let g = ReconstructedGeometry::default();
    let mut x = vec![
        g.l5s1_centre_m.x * 1e3, g.l5s1_centre_m.y * 1e3, g.spine_tilt_l5s1_rad.to_degrees(), g.lordosis_per_level_rad.to_degrees(),
        g.back_muscle_offset_m * 1e3, g.back_muscle_torso_height_m * 1e3, g.back_muscle_pelvis_height_m * 1e3, g.viscera_offset_m * 1e3,
        g.seat_contact_from_pelvis_m.x * 1e3, g.seat_contact_from_pelvis_m.y * 1e3, g.hip_from_pelvis_m.x * 1e3, g.hip_from_pelvis_m.y * 1e3,
        g.shoulder_from_upper_arm_m.x * 1e3, g.forearm_contact_angle_rad.to_degrees(), g.spinous_offset_m * 1e3,
    ];
    println!("start cost {:.4}", cost(&x, true));
    let steps: Vec<f64> = BOUNDS.iter().map(|(_, lo, hi)| (hi - lo) * 0.2).collect();
    for round in 0..6 {
        x = nelder_mead(x, &steps, 1500);
        println!("round {round}: cost {:.5}", cost(&x, false));
    }
    cost(&x, true);
    for (i, (name, _, _)) in BOUNDS.iter().enumerate() {
        println!("{name} = {:.2}", x[i]);
    }
}
