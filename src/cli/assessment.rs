//! `seated-human sweep`: the seat-stiffness × damping × road class × speed × subject sweep
//! of the occupant in the SeatVehicle ([`crate::studies::sweep`]), as a
//! command-line subcommand; and `seated-human assess`, the ISO 2631 evaluation of signals
//! from a CSV file as JSON.

use crate::assessment::iso2631_5::Sex;
use crate::assessment::Weighting;
use crate::cli::options::RoadClass;
use super::sweep_plot::plot_svg;
use crate::studies::sweep::{grid, run, to_csv, Settings};
use crate::models::seat_vehicle::SeatVehicleParameters;
use crate::models::seated_human::Posture;
use super::{usage, CliError};
use std::io::Write;
use std::path::PathBuf;

#[derive(Debug, Clone, clap::Args)]
pub struct SweepArgs {
    /// Seat stiffnesses [N/m], comma separated (default: Gągorowski, 7000 … 24000 by 1000).
    #[arg(long, value_delimiter = ',')]
    pub k: Option<Vec<f64>>,
    /// Seat damping [N·s/m].
    #[arg(long, value_delimiter = ',', default_value = "980")]
    pub c: Vec<f64>,
    /// ISO 8608 road classes (smooth, A … E, or 0 … 5), comma separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "C")]
    pub road_class: Vec<RoadClass>,
    /// Speeds [m/s].
    #[arg(long, value_delimiter = ',', default_value = "15")]
    pub speed: Vec<f64>,
    /// Simulated road time per point [s].
    #[arg(long, default_value_t = 30.0)]
    pub duration: f64,
    /// Communication step [s].
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write the tidy table here (default: stdout).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the weighted-r.m.s.-vs-k plot here (SVG: the name must end in .svg).
    #[arg(long, value_name = "FILE.svg", value_parser = crate::cli::options::svg_path)]
    pub plot: Option<PathBuf>,
}

/// The subjects of a sweep: the global --mass, --height and --posture as lists.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSubjects {
    pub mass_kg: Vec<f64>,
    pub height_m: Vec<f64>,
    pub postures: Vec<Posture>,
}

pub fn sweep(args: &SweepArgs, subjects: &SweepSubjects, stdout: &mut dyn Write) -> Result<(), CliError> {
    let k = args.k.clone().unwrap_or_else(|| (7..=24).map(|i| 1000.0 * i as f64).collect());
    let classes: Vec<i32> = args.road_class.iter().map(|c| c.number()).collect();
    let points = grid(&k, &args.c, &classes, &args.speed, &subjects.mass_kg, &subjects.height_m, &subjects.postures);
    let mut settings = Settings { step_s: args.step, duration_s: args.duration, ..Settings::default() };
    if let Some(t) = args.threads {
        settings.threads = t;
    }
    let rows = run(&points, &SeatVehicleParameters::default(), &settings, &|done, total| eprintln!("sweep: {done}/{total} points")).map_err(CliError::failed)?;
    let csv = to_csv(&rows);
    match &args.csv {
        Some(path) => std::fs::write(path, csv).map_err(|e| CliError::file(path, e))?,
        None => stdout.write_all(csv.as_bytes()).map_err(CliError::Io)?,
    }
    if let Some(path) = &args.plot {
        plot_svg(&rows, path)?;
    }
    Ok(())
}

/// `seated-human assess`: ISO 2631-1 / ISO 2631-5 evaluation of signals from a CSV file,
/// printed as JSON (the interface the Python cross-check in `fmu-tests/` reads).
#[derive(Debug, Clone, clap::Args)]
pub struct AssessArgs {
    /// CSV with a header `time,<name>,…` and one row per sample; time evenly spaced [s],
    /// signals in m/s².
    #[arg(long, value_name = "IN.csv")]
    pub input: PathBuf,
    /// ISO 2631 frequency weightings to apply to every signal column, comma separated.
    #[arg(long, value_enum, ignore_case = true, value_delimiter = ',', default_value = "Wk,Wd,Wf,Wc,We,Wj,Wb")]
    pub weighting: Vec<Weighting>,
    /// Leave the first S seconds out of every evaluation (the time-domain filters start from
    /// rest; their start-up transient is not part of the signal).
    #[arg(long, default_value_t = 0.0, value_name = "S")]
    pub settle: f64,
    /// Also write the weighted signals, their 1 s running r.m.s. and the ISO 2631-5 response
    /// (after the settling time) into the JSON.
    #[arg(long)]
    pub series: bool,
    /// Fore-aft seat acceleration column of the vector sum (Wd, kx = 1.4) and the EU
    /// 2002/44/EC daily exposure.
    #[arg(long, value_name = "COLUMN")]
    pub x: Option<String>,
    /// Lateral seat acceleration column of the vector sum (Wd, ky = 1.4).
    #[arg(long, value_name = "COLUMN")]
    pub y: Option<String>,
    /// Vertical seat acceleration column of the vector sum (Wk, kz = 1); also the default
    /// of --spine.
    #[arg(long, value_name = "COLUMN")]
    pub z: Option<String>,
    /// Daily exposure duration [h] (A(8), daily VDV, ISO 2631-5 daily dose).
    #[arg(long, default_value_t = 8.0, value_name = "H")]
    pub exposure_hours: f64,
    /// Vertical seat acceleration column for the ISO 2631-5 dose and risk (default: --z).
    #[arg(long, value_name = "COLUMN")]
    pub spine: Option<String>,
    /// A model's L5/S1 compression force column [N] for the same dose from the force
    /// (`iso2631_5::dose_from_force`); needs --l5s1-static.
    #[arg(long, value_name = "COLUMN", requires = "l5s1_static")]
    pub l5s1: Option<String>,
    /// Static L5/S1 compression [N] (the force at rest, standing for 1 g).
    #[arg(long, value_name = "N")]
    pub l5s1_static: Option<f64>,
    /// ISO 2631-5 population.
    #[arg(long, value_enum, ignore_case = true, default_value = "male")]
    pub sex: Sex,
    /// ISO 2631-5 Annex C: age at the start of the exposure [years].
    #[arg(long, default_value_t = 20.0)]
    pub start_age: f64,
    /// ISO 2631-5 Annex C: years of exposure.
    #[arg(long, default_value_t = 40)]
    pub years: u32,
    /// ISO 2631-5 Annex C: exposure days per year.
    #[arg(long, default_value_t = 240.0)]
    pub days_per_year: f64,
}

/// Evenly sampled signals of a CSV file.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalTable {
    pub sample_rate_hz: f64,
    pub columns: Vec<(String, Vec<f64>)>,
}

/// Parse `time,<name>,…` CSV text (read by [`crate::tabular`]: BOM, quoting, `,`/`;`/tab);
/// the time step must be constant within 10⁻⁶ relative.
pub fn parse_signal_table(source: &str, text: &str) -> Result<SignalTable, CliError> {
    use crate::tabular::{self, TabularError};
    let table = tabular::read(source, text, tabular::Options::default()).map_err(|e| match e {
        TabularError::Empty { .. } => CliError::Input(format!("{source}: empty file")),
        TabularError::Ragged { line, fields, expected, .. } => CliError::Input(format!("{source}:{line}: {fields} fields, header has {expected}")),
        other => CliError::Input(other.to_string()),
    })?;
    let names = table.header.clone();
    let time_index = names.iter().position(|n| n == "time").ok_or_else(|| CliError::Input(format!("{source}:{}: no 'time' column", table.header_line)))?;
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for (row, r) in table.rows.iter().enumerate() {
        for (column, field) in r.fields.iter().enumerate() {
            let v = table.number(row, column).map_err(|_| CliError::Input(format!("{source}:{}: column {}: not a number: '{field}'", r.line, column + 1)))?;
            if !v.is_finite() {
                return Err(CliError::Input(format!("{source}:{}: column {}: not finite", r.line, column + 1)));
            }
            values[column].push(v);
        }
    }
    let time = &values[time_index];
    if time.len() < 2 {
        return Err(CliError::Input(format!("{source}: fewer than two samples")));
    }
    let dt = (time[time.len() - 1] - time[0]) / (time.len() - 1) as f64;
    if !(dt > 0.0) || time.windows(2).any(|w| ((w[1] - w[0]) / dt - 1.0).abs() > 1e-6) {
        return Err(CliError::Input(format!("{source}: time must increase in constant steps")));
    }
    let columns = names.into_iter().zip(values).enumerate().filter(|(i, _)| *i != time_index).map(|(_, c)| c).collect();
    Ok(SignalTable { sample_rate_hz: 1.0 / dt, columns })
}

fn summary_json(s: &crate::assessment::metrics::Summary) -> serde_json::Value {
    serde_json::json!({ "rms": s.rms, "mtvv": s.mtvv, "vdv": s.vdv, "crest_factor": s.crest_factor, "peak": s.peak })
}

/// The evaluation of `table` as JSON (see [`AssessArgs`]).
pub fn assessment_json(args: &AssessArgs, table: &SignalTable) -> Result<serde_json::Value, CliError> {
    let fs = table.sample_rate_hz;
    let samples = table.columns.first().map_or(0, |c| c.1.len());
    let skip = (args.settle * fs).round() as usize;
    if skip >= samples {
        return Err(usage(format!("--settle {} s leaves no samples of {}", args.settle, samples)));
    }
    let run = Evaluation { args, table, fs, skip, measured_s: (samples - skip) as f64 / fs, exposure_s: args.exposure_hours * 3600.0 };
    let (bands, moduli) = weighting_moduli_json(&args.weighting, fs);
    let mut out = serde_json::json!({
        "source": args.input.display().to_string(),
        "sample_rate_hz": fs,
        "samples": samples,
        "settle_s": skip as f64 / fs,
        "measured_s": run.measured_s,
        "signals": run.signals_json(),
        "band_frequencies_hz": bands,
        "weighting_moduli": moduli,
    });
    if args.x.is_some() || args.y.is_some() || args.z.is_some() {
        out["vector_sum"] = run.vector_sum_json()?;
    }
    if let (Some(name), Some(static_force)) = (&args.l5s1, args.l5s1_static) {
        out["iso2631_5_l5s1"] = run.l5s1_dose_json(name, static_force)?;
    }
    if let Some(name) = args.spine.as_ref().or(args.z.as_ref()) {
        out["iso2631_5"] = run.spine_dose_json(name)?;
    }
    Ok(out)
}

/// One table after the settling time, shared by the parts of [`assessment_json`].
struct Evaluation<'a> {
    args: &'a AssessArgs,
    table: &'a SignalTable,
    fs: f64,
    /// Samples dropped at the start (`--settle`).
    skip: usize,
    measured_s: f64,
    exposure_s: f64,
}

impl Evaluation<'_> {
    fn column(&self, name: &str) -> Result<&[f64], CliError> {
        self.table.columns.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_slice()).ok_or_else(|| CliError::Input(format!("no column '{name}' in {}", self.args.input.display())))
    }

    /// The weighted signal after settling, and its metrics.
    fn evaluate(&self, w: Weighting, x: &[f64]) -> (crate::assessment::metrics::Summary, Vec<f64>) {
        let weighted = crate::assessment::weight(w, x, self.fs);
        let tail = weighted[self.skip..].to_vec();
        (crate::assessment::metrics::summary(&tail, self.fs), tail)
    }

    /// Every column under every weighting.
    fn signals_json(&self) -> serde_json::Map<String, serde_json::Value> {
        let mut signals = serde_json::Map::new();
        for (name, x) in &self.table.columns {
            let mut per_weighting = serde_json::Map::new();
            for &w in &self.args.weighting {
                let (s, tail) = self.evaluate(w, x);
                let mut entry = summary_json(&s);
                if self.args.series {
                    entry["weighted"] = serde_json::json!(tail);
                    entry["running_rms"] = serde_json::json!(crate::assessment::metrics::running_rms(&tail, self.fs, 1.0));
                }
                per_weighting.insert(w.name().to_string(), entry);
            }
            signals.insert(name.clone(), serde_json::Value::Object(per_weighting));
        }
        signals
    }

    /// ISO 2631-1 vector sum and daily exposure of the x, y, z columns.
    fn vector_sum_json(&self) -> Result<serde_json::Value, CliError> {
        use crate::assessment::metrics;
        let args = self.args;
        let axes = [(&args.x, Weighting::Wd), (&args.y, Weighting::Wd), (&args.z, Weighting::Wk)];
        let mut rms = [0.0; 3];
        let mut vdv = [0.0; 3];
        for (i, (name, w)) in axes.iter().enumerate() {
            if let Some(name) = name {
                let (s, _) = self.evaluate(*w, self.column(name)?);
                rms[i] = s.rms;
                vdv[i] = s.vdv;
            }
        }
        let daily = metrics::daily_exposure(rms, vdv, self.measured_s, self.exposure_s);
        Ok(serde_json::json!({
            "weightings": ["Wd", "Wd", "Wk"],
            "k": metrics::K_HEALTH,
            "rms": rms,
            "vdv": vdv,
            "a_v": metrics::vector_sum(rms, metrics::K_HEALTH),
            "a8": daily.a8,
            "daily_vdv": daily.vdv,
            "a8_level": format!("{:?}", daily.a8_level),
            "vdv_level": format!("{:?}", daily.vdv_level),
        }))
    }

    /// ISO 2631-5 daily dose and risk of a dose `dz` measured over the run.
    fn daily_risk(&self, dz: f64) -> (f64, crate::assessment::iso2631_5::Risk) {
        use crate::assessment::iso2631_5::{self, Population};
        let args = self.args;
        let dzd = iso2631_5::daily_dose(dz, self.measured_s, self.exposure_s);
        (dzd, iso2631_5::risk(dzd, Population::of(args.sex), args.days_per_year, args.start_age, args.years))
    }

    /// ISO 2631-5 dose from a column of L5/S1 compression force.
    fn l5s1_dose_json(&self, name: &str, static_force: f64) -> Result<serde_json::Value, CliError> {
        let force = &self.column(name)?[self.skip..];
        let dz = crate::assessment::iso2631_5::dose_from_force(force, static_force);
        let (dzd, risk) = self.daily_risk(dz);
        Ok(serde_json::json!({
            "column": name, "static_force": static_force, "dz": dz, "dzd": dzd, "s_d": risk.s_d, "r": risk.r, "p": risk.p,
        }))
    }

    /// ISO 2631-5 dose from the seat's vertical acceleration through the lumbar response.
    fn spine_dose_json(&self, name: &str) -> Result<serde_json::Value, CliError> {
        use crate::assessment::iso2631_5;
        let response = iso2631_5::lumbar_response(self.column(name)?, self.fs)[self.skip..].to_vec();
        let peaks = iso2631_5::positive_peaks(&response);
        let dz = iso2631_5::dose_from_peaks(&peaks);
        let (dzd, risk) = self.daily_risk(dz);
        let mut entry = serde_json::json!({
            "column": name,
            "peaks": peaks.len(),
            "dz": dz,
            "dzd": dzd,
            "s_d": risk.s_d,
            "r": risk.r,
            "p": risk.p,
        });
        if self.args.series {
            entry["response"] = serde_json::json!(response);
        }
        Ok(entry)
    }
}

/// The weighting moduli at the 1/3-octave bands 10^(n/10) Hz, n = -20 … 20: the band
/// frequencies and, per weighting, the analogue and digital moduli.
fn weighting_moduli_json(weightings: &[Weighting], fs: f64) -> (Vec<f64>, serde_json::Map<String, serde_json::Value>) {
    let bands: Vec<f64> = (-20..=20).map(|n| 10f64.powf(n as f64 / 10.0)).collect();
    let mut moduli = serde_json::Map::new();
    for &w in weightings {
        let filter = w.filter(fs);
        let digital: Vec<Option<f64>> = bands.iter().map(|&f| (f < 0.5 * fs).then(|| filter.response(f, fs).norm())).collect();
        moduli.insert(
            w.name().to_string(),
            serde_json::json!({
                "analogue": bands.iter().map(|&f| w.response(f).norm()).collect::<Vec<_>>(),
                "digital": digital,
                "omitted_low_pass": filter.omitted_low_pass,
            }),
        );
    }
    (bands, moduli)
}

pub fn assess(args: &AssessArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let text = std::fs::read_to_string(&args.input).map_err(|e| CliError::file(&args.input, e))?;
    let table = parse_signal_table(&args.input.display().to_string(), &text)?;
    let json = assessment_json(args, &table)?;
    writeln!(stdout, "{}", serde_json::to_string(&json).map_err(CliError::failed)?).map_err(CliError::Io)
}
