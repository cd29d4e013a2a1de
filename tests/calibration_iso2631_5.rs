//! The calibration loop against the ISO 2631-5:2018 clause 5 transfer function from seat
//! acceleration to the lumbar spine response (docs/data/iso2631-5/, tabulated from the
//! standard's formula, shared reference file iso2631-5-2018-clause5-H.csv), compared with
//! the model's seat_az → L5S1_Fc transfer normalised to 1 at low frequency
//! (`calibration::model::QUASI_STATIC_HZ`).

use seated_human::assessment::iso2631_5;
use seated_human::calibration::{self, data, model};
use std::path::PathBuf;

fn dataset_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/data/iso2631-5")
}

/// Frequency of the largest modulus within [lo, hi] Hz on a grid, and that modulus.
fn peak(freqs: &[f64], h: &[nalgebra::Complex<f64>], lo: f64, hi: f64) -> (f64, f64) {
    let i = (0..h.len()).filter(|&i| freqs[i] >= lo && freqs[i] <= hi).max_by(|&a, &b| h[a].norm().total_cmp(&h[b].norm())).unwrap();
    (freqs[i], h[i].norm())
}

#[test]
fn reference_table_is_the_clause5_formula() {
    let ds = data::load(&dataset_dir(), None).unwrap();
    let t = &ds.records[0].table;
    let f = t.column("frequency_hz").unwrap();
    let m = t.column("spine_transfer_mod").unwrap();
    let ph = t.column("spine_transfer_phase_deg").unwrap();
    for i in 0..f.len() {
        let h = iso2631_5::response(f[i]);
        assert!((h.norm() - m[i]).abs() <= 6e-6, "{} Hz: table {} formula {}", f[i], m[i], h.norm());
        assert!((h.arg().to_degrees() - ph[i]).abs() <= 6e-4, "{} Hz: table {} formula {}", f[i], ph[i], h.arg().to_degrees());
    }
    // |H| printed in the issue text of the standard's function.
    for (fr, printed) in [(2.0, 1.056), (4.0, 1.417), (4.5, 1.565), (10.0, 0.822), (20.0, 0.705)] {
        assert!((iso2631_5::response(fr).norm() - printed).abs() < 1.5e-3, "{fr} Hz");
    }
}

#[test]
fn loop_against_the_iso_transfer_function() {
    let ds = data::load(&dataset_dir(), None).unwrap();
    let out = calibration::calibrate(&ds, &calibration::Options::default(), &mut |_, _, _| {}).unwrap();
    let s = &out.summary;
    let subject = model::subject_model(ds.subject.mass_kg, ds.subject.height_m, &ds.subject.posture, ds.subject.feet_on_seat).unwrap();
    let fine: Vec<f64> = (0..=390).map(|i| 0.5 + 0.05 * i as f64).collect();
    let grid = [model::Measured { name: String::new(), excitation_rms: None, time_series: None, frequencies_hz: fine.clone(), channels: vec![], estimator_bias: vec![] }];
    let spine = |effects: &[model::Applied], values: &[f64]| -> Vec<nalgebra::Complex<f64>> { model::predict(&subject, effects, values, &grid).unwrap()[0].iter().map(|p| p.spine_transfer).collect() };
    let start: Vec<f64> = model::base_params().iter().map(|p| p.start).collect();
    let iso: Vec<_> = fine.iter().map(|f| iso2631_5::response(*f)).collect();
    let default = spine(&[], &start);
    let base = spine(&[], &out.base.values);
    let selected = spine(&out.selected.effects, &out.selected.values);
    let at = |h: &[nalgebra::Complex<f64>], f: f64| h[((f - 0.5) / 0.05).round() as usize];
    for (name, h) in [("ISO", &iso), ("default", &default), ("base fit", &base), ("selected", &selected)] {
        let (f_all, m_all) = peak(&fine, h, 0.5, 20.0);
        let (f_v, m_v) = peak(&fine, h, 2.0, 10.0);
        let row: Vec<String> = [0.65, 2.0, 4.0, 4.5, 10.0, 20.0].iter().map(|&f| format!("{f} Hz {:.3}∠{:.0}°", at(h, f).norm(), at(h, f).arg().to_degrees())).collect();
        eprintln!("{name:>9}: peak 0.5–20 Hz {f_all:.2} Hz {m_all:.3}; peak 2–10 Hz {f_v:.2} Hz {m_v:.3}; {}", row.join(", "));
    }
    eprintln!(
        "errors: default {:.4}, before (base fit) {:.4}, after {:.4}; class {} {:?}; candidates {:?}\nbase parameters {:?}\n{}",
        s.error_default, s.error_before, s.error_after, s.effect_class, s.effect_parameters,
        s.candidates.iter().map(|c| format!("{} {:.4} ΔBIC {:.1} {:?}", c.name, c.error, c.delta_bic_vs_base, c.parameters)).collect::<Vec<_>>(),
        s.base_parameters, s.decision
    );
    let (f_iso, _) = peak(&fine, &iso, 0.5, 20.0);
    // The standard's peak: 4.7 Hz (the 31 rad/s pole with the 34 rad/s zero).
    assert!((4.5..5.0).contains(&f_iso), "{f_iso}");
    // The model's vertical resonance of the spine transfer sits at the standard's peak.
    let (f_default, _) = peak(&fine, &default, 2.0, 10.0);
    assert!((f_default - f_iso).abs() < 0.6, "default model {f_default} Hz, ISO {f_iso} Hz");
    // The fit must improve on the default model, and the selected model may not be worse.
    assert!(s.error_before < 0.8 * s.error_default, "default {} before {}", s.error_default, s.error_before);
    assert!(s.error_after <= s.error_before + 1e-12);
    assert!(s.effect_class != "none", "an error of {} is not at noise level", s.error_before);
}
