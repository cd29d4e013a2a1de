//! `seated-human driver-sweep`: the Gągorowski stiffness sweep of SuspendedDriver in
//! SeatVehicle ([`crate::studies::driver_sweep`]), its options and where the table goes.

use crate::models::seat_vehicle::SeatVehicleParameters;
use crate::models::suspended_driver::SuspendedDriverParameters;
use crate::studies::driver_sweep::{run, seed_stiffnesses_n_per_m, to_csv, SEED_DAMPING_N_S_PER_M};
use crate::studies::sweep::Settings;
use super::CliError;

/// `seated-human driver-sweep`: the Gągorowski stiffness sweep of SuspendedDriver in
/// SeatVehicle from the command line (tidy CSV).
#[derive(Debug, Clone, clap::Args)]
pub struct DriverSweepArgs {
    /// Seat stiffnesses [N/m], comma separated (default: Gągorowski, 7000 … 24000 by 1000).
    #[arg(long, value_delimiter = ',')]
    pub k: Option<Vec<f64>>,
    /// Seat damping [N·s/m].
    #[arg(long, default_value_t = SEED_DAMPING_N_S_PER_M)]
    pub c: f64,
    /// ISO 8608 road class (smooth, A … E, or 0 … 5).
    #[arg(long, value_enum, default_value = "C")]
    pub road_class: super::options::RoadClass,
    /// Speed [m/s].
    #[arg(long, default_value_t = 15.0)]
    pub speed: f64,
    /// Simulated road time per point [s].
    #[arg(long, default_value_t = 30.0)]
    pub duration: f64,
    /// Time left out of the assessment at the start [s].
    #[arg(long, default_value_t = 3.0)]
    pub settle: f64,
    /// Communication step [s].
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write the tidy table here (default: stdout).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<std::path::PathBuf>,
}

pub fn run_cli(args: &DriverSweepArgs, stdout: &mut dyn std::io::Write) -> Result<(), CliError> {
    let k = args.k.clone().unwrap_or_else(seed_stiffnesses_n_per_m);
    let mut settings = Settings { step_s: args.step, duration_s: args.duration, settle_s: args.settle, ..Settings::default() };
    if let Some(t) = args.threads {
        settings.threads = t;
    }
    let vehicle = SeatVehicleParameters { road_class: args.road_class.number(), speed_m_per_s: args.speed, ..Default::default() };
    let rows = run(&k, args.c, &SuspendedDriverParameters::default(), &vehicle, &settings).map_err(CliError::failed)?;
    let csv = to_csv(&rows);
    match &args.csv {
        Some(path) => std::fs::write(path, csv).map_err(|e| CliError::file(path, e)),
        None => stdout.write_all(csv.as_bytes()).map_err(CliError::Io),
    }
}
