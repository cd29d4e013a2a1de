//! `seated-human sweep`: the seat-stiffness × damping × road class × speed × subject sweep
//! of the occupant in the SeatVehicle ([`crate::model::seat_vehicle::sweep`]), as a
//! command-line subcommand. Not yet registered in `crate::cli` (see README "Vehicle coupling").

use crate::model::seat_vehicle::sweep::{grid, plot_svg, run, to_csv, Settings};
use crate::model::seat_vehicle::SeatVehicleParameters;
use crate::model::seated_human::Posture;
use std::io::Write;
use std::path::PathBuf;

#[derive(Debug, Clone, clap::Args)]
pub struct SweepArgs {
    /// Seat stiffnesses [N/m], comma separated (default: seed 002, 7000 … 24000 by 1000).
    #[arg(long, value_delimiter = ',')]
    pub k: Option<Vec<f64>>,
    /// Seat damping [N·s/m].
    #[arg(long, value_delimiter = ',', default_value = "980")]
    pub c: Vec<f64>,
    /// ISO 8608 road classes, 1 (A) … 5 (E).
    #[arg(long, value_delimiter = ',', default_value = "3")]
    pub road_class: Vec<i32>,
    /// Speeds [m/s].
    #[arg(long, value_delimiter = ',', default_value = "15")]
    pub speed: Vec<f64>,
    /// Body masses [kg].
    #[arg(long, value_delimiter = ',', default_value = "85")]
    pub mass: Vec<f64>,
    /// Body heights [m].
    #[arg(long, value_delimiter = ',', default_value = "1.76")]
    pub height: Vec<f64>,
    /// Postures: standard, bent-forward, relaxed.
    #[arg(long, value_delimiter = ',', default_value = "standard")]
    pub posture: Vec<String>,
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
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write the weighted-r.m.s.-vs-k plot (SVG) here.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub fn sweep(args: &SweepArgs, stdout: &mut dyn Write) -> Result<(), String> {
    let k = args.k.clone().unwrap_or_else(|| (7..=24).map(|i| 1000.0 * i as f64).collect());
    let postures = args
        .posture
        .iter()
        .map(|p| Posture::from_name(p).ok_or_else(|| format!("unknown posture {p}")))
        .collect::<Result<Vec<_>, _>>()?;
    let points = grid(&k, &args.c, &args.road_class, &args.speed, &args.mass, &args.height, &postures);
    let mut settings = Settings { step_s: args.step, duration_s: args.duration, ..Settings::default() };
    if let Some(t) = args.threads {
        settings.threads = t;
    }
    let rows = run(&points, &SeatVehicleParameters::default(), &settings, &|done, total| eprintln!("sweep: {done}/{total} points"))?;
    let csv = to_csv(&rows);
    match &args.csv {
        Some(path) => std::fs::write(path, csv).map_err(|e| format!("{}: {e}", path.display()))?,
        None => stdout.write_all(csv.as_bytes()).map_err(|e| e.to_string())?,
    }
    if let Some(path) = &args.plot {
        plot_svg(&rows, path)?;
    }
    Ok(())
}
