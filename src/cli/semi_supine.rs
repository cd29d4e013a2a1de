//! `semi-supine` subcommands: the model of Govindan et al. (modes, and the section 4 tornado
//! analysis with its table and plot).

use super::CliError;
use crate::models::semi_supine::sensitivity::{self, Effects, Group, Tornado};
use crate::models::semi_supine::{Geometry, GeometryReading, LeverArmUnit, SemiSupineHuman, SemiSupineParameters};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct SemiSupineArgs {
    /// Read the Table 1 lever arms in metres instead of millimetres (the paper's results
    /// correspond to millimetres; see docs/models/semi_supine.md).
    #[arg(long, global = true)]
    pub lever_arms_in_metres: bool,
    /// Read Table 1 with every coordinate positive, as printed (the lower legs over the
    /// abdomen), instead of the signs of the semi-supine posture.
    #[arg(long, global = true)]
    pub all_positive_geometry: bool,
    #[command(subcommand)]
    pub command: SemiSupineCommand,
}

#[derive(Debug, clap::Subcommand)]
pub enum SemiSupineCommand {
    /// Undamped natural frequencies and effective modal masses (section 5).
    Modes {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Sensitivity of the peak vertical apparent mass (R1) and its frequency (R2) to ±δ
    /// perturbations of the 41 parameters of equation (28), with second-order interactions
    /// (section 4): writes tornado.csv, tornado.json and tornado.svg into DIR.
    Tornado {
        /// Output folder for tornado.csv, tornado.json and tornado.svg.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Perturbation factor δ (section 4: 0.1).
        #[arg(long, default_value_t = sensitivity::PAPER_PERTURBATION)]
        delta: f64,
        /// Parameters shown per stiffness and damping panel of the plot (Fig. 6: 5).
        #[arg(long, default_value_t = 5)]
        top: usize,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
    },
}

pub fn run(args: &SemiSupineArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let unit = if args.lever_arms_in_metres { LeverArmUnit::Metre } else { LeverArmUnit::Millimetre };
    let reading = if args.all_positive_geometry { GeometryReading::AllPositive } else { GeometryReading::Posture };
    let parameters = SemiSupineParameters { lever_arm_unit: unit, geometry: Geometry::of_reading(reading), ..SemiSupineParameters::default() };
    match &args.command {
        SemiSupineCommand::Modes { json } => {
            let model = SemiSupineHuman::new(&parameters).map_err(CliError::Model)?;
            if *json {
                let text = serde_json::to_string_pretty(&serde_json::json!({ "modes": model.modes })).map_err(CliError::failed)?;
                writeln!(stdout, "{text}").map_err(CliError::Output)
            } else {
                writeln!(stdout, "mode  frequency [Hz]  Meff x [kg]  Meff z [kg]  dominant").map_err(CliError::Output)?;
                for m in &model.modes {
                    writeln!(stdout, "{:4}  {:14.3}  {:11.2}  {:11.2}  {}", m.index, m.frequency_hz, m.effective_mass_x_kg, m.effective_mass_z_kg, m.description)
                        .map_err(CliError::Output)?;
                }
                Ok(())
            }
        }
        SemiSupineCommand::Tornado { out, delta, top, quiet } => {
            let bar = if *quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(0) };
            let tornado = sensitivity::analyse(&parameters, *delta, |done, total| {
                bar.set_length(total as u64);
                bar.set_position(done as u64);
            })
            .map_err(|e| CliError::Failed(format!("sensitivity analysis: {e}")))?;
            bar.finish_and_clear();
            std::fs::create_dir_all(out).map_err(|e| CliError::file(out, e))?;
            write_outputs(&tornado, out, *top)?;
            writeln!(
                stdout,
                "nominal: peak apparent mass {:.3} kg at {:.3} Hz; δ = ±{}",
                tornado.nominal.peak_apparent_mass_kg, tornado.nominal.peak_frequency_hz, tornado.perturbation
            )
            .map_err(CliError::Output)?;
            for (r, response) in ["R1 (peak apparent mass)", "R2 (peak frequency)"].iter().enumerate() {
                for group in [Group::Mass, Group::Stiffness, Group::Damping] {
                    let ranked: Vec<String> = tornado
                        .ranked(group, r)
                        .iter()
                        .take(5)
                        .map(|p| format!("{} {:+.2}/{:+.2} %", p.symbol, 100.0 * p.increase.total[r], 100.0 * p.decrease.total[r]))
                        .collect();
                    writeln!(stdout, "{response}, {}: {}", group.name(), ranked.join(", ")).map_err(CliError::Output)?;
                }
            }
            writeln!(stdout, "written: {}", out.join("tornado.{csv,json,svg}").display()).map_err(CliError::Output)
        }
    }
}

/// tornado.csv (one row per parameter), tornado.json, tornado.svg.
pub fn write_outputs(tornado: &Tornado, out: &Path, top: usize) -> Result<(), CliError> {
    let mut csv = String::from("symbol,name,group,nominal_value");
    for sign in ["plus", "minus"] {
        for r in ["R1", "R2"] {
            for effect in ["individual", "total", "interaction"] {
                let _ = write!(csv, ",{r}_{effect}_{sign}");
            }
        }
    }
    csv.push('\n');
    for p in &tornado.parameters {
        let _ = write!(csv, "{},{},{},{}", p.symbol, p.name, p.group.name(), p.nominal_value);
        for e in [&p.increase, &p.decrease] {
            for r in 0..2 {
                let _ = write!(csv, ",{:.6e},{:.6e},{:.6e}", e.individual[r], e.total[r], e.interaction[r]);
            }
        }
        csv.push('\n');
    }
    let write = |name: &str, text: &str| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| CliError::file(&path, e))
    };
    write("tornado.csv", &csv)?;
    write("tornado.json", &serde_json::to_string_pretty(tornado).map_err(CliError::failed)?)?;
    tornado_svg(&out.join("tornado.svg"), tornado, top)
}

fn plot_error(path: &Path, e: impl std::fmt::Display) -> CliError {
    CliError::plot(path, e)
}

/// Fig. 6 layout: rows mass / stiffness / damping, columns R1 / R2; per parameter six bars
/// (individual, total, interaction effect for +δ and −δ), in per cent.
pub fn tornado_svg(path: &Path, tornado: &Tornado, top: usize) -> Result<(), CliError> {
    let root = SVGBackend::new(path, (1200, 1100)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let panels = root.split_evenly((3, 2));
    let series: [(&str, RGBColor, fn(&Effects) -> [f64; 2], bool); 6] = [
        ("individual +δ", RGBColor(31, 119, 180), |e| e.individual, true),
        ("total +δ", RGBColor(44, 160, 44), |e| e.total, true),
        ("interaction +δ", RGBColor(214, 39, 40), |e| e.interaction, true),
        ("individual −δ", RGBColor(140, 190, 230), |e| e.individual, false),
        ("total −δ", RGBColor(150, 220, 150), |e| e.total, false),
        ("interaction −δ", RGBColor(240, 150, 150), |e| e.interaction, false),
    ];
    for (index, panel) in panels.iter().enumerate() {
        let group = [Group::Mass, Group::Stiffness, Group::Damping][index / 2];
        let r = index % 2;
        let shown: Vec<_> = tornado.ranked(group, r).into_iter().take(if group == Group::Mass { 5 } else { top.max(1) }).collect();
        let value = |p: &sensitivity::ParameterEffects, s: usize| {
            let e = if series[s].3 { &p.increase } else { &p.decrease };
            100.0 * series[s].2(e)[r]
        };
        let extent = shown.iter().flat_map(|p| (0..6).map(move |s| value(p, s).abs())).fold(1e-6, f64::max) * 1.1;
        let rows = shown.len() as f64;
        let title = format!("{} — {}", ["R1: peak apparent mass", "R2: peak frequency"][r], group.name());
        let mut chart = ChartBuilder::on(panel)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(-extent..extent, 0.0..rows)
            .map_err(|e| plot_error(path, e))?;
        let labels: Vec<String> = shown.iter().map(|p| p.symbol.clone()).collect();
        chart
            .configure_mesh()
            .disable_y_mesh()
            .x_desc("effect [%]")
            .y_labels(shown.len().max(1) * 2 + 1)
            .y_label_formatter(&|y| {
                let i = y.floor() as usize;
                if (y - y.floor() - 0.5).abs() < 1e-6 && i < labels.len() {
                    labels[shown.len() - 1 - i].clone()
                } else {
                    String::new()
                }
            })
            .draw()
            .map_err(|e| plot_error(path, e))?;
        for (s, (name, color, _, _)) in series.iter().enumerate() {
            let bars: Vec<_> = shown
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let y0 = (shown.len() - 1 - i) as f64 + 0.08 + 0.14 * s as f64;
                    let v = value(p, s);
                    Rectangle::new([(v.min(0.0), y0), (v.max(0.0), y0 + 0.12)], color.filled())
                })
                .collect();
            chart
                .draw_series(bars)
                .map_err(|e| plot_error(path, e))?
                .label(*name)
                .legend(move |(x, y)| Rectangle::new([(x, y - 4), (x + 12, y + 4)], color.filled()));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 11))
            .draw()
            .map_err(|e| plot_error(path, e))?;
    }
    root.present().map_err(|e| plot_error(path, e))
}
