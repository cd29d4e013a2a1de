//! `calibrate` and `synth` subcommands, and `--parameters FILE` loading.

use super::CliError;
use crate::calibration::{self, data, model::{Applied, Effect, SensorChannel}, synth};
use crate::models::seated_human::SeatedHumanParameters;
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
    /// Effects of the library to try (all by default), comma separated; each is tried on
    /// every channel it can sit in.
    #[arg(long, value_delimiter = ',', value_name = "EFFECT")]
    pub effects: Vec<Effect>,
    /// Channels of the measurement chain to try its effects on (both by default).
    #[arg(long, value_delimiter = ',', value_name = "CHANNEL")]
    pub channels: Vec<SensorChannel>,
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
    /// Injected library effect; repeat for several at once (`--effect A --effect B`).
    #[arg(long = "effect", value_name = "EFFECT")]
    pub effects: Vec<Effect>,
    /// Parameter values of each `--effect`, comma separated, one `--effect-values` per
    /// `--effect` in the same order (units of docs/calibration.md).
    #[arg(long = "effect-values", value_name = "V1,V2,…")]
    pub effect_values: Vec<String>,
    /// Channel of each delay, low-pass or gain among the `--effect`, in their order (force
    /// by default; a fixture mass is always on the force channel).
    #[arg(long = "channel", value_name = "CHANNEL")]
    pub channels: Vec<SensorChannel>,
    /// An unmodelled resonance/anti-resonance pair in the force path instead (outside the
    /// library): frequency_hz,zeta_zero,zeta_pole.
    #[arg(long, value_delimiter = ',', num_args = 3, value_name = "HZ,ZETA_ZERO,ZETA_POLE")]
    pub notch: Vec<f64>,
    /// Seat rms levels [m/s²], comma separated.
    #[arg(long, value_delimiter = ',', default_values_t = vec![0.25, 0.5, 1.0, 2.0])]
    pub levels: Vec<f64>,
    /// Sensor noise as a fraction of each channel's rms.
    #[arg(long, default_value_t = 0.03)]
    pub noise: f64,
    /// Duration of each record [s].
    #[arg(long, default_value_t = 64.0, value_name = "S")]
    pub duration: f64,
    /// Sampling rate of the records [Hz].
    #[arg(long, default_value_t = 128.0, value_name = "HZ")]
    pub sample_rate: f64,
    /// No sine-sweep record (only one random record per level).
    #[arg(long)]
    pub no_sweep: bool,
}

/// `--effect`, `--effects`: the library's names, each with a line of help (the
/// calibration library knows no command line).
impl clap::ValueEnum for Effect {
    fn value_variants<'a>() -> &'a [Self] {
        const CHOICES: [Effect; 1 + Effect::LIBRARY.len()] = {
            let mut all = [Effect::None; 1 + Effect::LIBRARY.len()];
            let mut i = 0;
            while i < Effect::LIBRARY.len() {
                all[i + 1] = Effect::LIBRARY[i];
                i += 1;
            }
            all
        };
        &CHOICES
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        let help = match self {
            Effect::None => "base model only",
            Effect::TissueViscoelasticity => "dashpots in parallel with the lumbar discs",
            Effect::AmplitudeNonlinearity => "amplitude-dependent pelvis–seat tissue (softening or hardening; time domain)",
            Effect::SeatContactCompliance => "a seat cushion (spring ∥ damper, top plate mass) under the pelvis",
            Effect::SupportContact => "backrest or hand contact: a spring from torso to the seat frame",
            Effect::MeasurementMass => "uncancelled fixture mass above the force plate",
            Effect::MeasurementDelay => "delay of one channel of the measurement chain",
            Effect::SensorFilter => "2nd-order Butterworth low-pass in one channel of the measurement chain",
            Effect::MeasurementGain => "sensitivity error of one channel (gain 0.8–1.25)",
        };
        Some(clap::builder::PossibleValue::new(self.name()).help(help))
    }
}

/// `--channel`, `--channels`: the sensor of the measurement chain an effect sits in.
impl clap::ValueEnum for SensorChannel {
    fn value_variants<'a>() -> &'a [Self] {
        &SensorChannel::ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        let help = match self {
            SensorChannel::Force => "the load cells (seat_Fz, feet_Fz)",
            SensorChannel::Acceleration => "the seat accelerometer (seat_az)",
        };
        Some(clap::builder::PossibleValue::new(self.name()).help(help))
    }
}

fn err(s: impl Into<String>) -> CliError {
    CliError::Usage(s.into())
}

/// Parameters from a `calibrated.json` (its `parameters`) or a bare parameter JSON.
pub fn load_parameters(path: &Path) -> Result<SeatedHumanParameters, CliError> {
    SeatedHumanParameters::from_file(path).map_err(CliError::Parameters)
}

/// Write a folder's files so that none is ever left half written: `write` fills a fresh
/// temporary folder beside `out`; then the folder is renamed to `out` (when `out` does not
/// exist) or its files are moved into `out` one by one (each rename replaces a whole file).
/// On an error the temporary folder is removed and `out` is untouched.
pub fn write_folder_whole(out: &Path, write: impl FnOnce(&Path) -> Result<(), CliError>) -> Result<(), CliError> {
    let name = out.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| "out".into());
    let parent = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(|e| CliError::file(parent, e))?;
    let tmp = parent.join(format!(".{name}.partial-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir(&tmp).map_err(|e| CliError::file(&tmp, e))?;
    let moved = write(&tmp).and_then(|()| {
        if !out.exists() {
            return std::fs::rename(&tmp, out).map_err(|e| CliError::file(out, e));
        }
        for entry in std::fs::read_dir(&tmp).map_err(|e| CliError::file(&tmp, e))? {
            let entry = entry.map_err(|e| CliError::file(&tmp, e))?;
            let target = out.join(entry.file_name());
            std::fs::rename(entry.path(), &target).map_err(|e| CliError::file(&target, e))?;
        }
        Ok(())
    });
    let _ = std::fs::remove_dir_all(&tmp);
    moved
}

pub fn run_calibrate(a: &CalibrateArgs, subject: &SeatedHumanParameters, out: &mut dyn Write) -> Result<(), CliError> {
    let s = data::Subject {
        mass_kg: subject.body_mass_kg,
        height_m: subject.body_height_m,
        posture: subject.posture.name().into(),
        feet_on_seat: subject.feet_on_seat,
    };
    let ds = data::load(&a.data, Some(s))?;
    let mut o = calibration::Options { f_min_hz: a.fmin, f_max_hz: a.fmax, min_coherence: a.min_coherence, ..Default::default() };
    o.effects.retain(|e| (a.effects.is_empty() || a.effects.contains(&e.effect)) && (a.channels.is_empty() || e.channel.map_or(true, |c| a.channels.contains(&c))));
    let bar = if a.quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(1) };
    bar.set_style(indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}").unwrap());
    let outcome = calibration::calibrate(&ds, &o, &mut |i, n, m| {
        bar.set_length(n as u64);
        bar.set_position(i as u64);
        bar.set_message(m.to_string());
    })?;
    bar.finish_and_clear();
    write_folder_whole(&a.out, |dir| {
        let w = |name: &str, text: String| std::fs::write(dir.join(name), text).map_err(|e| CliError::file(dir.join(name), e));
        w("summary.json", serde_json::to_string_pretty(&outcome.summary).unwrap())?;
        w("calibrated.json", serde_json::to_string_pretty(&outcome.calibrated).unwrap())?;
        super::ssv::write_calibrated_ssv(dir, &outcome.calibrated)?;
        w("report.html", super::calibration_report::html(&outcome))
    })?;
    if let Some(path) = &a.plot_svg {
        let svg = super::calibration_report::overview_svg(&outcome, 0).ok_or_else(|| CliError::failed("no data to plot"))?;
        std::fs::write(path, svg).map_err(|e| CliError::file(path, e))?;
    }
    let s = &outcome.summary;
    writeln!(
        out,
        "effect_class {} (confidence {:.3}); drive timing {}; error default {:.4}, before {:.4}, after {:.4}, noise {:.4}; {:.1} s\n{}: {}",
        s.effect_class, s.confidence, s.drive_timing.name(), s.error_default, s.error_before, s.error_after, s.noise_error, s.runtime_s, s.decision, s.reason
    )
    .map_err(CliError::Io)
}

/// The injected effects of `synth`'s options: each `--effect` with its `--effect-values`
/// and, for a chain effect, the next `--channel`.
fn injected_effects(a: &SynthArgs) -> Result<synth::Injected, CliError> {
    if !a.notch.is_empty() {
        if !a.effects.is_empty() {
            return Err(err("--notch cannot be combined with --effect"));
        }
        return Ok(synth::Injected::Notch { frequency_hz: a.notch[0], zeta_zero: a.notch[1], zeta_pole: a.notch[2] });
    }
    let effects: Vec<Effect> = a.effects.iter().copied().filter(|e| *e != Effect::None).collect();
    if a.effect_values.len() != effects.len() {
        return Err(err(format!("{} --effect given with {} --effect-values: give one --effect-values per --effect, in the same order", effects.len(), a.effect_values.len())));
    }
    let mut channels = a.channels.iter();
    let mut list = Vec::new();
    for (e, text) in effects.iter().zip(&a.effect_values) {
        // A --channel belongs to each effect that can sit in either sensor, in their order.
        let channel = match e.channels() {
            [] => None,
            [only] => Some(*only),
            _ => Some(channels.next().copied().unwrap_or(SensorChannel::Force)),
        };
        let applied = Applied::new(*e, channel);
        let specs = applied.params();
        let values: Vec<f64> = text.split(',').map(|v| v.trim().parse::<f64>().map_err(|_| err(format!("--effect-values of {}: '{v}' is not a number", e.name())))).collect::<Result<_, _>>()?;
        if values.len() != specs.len() || values.iter().zip(&specs).any(|(v, s)| !(s.lower..=s.upper).contains(v)) {
            return Err(err(format!("{} takes {} value(s): {}", e.name(), specs.len(), specs.iter().map(|s| format!("{} [{}] in {}–{}", s.name, s.unit, s.lower, s.upper)).collect::<Vec<_>>().join(", "))));
        }
        list.push((applied, values));
    }
    if channels.next().is_some() {
        return Err(err("more --channel than delays, low-passes and gains among the --effect (a fixture mass is always on the force channel)"));
    }
    Ok(if list.is_empty() { synth::Injected::None } else { synth::Injected::Several(list) })
}

pub fn run_synth(a: &SynthArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let injected = injected_effects(a)?;
    let mut cfg = synth::SynthConfig::random(a.seed, injected);
    cfg.levels = a.levels.clone();
    cfg.noise_fraction = a.noise;
    cfg.duration_s = a.duration;
    cfg.sweep = !a.no_sweep;
    if !(a.sample_rate >= 64.0 && a.sample_rate.is_finite()) || !(a.duration >= 8.0 && a.duration.is_finite()) || a.levels.iter().any(|l| !(*l > 0.0 && l.is_finite())) {
        return Err(err("--sample-rate must be ≥ 64 Hz, --duration ≥ 8 s and every level positive"));
    }
    cfg.sample_rate_hz = a.sample_rate;
    let mut files = Vec::new();
    write_folder_whole(&a.out, |dir| {
        files = synth::write_dataset(&cfg, dir)?;
        Ok(())
    })?;
    writeln!(out, "{} records written to {} (subject {:.1} kg, {:.3} m)", files.len(), a.out.display(), cfg.mass_kg, cfg.height_m).map_err(CliError::Io)
}
