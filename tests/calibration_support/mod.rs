//! The calibration loop run on a synthetic dataset (shared by the loop tests).

use seated_human::calibration::{self, data, synth};

/// Write a `synth` dataset (3 levels 0.3–2 m/s² and a sweep, 32 s at 128 Hz, 3 % noise) with
/// `injected`, calibrate it with the default options and print the outcome.
pub fn run(name: &str, seed: u64, injected: synth::Injected) -> calibration::Summary {
    let dir = std::env::temp_dir().join(format!("seated-human-calib-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut cfg = synth::SynthConfig::random(seed, injected);
    cfg.duration_s = 32.0;
    cfg.levels = vec![0.3, 0.8, 2.0];
    synth::write_dataset(&cfg, &dir).unwrap();
    let ds = data::load(&dir, None).unwrap();
    let t = std::time::Instant::now();
    let out = calibration::calibrate(&ds, &calibration::Options::default(), &mut |_, _, _| {}).unwrap();
    let s = out.summary;
    eprintln!(
        "{name}: class {} before {:.4} after {:.4} noise {:.4} ({:.1} s; candidates {}) — {}",
        s.effect_class, s.error_before, s.error_after, s.noise_error, t.elapsed().as_secs_f64(), s.candidates.iter().map(|c| format!("{} {:.4} ΔBIC {:.1} {:.1} s{}", c.name, c.error, c.delta_bic_vs_previous, c.runtime_s, c.rejected.as_ref().map(|r| format!(" (rejected: {r})")).unwrap_or_default())).collect::<Vec<_>>().join(", "), s.reason
    );
    for e in &s.effects {
        eprintln!("  {} {:?}: {}", e.class, e.channel, e.intervals.iter().map(|i| format!("{} {:.4} [{}, {}]{}{}", i.name, i.value, i.lower.map_or("-".into(), |v| format!("{v:.4}")), i.upper.map_or("-".into(), |v| format!("{v:.4}")), if i.at_bound { " at bound" } else { "" }, if i.held { " held" } else { "" })).collect::<Vec<_>>().join("; "));
    }
    let _ = std::fs::remove_dir_all(&dir);
    s
}

