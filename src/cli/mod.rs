//! The `seated-human` command-line tool: modes, FRFs, time simulation and export of the
//! linear model, on the same core as the FMU.
//!
//! The commands work on a [`LinearModel`] (what the tool needs of an assembled model), so
//! they can be exercised on hand-built models; [`run`] takes the model builder as an
//! argument and the binary passes the real assembly.

pub mod assessment;
pub mod bake;
pub mod calibrate;
pub mod calibration_report;
pub mod csv_input;
pub mod driver_sweep;
pub mod options;
pub mod plot;
pub mod semi_supine;
pub mod ssv;
pub mod sweep_plot;

use crate::analysis::frf::{frequency_responses, log_grid, seated_body_frf_specs, FrequencyResponse};
use crate::models::seated_human::{LinearSubject, Posture, SeatedHuman, SeatedHumanParameters};
use crate::numerics::feedback::{Feedback, FeedbackSimulator};
use crate::numerics::state_space::StateSpace;
use clap::{Parser, Subcommand};
use nalgebra::{DMatrix, DVector};
use std::io::Write;
use std::path::{Path, PathBuf};

/// An error for the user: printed on stderr, exit code 2.
#[derive(Debug)]
pub enum CliError {
    /// Options that contradict each other, or a value the command cannot use.
    Usage(String),
    /// A file or folder that cannot be read or written.
    File { path: PathBuf, source: std::io::Error },
    /// A file whose content is refused (an archive, a JSON document).
    Content { path: PathBuf, message: String },
    /// Input data that cannot be used; the message names its source, line and column.
    Input(String),
    /// Standard output that cannot be written ("writing output: …").
    Output(std::io::Error),
    /// Any other read or write that fails, with the system's message alone.
    Io(std::io::Error),
    /// A plot that cannot be drawn into its file.
    Plot { path: PathBuf, message: String },
    /// The subject model cannot be assembled ("model: …").
    Model(crate::models::PhysicsError),
    /// A parameter file that is refused.
    Parameters(crate::models::PhysicsError),
    /// A calibration or dataset that fails, with the calibration's message.
    Calibration(crate::calibration::CalibrationError),
    /// A drawing that cannot be made, with the pictures' message.
    Picture(crate::pictures::PictureError),
    /// A computation that fails (frequency grid, simulation, sweep, serialization).
    Failed(String),
    /// A panic inside the model, caught by the tool.
    Internal(String),
}

impl CliError {
    /// A file error of `path`.
    pub fn file(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        CliError::File { path: path.into(), source }
    }

    /// Refused content of the file at `path`.
    pub fn content(path: impl Into<PathBuf>, message: impl std::fmt::Display) -> Self {
        CliError::Content { path: path.into(), message: message.to_string() }
    }

    /// A plot into `path` that fails.
    pub fn plot(path: impl Into<PathBuf>, message: impl std::fmt::Display) -> Self {
        CliError::Plot { path: path.into(), message: message.to_string() }
    }

    /// A failed computation, by its message.
    pub fn failed(message: impl std::fmt::Display) -> Self {
        CliError::Failed(message.to_string())
    }
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::Usage(message) | CliError::Input(message) | CliError::Failed(message) => f.write_str(message),
            CliError::File { path, source } => write!(f, "{}: {source}", path.display()),
            CliError::Content { path, message } => write!(f, "{}: {message}", path.display()),
            CliError::Output(e) => write!(f, "writing output: {e}"),
            CliError::Io(e) => write!(f, "{e}"),
            CliError::Plot { path, message } => write!(f, "{}: plotting failed: {message}", path.display()),
            CliError::Model(e) => write!(f, "model: {e}"),
            CliError::Parameters(e) => write!(f, "{e}"),
            CliError::Calibration(e) => write!(f, "{e}"),
            CliError::Picture(e) => write!(f, "{e}"),
            CliError::Internal(detail) => write!(f, "internal error: {detail}"),
        }
    }
}

impl std::error::Error for CliError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CliError::File { source, .. } => Some(source),
            CliError::Output(e) | CliError::Io(e) => Some(e),
            CliError::Model(e) | CliError::Parameters(e) => Some(e),
            CliError::Calibration(e) => Some(e),
            CliError::Picture(e) => Some(e),
            _ => None,
        }
    }
}

impl From<crate::pictures::PictureError> for CliError {
    fn from(e: crate::pictures::PictureError) -> Self {
        CliError::Picture(e)
    }
}

impl From<crate::calibration::CalibrationError> for CliError {
    fn from(e: crate::calibration::CalibrationError) -> Self {
        CliError::Calibration(e)
    }
}

/// A model that cannot be assembled.
impl From<crate::models::PhysicsError> for CliError {
    fn from(e: crate::models::PhysicsError) -> Self {
        CliError::Model(e)
    }
}

fn usage(message: impl Into<String>) -> CliError {
    CliError::Usage(message.into())
}

/// Seated human under whole-body vibration: modes, frequency responses, time simulation
/// and the linear model (SI units throughout).
///
/// The subject options --mass, --height, --posture and --feet-on-floor may be given before
/// or after the command; `sweep` takes comma-separated lists of them. --parameters FILE
/// sets the whole subject and cannot be combined with them. Commands that have no subject
/// (synth, assess, semi-supine, bake, driver-sweep) refuse them rather than ignore them.
#[derive(Debug, Parser)]
#[command(name = "seated-human", version, about)]
pub struct Cli {
    /// Body height [m] (default 1.742; `sweep`: comma-separated list, default 1.76).
    #[arg(long, global = true, value_name = "M", value_delimiter = ',')]
    pub height: Option<Vec<f64>>,
    /// Body mass [kg] (default 74.97; `sweep`: comma-separated list, default 85).
    #[arg(long, global = true, value_name = "KG", value_delimiter = ',')]
    pub mass: Option<Vec<f64>>,
    /// Posture (default standard; `sweep`: comma-separated list).
    #[arg(long, global = true, value_enum, value_delimiter = ',')]
    pub posture: Option<Vec<Posture>>,
    /// Feet on a still floor (driven by floor_ax/floor_az) instead of a footrest moving
    /// with the seat (in `sweep` the feet are always on the cab floor).
    #[arg(long, global = true)]
    pub feet_on_floor: bool,
    /// Model parameters from a JSON file (e.g. a calibration's calibrated.json). It sets
    /// the whole subject: combined with --mass, --height, --posture or --feet-on-floor it is
    /// refused.
    #[arg(long, global = true, value_name = "FILE")]
    pub parameters: Option<PathBuf>,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Natural frequencies, modal damping ratios and where each mode's energy sits.
    Modes {
        /// Print JSON: {"modes": [{"index", "frequency_hz", "damping_ratio", "description"}, …]}.
        #[arg(long)]
        json: bool,
        /// Write into this directory the drawing of the subject's assembly (assembly.svg),
        /// its lumbar spine enlarged (lumbar.svg) and the shapes of its first eight modes
        /// (mode1.svg … mode8.svg).
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
    /// Apparent mass, driving-point impedance, seat-to-head transmissibility (z, x) and
    /// seat-to-L5/S1-compression transfer on a log frequency grid.
    #[command(allow_negative_numbers = true)]
    Frf {
        /// Lowest frequency of the grid [Hz].
        #[arg(long, default_value_t = 0.1, value_name = "HZ")]
        fmin: f64,
        /// Highest frequency of the grid [Hz].
        #[arg(long, default_value_t = 40.0, value_name = "HZ")]
        fmax: f64,
        /// Number of logarithmically spaced frequencies from --fmin to --fmax.
        #[arg(long, default_value_t = 400)]
        points: usize,
        /// Write modulus and unwrapped phase per FRF as CSV.
        #[arg(long, value_name = "FILE", conflicts_with = "json")]
        csv: Option<PathBuf>,
        /// Write the FRFs (modulus, phase, real, imaginary, peak) as JSON.
        #[arg(long, value_name = "FILE")]
        json: Option<PathBuf>,
        /// Write an SVG plot of the moduli (the name must end in .svg).
        #[arg(long, value_name = "FILE.svg", value_parser = options::svg_path)]
        plot: Option<PathBuf>,
    },
    /// Time response to seat (and floor) accelerations from CSV; writes all outputs.
    Simulate {
        /// CSV with header time,seat_az[,seat_ax,floor_ax,floor_az] (s, m/s²); time strictly
        /// increasing, spacing may vary. Inputs are linear between samples.
        #[arg(long, value_name = "IN.csv")]
        input: PathBuf,
        /// CSV with time and all outputs at the input sample times.
        #[arg(long, value_name = "OUT.csv")]
        output: PathBuf,
        /// Write an SVG plot of the input and the lumbar forces (the name must end in .svg).
        #[arg(long, value_name = "FILE.svg", value_parser = options::svg_path)]
        plot: Option<PathBuf>,
    },
    /// The linear model as JSON: M, K, C, state space A, B, C, D, y0 with named signals.
    Export {
        /// Output file (default: standard output).
        #[arg(long, value_name = "FILE")]
        json: Option<PathBuf>,
    },
    /// Fit the model to measured data, find and add the missing effect (docs/calibration.md).
    Calibrate(calibrate::CalibrateArgs),
    /// Virtual lab: write a synthetic shaker dataset, optionally with an injected effect.
    Synth(calibrate::SynthArgs),
    /// Seat k/c × road × speed × subject sweep of the occupant in SeatVehicle (tidy CSV, plot).
    Sweep(crate::cli::assessment::SweepArgs),
    /// The semi-supine human model of Govindan et al.: modes, section 4 sensitivity (tornado) analysis.
    SemiSupine(semi_supine::SemiSupineArgs),
    /// ISO 2631-1 weighted values, vector sum, A(8) and ISO 2631-5 dose of signals in a CSV (JSON).
    Assess(crate::cli::assessment::AssessArgs),
    /// A copy of the SeatedHuman FMU whose start values are a calibration's parameters.
    Bake(bake::BakeArgs),
    /// Gągorowski seat-stiffness sweep of the 14-mass SuspendedDriver in SeatVehicle (tidy CSV).
    DriverSweep(driver_sweep::DriverSweepArgs),
}

/// The subject options as given (`None`: not given).
fn single<T: Copy + std::fmt::Debug>(option: &str, values: &Option<Vec<T>>, default: T) -> Result<T, CliError> {
    match values.as_deref() {
        None => Ok(default),
        Some([value]) => Ok(*value),
        Some(list) => Err(usage(format!("--{option} takes one value here, not {} ({list:?}); lists are for `sweep`", list.len()))),
    }
}

impl Cli {
    /// The subject options given on the command line, by name.
    fn subject_options_given(&self) -> Vec<&'static str> {
        let given = [
            ("--mass", self.mass.is_some()),
            ("--height", self.height.is_some()),
            ("--posture", self.posture.is_some()),
            ("--feet-on-floor", self.feet_on_floor),
        ];
        given.iter().filter(|(_, g)| *g).map(|(n, _)| *n).collect()
    }

    /// The subject of the single-model commands: --parameters FILE, or --mass, --height,
    /// --posture and --feet-on-floor over the defaults (one value each).
    pub fn parameters(&self) -> Result<SeatedHumanParameters, CliError> {
        let given = self.subject_options_given();
        if let Some(path) = &self.parameters {
            if !given.is_empty() {
                return Err(usage(format!(
                    "--parameters {} sets the whole subject; {} cannot be combined with it (edit the file instead)",
                    path.display(),
                    given.join(", ")
                )));
            }
            return calibrate::load_parameters(path);
        }
        let d = SeatedHumanParameters::default();
        Ok(SeatedHumanParameters {
            body_height_m: single("height", &self.height, d.body_height_m)?,
            body_mass_kg: single("mass", &self.mass, d.body_mass_kg)?,
            posture: single("posture", &self.posture, d.posture)?,
            feet_on_seat: !self.feet_on_floor,
            ..d
        })
    }

    /// Refuses the subject options for a command that has no subject, instead of ignoring them.
    fn refuse_subject(&self, command: &str) -> Result<(), CliError> {
        let mut given = self.subject_options_given();
        if self.parameters.is_some() {
            given.push("--parameters");
        }
        if given.is_empty() {
            Ok(())
        } else {
            Err(usage(format!("`{command}` has no subject model: {} would be ignored", given.join(", "))))
        }
    }
}

/// What the tool needs of an assembled model.
#[derive(Debug, Clone)]
pub struct LinearModel {
    pub linear: LinearSubject,
    /// A nonlinear element of the time response (the amplitude-dependent pelvis tissue);
    /// modes, FRFs and the export are of the small-amplitude model.
    pub feedback: Option<Feedback>,
}

impl From<SeatedHuman> for LinearModel {
    fn from(m: SeatedHuman) -> Self {
        LinearModel { feedback: m.pelvis_tissue.feedback(crate::models::seated_human::PELVIS_TISSUE_SUBSTEP_S), linear: m.linear }
    }
}

/// Assemble the seated-human model for the tool.
pub fn build_seated_human(parameters: &SeatedHumanParameters) -> Result<LinearModel, CliError> {
    SeatedHuman::new(parameters).map(LinearModel::from).map_err(CliError::Model)
}

/// Run one command. `build` assembles the model; `stdout` receives tables and JSON.
pub fn run(
    cli: &Cli,
    build: &dyn Fn(&SeatedHumanParameters) -> Result<LinearModel, CliError>,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    match &cli.command {
        Command::Synth(args) => cli.refuse_subject("synth").and_then(|_| calibrate::run_synth(args, stdout)),
        Command::SemiSupine(args) => cli.refuse_subject("semi-supine").and_then(|_| semi_supine::run(args, stdout)),
        Command::Assess(args) => {
            cli.refuse_subject("assess")?;
            crate::cli::assessment::assess(args, stdout)
        }
        Command::Bake(args) => {
            cli.refuse_subject("bake")?;
            bake::run(args, stdout)
        }
        Command::DriverSweep(args) => {
            cli.refuse_subject("driver-sweep")?;
            driver_sweep::run_cli(args, stdout)
        }
        Command::Sweep(args) => {
            if let Some(path) = &cli.parameters {
                return Err(usage(format!("`sweep` builds its subjects from --mass, --height and --posture lists; --parameters {} is not used by it", path.display())));
            }
            let subjects = crate::cli::assessment::SweepSubjects {
                mass_kg: cli.mass.clone().unwrap_or_else(|| vec![85.0]),
                height_m: cli.height.clone().unwrap_or_else(|| vec![1.76]),
                postures: cli.posture.clone().unwrap_or_else(|| vec![Posture::Standard]),
            };
            crate::cli::assessment::sweep(args, &subjects, stdout)
        }
        command => run_on_subject(command, &cli.parameters()?, build, stdout),
    }
}

/// The commands on one subject model.
fn run_on_subject(
    command: &Command,
    parameters: &SeatedHumanParameters,
    build: &dyn Fn(&SeatedHumanParameters) -> Result<LinearModel, CliError>,
    stdout: &mut dyn Write,
) -> Result<(), CliError> {
    let parameters = parameters.clone();
    match command {
        Command::Calibrate(args) => calibrate::run_calibrate(args, &parameters, stdout),
        Command::Modes { json, plot } => {
            let model = build(&parameters)?;
            if let Some(dir) = plot {
                write_mode_plots(dir, &parameters)?;
            }
            write_modes(&model, *json, stdout)
        }
        Command::Frf { fmin, fmax, points, csv, json, plot } => {
            let grid = log_grid(*fmin, *fmax, *points).map_err(CliError::failed)?;
            let model = build(&parameters)?;
            let responses = model_frfs(&model, &grid)?;
            if let Some(path) = csv {
                write_file(path, &frf_csv(&responses))?;
            }
            if let Some(path) = json {
                let text = serde_json::to_string_pretty(&frf_json(&model, &responses)).map_err(CliError::failed)?;
                write_file(path, &text)?;
            }
            if let Some(path) = plot {
                plot::frf_svg(path, &responses, &describe_subject(&parameters))?;
            }
            write_frf_summary(&responses, stdout)
        }
        Command::Simulate { input, output, plot } => {
            let table = csv_input::read_input_table(input)?;
            let model = build(&parameters)?;
            let result = simulate(&model.linear.state_space, model.feedback.clone(), &table)?;
            write_file(output, &result.to_csv())?;
            if let Some(path) = plot {
                plot::simulation_svg(path, &table, &result, &describe_subject(&parameters))?;
            }
            writeln!(stdout, "{} samples, {} outputs written to {}", result.times_s.len(), result.output_names.len(), output.display())
                .map_err(CliError::Output)
        }
        Command::Export { json } => {
            let model = build(&parameters)?;
            let text = serde_json::to_string_pretty(&export_json(&model)).map_err(CliError::failed)?;
            match json {
                Some(path) => write_file(path, &text),
                None => writeln!(stdout, "{text}").map_err(CliError::Output),
            }
        }
        Command::Synth(_) | Command::SemiSupine(_) | Command::Assess(_) | Command::DriverSweep(_) | Command::Sweep(_) | Command::Bake(_) => {
            Err(usage("this command does not run on one subject model"))
        }
    }
}

/// `modes --plot DIR`: the drawing of the subject and its mode shapes, from the assembly
/// the model is built from.
fn write_mode_plots(dir: &Path, parameters: &SeatedHumanParameters) -> Result<(), CliError> {
    let drawing = crate::pictures::Figure { name: "assembly".into(), caption: String::new(), svg: crate::pictures::seated_human_drawing(parameters)? };
    let lumbar = crate::pictures::Figure { name: "lumbar".into(), caption: String::new(), svg: crate::pictures::seated_human_lumbar_detail(parameters)? };
    let mut figures = vec![drawing, lumbar];
    for (i, mut f) in crate::pictures::seated_human_mode_figures(parameters)?.into_iter().enumerate() {
        f.name = format!("mode{}", i + 1);
        figures.push(f);
    }
    crate::pictures::write_figures(dir, &figures)?;
    Ok(())
}


fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text).map_err(|e| CliError::file(path, e))
}

fn describe_subject(p: &SeatedHumanParameters) -> String {
    format!(
        "{} kg, {} m, {} posture, feet {}",
        p.body_mass_kg,
        p.body_height_m,
        p.posture.name(),
        if p.feet_on_seat { "on seat" } else { "on floor" }
    )
}

/// `modes`: a table, or the JSON document of the interface contract.
pub fn write_modes(model: &LinearModel, json: bool, out: &mut dyn Write) -> Result<(), CliError> {
    if json {
        let modes: Vec<serde_json::Value> = model
            .linear.modes
            .iter()
            .map(|m| {
                serde_json::json!({
                    "index": m.index,
                    "frequency_hz": m.frequency_hz,
                    "damping_ratio": m.damping_ratio,
                    "description": m.description,
                })
            })
            .collect();
        let text = serde_json::to_string_pretty(&serde_json::json!({ "modes": modes })).map_err(CliError::failed)?;
        return writeln!(out, "{text}").map_err(CliError::Output);
    }
    let mut text = format!("{:>5}  {:>14}  {:>9}  description\n", "mode", "frequency [Hz]", "damping %");
    for m in &model.linear.modes {
        text += &format!("{:>5}  {:>14.3}  {:>9.1}  {}\n", m.index, m.frequency_hz, 100.0 * m.damping_ratio, m.description);
    }
    out.write_all(text.as_bytes()).map_err(CliError::Output)
}

/// The standard FRFs of the seated body for this model's support configuration.
pub fn model_frfs(model: &LinearModel, grid: &[f64]) -> Result<Vec<FrequencyResponse>, CliError> {
    frequency_responses(&model.linear.state_space, &seated_body_frf_specs(model.linear.parameters.feet_on_seat), grid).map_err(CliError::failed)
}

/// CSV: frequency, then modulus and unwrapped phase of each FRF.
pub fn frf_csv(responses: &[FrequencyResponse]) -> String {
    let mut text = String::from("frequency_hz");
    for r in responses {
        text += &format!(",{0}_modulus,{0}_phase_deg", r.spec.name);
    }
    text.push('\n');
    let columns: Vec<(Vec<f64>, Vec<f64>)> = responses.iter().map(|r| (r.modulus(), r.phase_deg())).collect();
    let frequencies = responses.first().map(|r| r.frequencies_hz.clone()).unwrap_or_default();
    for (i, f) in frequencies.iter().enumerate() {
        text += &f.to_string();
        for (modulus, phase) in &columns {
            text += &format!(",{},{}", modulus[i], phase[i]);
        }
        text.push('\n');
    }
    text
}

fn frf_json(model: &LinearModel, responses: &[FrequencyResponse]) -> serde_json::Value {
    let frfs: Vec<serde_json::Value> = responses
        .iter()
        .map(|r| {
            serde_json::json!({
                "name": r.spec.name,
                "unit": r.spec.unit,
                "description": r.spec.description,
                "outputs": r.spec.outputs,
                "input": r.spec.input,
                "modulus": r.modulus(),
                "phase_deg": r.phase_deg(),
                "real": r.values.iter().map(|v| v.re).collect::<Vec<_>>(),
                "imag": r.values.iter().map(|v| v.im).collect::<Vec<_>>(),
                "peak": r.peak(),
            })
        })
        .collect();
    serde_json::json!({
        "parameters": model.linear.parameters,
        "total_mass_kg": model.linear.total_mass_kg,
        "frequency_hz": responses.first().map(|r| r.frequencies_hz.clone()).unwrap_or_default(),
        "frfs": frfs,
    })
}

fn write_frf_summary(responses: &[FrequencyResponse], out: &mut dyn Write) -> Result<(), CliError> {
    let mut text = format!("{:<26} {:>12} {:>14}  unit\n", "frf", "peak [Hz]", "peak modulus");
    for r in responses {
        if let Some(p) = r.peak() {
            text += &format!("{:<26} {:>12.3} {:>14.4}  {}\n", r.spec.name, p.frequency_hz, p.modulus, r.spec.unit);
        }
    }
    out.write_all(text.as_bytes()).map_err(CliError::Output)
}

/// Time response: outputs at the input sample times.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationResult {
    pub times_s: Vec<f64>,
    pub output_names: Vec<String>,
    /// One row per sample time.
    pub outputs: Vec<Vec<f64>>,
}

impl SimulationResult {
    pub fn to_csv(&self) -> String {
        let mut text = String::from("time");
        for name in &self.output_names {
            text.push(',');
            text += name;
        }
        text.push('\n');
        for (t, row) in self.times_s.iter().zip(&self.outputs) {
            text += &t.to_string();
            for v in row {
                text += &format!(",{v}");
            }
            text.push('\n');
        }
        text
    }

    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.output_names.iter().position(|n| n == name)?;
        Some(self.outputs.iter().map(|row| row[i]).collect())
    }
}

/// Simulate from equilibrium (state 0) through the samples of `table`: between samples
/// the input is the straight line through them (first-order hold with the secant slope),
/// which the exact discretisation integrates without error (a nonlinear element, when
/// present, in sub-steps with its force integrated by a predictor–corrector).
pub fn simulate(model: &StateSpace, feedback: Option<Feedback>, table: &csv_input::InputTable) -> Result<SimulationResult, CliError> {
    let m = model.input_count();
    let mut columns = Vec::with_capacity(table.columns.len());
    for (name, values) in &table.columns {
        let index = model.input_index(name).map_err(|e| CliError::Input(format!("{}: {e}", table.source)))?;
        columns.push((index, values));
    }
    let input_at = |k: usize| {
        let mut u = DVector::zeros(m);
        for (index, values) in &columns {
            u[*index] = values[k];
        }
        u
    };
    let mut simulator = FeedbackSimulator::new(model.clone(), feedback).map_err(CliError::failed)?;
    let zero = vec![0.0; m];
    let mut outputs = Vec::with_capacity(table.times_s.len());
    let mut y = vec![0.0; model.output_count()];
    let mut u = input_at(0);
    for k in 0..table.times_s.len() {
        simulator.output_into(u.as_slice(), &mut y).map_err(CliError::failed)?;
        outputs.push(y.clone());
        if k + 1 < table.times_s.len() {
            let next = input_at(k + 1);
            let h = table.times_s[k + 1] - table.times_s[k];
            let slope = (&next - &u) / h;
            simulator
                .step(u.as_slice(), slope.as_slice(), &zero, h)
                .map_err(|e| CliError::Failed(format!("{}: step at t = {} s: {e}", table.source, table.times_s[k])))?;
            u = next;
        }
    }
    Ok(SimulationResult { times_s: table.times_s.clone(), output_names: model.outputs.iter().map(|s| s.name.clone()).collect(), outputs })
}

fn matrix_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

/// `export`: the linear model with named signals and units.
pub fn export_json(model: &LinearModel) -> serde_json::Value {
    let ss = &model.linear.state_space;
    serde_json::json!({
        "description": "Linear seated-human model. Second order: M q'' + C q' + K q = f (coordinates relative as named). \
State space: x' = A x + B u, y = y0 + C x + D u; y0 holds the static part (gravity, muscle force, pelvis moment). SI units.",
        "parameters": model.linear.parameters,
        "total_mass_kg": model.linear.total_mass_kg,
        "coordinates": model.linear.coordinate_names,
        "mass_matrix": matrix_rows(&model.linear.mass),
        "stiffness_matrix": matrix_rows(&model.linear.stiffness),
        "damping_matrix": matrix_rows(&model.linear.damping),
        "natural_frequencies_hz": model.linear.modes.iter().map(|m| m.frequency_hz).collect::<Vec<_>>(),
        "modes": model.linear.modes,
        "state_space": {
            "states": ss.states,
            "inputs": ss.inputs,
            "outputs": ss.outputs,
            "a": matrix_rows(&ss.a),
            "b": matrix_rows(&ss.b),
            "c": matrix_rows(&ss.c),
            "d": matrix_rows(&ss.d),
            "y0": ss.output_offset.iter().copied().collect::<Vec<_>>(),
        },
    })
}
