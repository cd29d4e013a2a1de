//! ISO 2631-1 weightings and evaluation values, ISO 2631-5 dose and risk, and the
//! counting methods, against the standards' numbers in `tests/data/` (sources in
//! `tests/data/README.md`: ISO 2631-5:2018 clause 5, ISO 2631-1:1997 Table A.2).

use seated_human::assessment::counting::{class_boundary_crossings, rainflow};
use seated_human::assessment::iso2631_5::{self, Population, Sex};
use seated_human::assessment::metrics::{self, ExposureLevel};
use seated_human::assessment::Weighting;
use std::f64::consts::PI;

/// Rows of a reference CSV (header skipped).
fn csv(name: &str) -> Vec<Vec<f64>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");
    let text = std::fs::read_to_string(format!("{path}/{name}")).unwrap_or_else(|e| panic!("{path}/{name}: {e}"));
    text.lines().skip(1).filter(|l| !l.trim().is_empty()).map(|l| l.split(',').map(|x| x.trim().parse().unwrap()).collect()).collect()
}

#[test]
fn wk_and_wd_moduli_match_iso2631_1_weighting_check_csv() {
    let mut worst = [0.0f64; 2];
    for row in csv("iso2631-1-weighting-check.csv") {
        for (k, w) in [Weighting::Wk, Weighting::Wd].into_iter().enumerate() {
            let m = w.response(row[0]).norm();
            // the csv has 4 decimals: allow its rounding plus 0.1 %
            let e = (m - row[k + 1]).abs();
            worst[k] = worst[k].max(e / row[k + 1]);
            assert!(e < 5e-5 + 1e-3 * row[k + 1], "{} at {} Hz: {m:.4} vs {}", w.name(), row[0], row[k + 1]);
        }
    }
    println!("analogue Wk, Wd vs iso2631-1-weighting-check.csv: worst {:.2e}, {:.2e}", worst[0], worst[1]);
}

#[test]
fn digital_weightings_follow_the_analogue_ones() {
    // 1 kHz (co-simulation at 1 ms): complex error within 1 % to 20 Hz and 2 % to 40 Hz
    let fs = 1000.0;
    for w in Weighting::ALL {
        let filter = w.filter(fs);
        let (mut worst20, mut worst40) = (0.0f64, 0.0f64);
        for i in 0..=40 {
            let f = 0.1 * (400.0f64).powf(i as f64 / 40.0); // 0.1 … 40 Hz
            let a = w.response(f);
            let e = (filter.response(f, fs) - a).norm() / a.norm().max(1e-3);
            worst40 = worst40.max(e);
            if f <= 20.0 {
                worst20 = worst20.max(e);
            }
        }
        println!("{}: digital vs analogue at {fs} Hz: worst {worst20:.2e} to 20 Hz, {worst40:.2e} to 40 Hz", w.name());
        assert!(worst20 < 0.01 && worst40 < 0.02, "{}: {worst20} {worst40}", w.name());
    }
}

#[test]
fn time_domain_weighting_of_a_sine_gives_the_tabulated_gain() {
    let fs = 1000.0;
    for (f, wk) in [(1.0, 0.4825), (5.0, 1.0388), (16.0, 0.7687)] {
        let x: Vec<f64> = (0..(20.0 * fs) as usize).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect();
        let y = seated_human::assessment::weight(Weighting::Wk, &x, fs);
        let tail = &y[(10.0 * fs) as usize..];
        let gain = metrics::rms(tail) * 2f64.sqrt();
        assert!((gain / wk - 1.0).abs() < 0.01, "Wk at {f} Hz: {gain} vs {wk}");
    }
}

#[test]
fn evaluation_values_of_known_signals() {
    let fs = 100.0;
    let x: Vec<f64> = (0..1000).map(|i| 2.0 * (2.0 * PI * 2.0 * i as f64 / fs).sin()).collect();
    let s = metrics::summary(&x, fs);
    assert!((s.rms - 2f64.sqrt()).abs() < 1e-9);
    assert!((s.crest_factor - 2f64.sqrt()).abs() < 5e-3, "crest factor {}", s.crest_factor);
    assert!((s.mtvv - 2f64.sqrt()).abs() < 1e-6);
    // VDV of a sine amplitude A over T: (3/8 A⁴ T)^¼
    assert!((s.vdv - (3.0 / 8.0 * 16.0 * 10.0f64).powf(0.25)).abs() < 1e-6);
    assert!((metrics::vector_sum([1.0, 1.0, 1.0], metrics::K_HEALTH) - (1.96 + 1.96 + 1.0f64).sqrt()).abs() < 1e-12);
    // A(8): 0.4 m/s² in z for 8 h is below the action value; 1.0 m/s² in x (×1.4) is above the limit
    let e = metrics::daily_exposure([0.0, 0.0, 0.4], [0.0, 0.0, 5.0], 600.0, 8.0 * 3600.0);
    assert_eq!(e.a8_level, ExposureLevel::BelowAction);
    assert!((e.a8 - 0.4).abs() < 1e-12);
    assert!((e.vdv - 5.0 * 48f64.powf(0.25)).abs() < 1e-9);
    assert_eq!(e.vdv_level, ExposureLevel::AboveAction);
    let e = metrics::daily_exposure([1.0, 0.0, 0.0], [0.0; 3], 600.0, 8.0 * 3600.0);
    assert_eq!(e.a8_level, ExposureLevel::AboveLimit);
}

#[test]
fn iso2631_5_transfer_function_matches_its_csv() {
    let fs = 2000.0;
    let mut worst = (0.0f64, 0.0f64);
    for row in csv("iso2631-5-2018-clause5-H.csv") {
        let h = iso2631_5::response(row[0]);
        assert!((h.norm() / row[1] - 1.0).abs() < 2e-3, "|H| at {} Hz: {} vs {}", row[0], h.norm(), row[1]);
        let phase = h.arg().to_degrees();
        let dphase = ((phase - row[2] + 540.0) % 360.0) - 180.0;
        assert!(dphase.abs() < 0.1, "phase at {} Hz: {phase} vs {}", row[0], row[2]);
        worst.0 = worst.0.max((h.norm() / row[1] - 1.0).abs());
        worst.1 = worst.1.max(dphase.abs());
        // the time-domain filter: feed a sine, compare the steady amplitude
        let f = row[0];
        let n = ((6.0 / f).max(4.0) * fs) as usize;
        let x: Vec<f64> = (0..n).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect();
        let y = iso2631_5::lumbar_response(&x, fs);
        let tail = &y[n / 2..];
        let amp = tail.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((amp / row[1] - 1.0).abs() < 0.01, "time-domain |H| at {f} Hz: {amp} vs {}", row[1]);
    }
    println!("ISO 2631-5 H vs csv: modulus {:.1e}, phase {:.3}°", worst.0, worst.1);
}

#[test]
fn iso2631_5_worked_example() {
    // five peaks of 40 m/s² → D_z = 55.97 m/s², S_d = 1.62 MPa; male from 20 for 20 years,
    // 120 days a year → R = 1.22, P = 37 %
    let dz = iso2631_5::dose_from_peaks(&[40.0; 5]);
    assert!((dz - 55.97).abs() < 0.005, "D_z {dz}");
    let r = iso2631_5::risk(dz, Population::of(Sex::Male), 120.0, 20.0, 20);
    println!("worked example: D_z {dz:.2}, S_d {:.3} MPa, R {:.3}, P {:.1} %", r.s_d, r.r, 100.0 * r.p);
    assert!((r.s_d - 1.62).abs() < 0.005);
    assert!((r.r - 1.22).abs() < 0.01, "R {}", r.r);
    assert!((r.p - 0.37).abs() < 0.01, "P {}", r.p);
    // peak extraction: positive peaks between zero crossings
    assert_eq!(iso2631_5::positive_peaks(&[0.0, 1.0, 3.0, 2.0, -1.0, 5.0, -2.0, 0.5]), vec![3.0, 5.0, 0.5]);
}

#[test]
fn class_boundary_crossings_follow_equation_6() {
    // a monotonic rise crosses each of the 9 inner boundaries once
    let ramp: Vec<f64> = (0..=50).map(|i| (i as f64).powf(1.5)).collect();
    let (b, c) = class_boundary_crossings(&ramp, 10);
    assert_eq!(b.len(), 11);
    assert_eq!(c[0], 0);
    assert_eq!(c[10], 0);
    assert!(c[1..10].iter().all(|&n| n == 1), "ramp: {c:?}");
    // a sine: every inner boundary crossed once per period on the rising side
    let sine: Vec<f64> = (0..1000).map(|i| (2.0 * PI * i as f64 / 100.0 + 0.1).sin()).collect();
    let (_, c) = class_boundary_crossings(&sine, 10);
    assert!(c[1..10].iter().all(|&n| n == 10 || n == 9), "sine: {c:?}");
}

#[test]
fn rainflow_of_the_astm_e1049_example() {
    // ASTM E1049-85 Fig. 6 load history: -2 1 -3 5 -1 3 -4 4 -2
    let cycles = rainflow(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]);
    let count = |range: f64| cycles.iter().filter(|c| (c.range - range).abs() < 1e-12).map(|c| c.count).sum::<f64>();
    // standard's table: range 3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5
    assert_eq!(count(3.0), 0.5);
    assert_eq!(count(4.0), 1.5);
    assert_eq!(count(6.0), 0.5);
    assert_eq!(count(8.0), 1.0);
    assert_eq!(count(9.0), 0.5);
    assert_eq!(cycles.iter().map(|c| c.count).sum::<f64>(), 4.0);
}

/// ISO 2631-1:1997 Table 3 (Wk, Wd, Wf) and Table 4 (Wc, We, Wj): weighting factors ×1000
/// at the nominal one-third-octave band frequencies, as printed (3 significant figures; the
/// number of decimals fixes the rounding allowed). The standard itself is not in this
/// workspace: the values were transcribed from public reproductions of the two tables and
/// checked for consistency with their neighbours (see the Wd and Wj notes below).
const BANDS_HZ: [f64; 30] = [
    0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0,
    25.0, 31.5, 40.0, 50.0, 63.0, 80.0,
];
const TABLE_3_WK: [&str; 30] = [
    "31.2", "48.6", "79.0", "121", "182", "263", "352", "418", "459", "477", "482", "484", "494", "531", "631", "804", "967", "1039",
    "1054", "1036", "988", "902", "768", "636", "513", "405", "314", "246", "186", "132",
];
/// Wd at 10 Hz is printed as 212 in Table 3; the filter gives 201.7, and 212 breaks the
/// table's own progression (253 → 212 → 161: steps of −16 % and −24 % between neighbours
/// that otherwise fall by 20–22 % per band), so it is taken as a misprint and checked
/// as the one exception.
const TABLE_3_WD: [&str; 30] = [
    "62.4", "97.3", "158", "243", "365", "530", "713", "853", "944", "992", "1011", "1008", "968", "890", "776", "642", "512", "409",
    "323", "253", "212", "161", "125", "100", "80.0", "63.2", "49.4", "38.8", "29.5", "21.1",
];
const TABLE_4_WC: [&str; 30] = [
    "62.4", "97.2", "158", "243", "364", "527", "708", "843", "929", "972", "991", "1000", "1007", "1012", "1017", "1022", "1024",
    "1013", "974", "891", "776", "647", "512", "409", "325", "256", "199", "156", "118", "84.4",
];
const TABLE_4_WE: [&str; 30] = [
    "62.5", "97.5", "159", "245", "368", "536", "723", "862", "939", "941", "880", "772", "632", "512", "409", "323", "253", "202",
    "160", "125", "100", "80.1", "62.5", "50.0", "39.9", "31.6", "24.7", "19.4", "14.8", "10.5",
];
/// Wj at 4 Hz: 628 (one public reproduction prints 528, which would put a dip between
/// 524 at 3.15 Hz and 793 at 5 Hz that no second-order step can make).
const TABLE_4_WJ: [&str; 30] = [
    "31.0", "48.3", "78.5", "120", "181", "262", "351", "417", "458", "478", "484", "485", "483", "482", "489", "524", "628", "793",
    "946", "1017", "1030", "1026", "1018", "1012", "1007", "1001", "991", "972", "931", "843",
];
const WF_BANDS_HZ: [f64; 24] = [
    0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5,
    3.15, 4.0,
];
const TABLE_3_WF: [&str; 24] = [
    "24.2", "37.7", "59.7", "97.1", "157", "267", "461", "695", "895", "1006", "992", "854", "619", "384", "224", "116", "53.0", "23.5",
    "9.98", "3.77", "1.55", "0.64", "0.25", "0.097",
];

/// Worst relative deviation of |W| from a printed column; each value may deviate by half a
/// unit of its last printed digit plus 0.1 % (the standard's own rounding of intermediate
/// values). `exceptions` are the band frequencies not checked.
fn check_table(w: Weighting, bands: &[f64], printed: &[&str], exceptions: &[f64]) -> f64 {
    let mut worst = 0.0f64;
    for (&f, text) in bands.iter().zip(printed) {
        if exceptions.contains(&f) {
            continue;
        }
        let table = text.parse::<f64>().unwrap() / 1000.0;
        let decimals = text.split('.').nth(1).map_or(0, |d| d.len()) as i32;
        let allowed = 0.5 * 10f64.powi(-decimals) / 1000.0 + 1e-3 * table;
        let m = w.response(f).norm();
        assert!((m - table).abs() <= allowed, "{} at {f} Hz: |W| = {:.5} vs printed {text}/1000", w.name(), m);
        worst = worst.max((m / table - 1.0).abs());
    }
    worst
}

#[test]
fn weightings_match_iso2631_1_tables_3_and_4() {
    for (w, bands, printed, exceptions) in [
        (Weighting::Wk, &BANDS_HZ[..], &TABLE_3_WK[..], &[][..]),
        (Weighting::Wd, &BANDS_HZ[..], &TABLE_3_WD[..], &[10.0][..]),
        (Weighting::Wf, &WF_BANDS_HZ[..], &TABLE_3_WF[..], &[][..]),
        (Weighting::Wc, &BANDS_HZ[..], &TABLE_4_WC[..], &[][..]),
        (Weighting::We, &BANDS_HZ[..], &TABLE_4_WE[..], &[][..]),
        (Weighting::Wj, &BANDS_HZ[..], &TABLE_4_WJ[..], &[][..]),
    ] {
        let worst = check_table(w, bands, printed, exceptions);
        println!("{} vs ISO 2631-1 table: worst relative deviation {:.2e} over {} bands", w.name(), worst, printed.len() - exceptions.len());
    }
    // the Wd exception: the filter sits on the table's own trend, not on the printed 212
    let wd10 = Weighting::Wd.response(10.0).norm();
    assert!((wd10 - 0.2017).abs() < 5e-4, "Wd at 10 Hz {wd10}");
    let geometric_neighbours = (0.253f64 * 0.161).sqrt();
    assert!((wd10 / geometric_neighbours - 1.0).abs() < 0.01, "Wd(10 Hz) {wd10} vs √(W(8)·W(12.5)) {geometric_neighbours}");
}

/// ISO 8041-1 Table 2: each weighting's value at its reference frequency 100 rad/s
/// (15.915 Hz), to four significant figures (as reproduced in a vibration instrument maker's
/// documentation). For Wb this is what the overall gain K = 1.024 of its Table 3 is for:
/// without K, |Wb| would be 0.7935 (2.3 % low).
#[test]
fn weightings_at_the_iso8041_reference_frequency() {
    let f = 100.0 / (2.0 * PI);
    for (w, printed) in [(Weighting::Wb, 0.8126f64), (Weighting::Wc, 0.5145), (Weighting::Wd, 0.1261), (Weighting::We, 0.06287), (Weighting::Wj, 1.019)] {
        let m = w.response(f).norm();
        let half_unit = 0.5 * 10f64.powf(printed.log10().floor() - 3.0);
        println!("{} at 100 rad/s: {m:.5} vs ISO 8041-1 {printed}", w.name());
        assert!((m - printed).abs() <= half_unit + 1e-9, "{}: {m} vs {printed}", w.name());
    }
    let unscaled_wb = Weighting::Wb.response(f).norm() / Weighting::Wb.parameters().gain;
    assert!((unscaled_wb - 0.8126).abs() > 0.015, "Wb without K would not match: {unscaled_wb}");
}
