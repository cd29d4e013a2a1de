//! `calibrate` and `synth` subcommands, and `--parameters FILE` loading.

use super::CliError;
use crate::calibration::{self, data, model::Effect, synth};
use crate::model::seated_human::SeatedHumanParameters;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct CalibrateArgs {
    /// Dataset folder with dataset.json, or a single time-series/FRF CSV (subject from
    /// --mass, --height, --posture).
    pub data: PathBuf,
    /// Output folder for summary.json, report.html, calibrated.json and calibrated.ssv (SSP
    /// parameter values).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Lowest frequency of the fit [Hz].
    #[arg(long, default_value_t = 0.5, value_name = "HZ")]
    pub fmin: f64,
    /// Highest frequency of the fit [Hz].
    #[arg(long, default_value_t = 20.0, value_name = "HZ")]
    pub fmax: f64,
    /// Reject frequency bins with coherence γ² below this.
    #[arg(long, default_value_t = 0.8)]
    pub min_coherence: f64,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Also write an SVG figure (modulus and phase of the first record's first channel:
    /// measured, default, base fit, selected model) to this file.
    #[arg(long, value_name = "FILE.svg", value_parser = super::options::svg_path)]
    pub plot_svg: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct SynthArgs {
    /// Output dataset folder.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Seed of the random subject, levels and noise (same seed, same dataset).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Injected effect: none, notch or a library class (tissue_viscoelasticity, …).
    #[arg(long, default_value = "none")]
    pub effect: String,
    /// Effect parameter values, comma separated (units of docs/calibration.md); for notch:
    /// frequency_hz,zeta_zero,zeta_pole.
    #[arg(long, value_delimiter = ',')]
    pub effect_values: Vec<f64>,
    /// Seat rms levels [m/s²], comma separated.
    #[arg(long, value_delimiter = ',', default_values_t = vec![0.25, 0.5, 1.0, 2.0])]
    pub levels: Vec<f64>,
    /// Sensor noise as a fraction of each channel's rms.
    #[arg(long, default_value_t = 0.03)]
    pub noise: f64,
    /// Duration of each record [s].
    #[arg(long, default_value_t = 64.0, value_name = "S")]
    pub duration: f64,
}

fn err(s: impl Into<String>) -> CliError {
    CliError(s.into())
}

/// Parameters from a `calibrated.json` (its `parameters`) or a bare parameter JSON.
pub fn load_parameters(path: &Path) -> Result<SeatedHumanParameters, CliError> {
    SeatedHumanParameters::from_file(path).map_err(|e| err(e.to_string()))
}

pub fn run_calibrate(a: &CalibrateArgs, subject: &SeatedHumanParameters, out: &mut dyn Write) -> Result<(), CliError> {
    let s = data::Subject {
        mass_kg: subject.body_mass_kg,
        height_m: subject.body_height_m,
        posture: subject.posture.name().into(),
        feet_on_seat: subject.feet_on_seat,
    };
    let ds = data::load(&a.data, Some(s)).map_err(err)?;
    let o = calibration::Options { f_min_hz: a.fmin, f_max_hz: a.fmax, min_coherence: a.min_coherence, ..Default::default() };
    let bar = if a.quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(1) };
    bar.set_style(indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}").unwrap());
    let outcome = calibration::calibrate(&ds, &o, &mut |i, n, m| {
        bar.set_length(n as u64);
        bar.set_position(i as u64);
        bar.set_message(m.to_string());
    })
    .map_err(err)?;
    bar.finish_and_clear();
    std::fs::create_dir_all(&a.out).map_err(|e| err(format!("{}: {e}", a.out.display())))?;
    let w = |name: &str, text: String| std::fs::write(a.out.join(name), text).map_err(|e| err(format!("{}: {e}", a.out.join(name).display())));
    w("summary.json", serde_json::to_string_pretty(&outcome.summary).unwrap())?;
    w("calibrated.json", serde_json::to_string_pretty(&outcome.calibrated).unwrap())?;
    super::ssv::write_calibrated_ssv(&a.out, &outcome.calibrated)?;
    w("report.html", calibration::report::html(&outcome))?;
    if let Some(path) = &a.plot_svg {
        let svg = calibration::report::overview_svg(&outcome, 0).ok_or_else(|| err("no data to plot"))?;
        std::fs::write(path, svg).map_err(|e| err(format!("{}: {e}", path.display())))?;
    }
    let s = &outcome.summary;
    writeln!(
        out,
        "effect_class {} (confidence {:.3}); drive timing {}; error default {:.4}, before {:.4}, after {:.4}, noise {:.4}; {:.1} s\n{}",
        s.effect_class, s.confidence, s.drive_timing.name(), s.error_default, s.error_before, s.error_after, s.noise_error, s.runtime_s, s.decision
    )
    .map_err(|e| err(e.to_string()))
}

pub fn run_synth(a: &SynthArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let injected = match a.effect.as_str() {
        "none" => synth::Injected::None,
        "notch" => {
            let v = &a.effect_values;
            if v.len() != 3 {
                return Err(err("--effect notch needs --effect-values frequency_hz,zeta_zero,zeta_pole"));
            }
            synth::Injected::Notch { frequency_hz: v[0], zeta_zero: v[1], zeta_pole: v[2] }
        }
        name => {
            let e = Effect::from_name(name).ok_or_else(|| err(format!("unknown effect '{name}'")))?;
            let specs = e.params();
            if a.effect_values.len() != specs.len() {
                return Err(err(format!("{name} takes {} value(s): {}", specs.len(), specs.iter().map(|s| format!("{} [{}]", s.name, s.unit)).collect::<Vec<_>>().join(", "))));
            }
            synth::Injected::Library(e, a.effect_values.clone())
        }
    };
    let mut cfg = synth::SynthConfig::random(a.seed, injected);
    cfg.levels = a.levels.clone();
    cfg.noise_fraction = a.noise;
    cfg.duration_s = a.duration;
    let files = synth::write_dataset(&cfg, &a.out).map_err(err)?;
    writeln!(out, "{} records written to {} (subject {:.1} kg, {:.3} m)", files.len(), a.out.display(), cfg.mass_kg, cfg.height_m).map_err(|e| err(e.to_string()))
}
