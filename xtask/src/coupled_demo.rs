//! Second part of `cargo xtask demo`: the occupant in a vehicle. Both packaged FMUs,
//! `SeatedHuman.fmu` and `SeatVehicle.fmu`, are loaded through `fmi-rs` and driven by the
//! library's master, `seated_human::cosim::master` (Jacobi: set inputs from the connection
//! values, `doStep` both, read the outputs; wired by name by
//! `connections/seated_human_in_vehicle.csv`), over an ISO 8608 random road. The seat is levelled for this
//! occupant: its static `seat_Fz`/`feet_Fz`, read in initialization mode, are set as the
//! vehicle's `seat_static_load`/`feet_static_load` (as `tests/coupling_fmi_rs.rs` does).
//! The run is assessed with `seated_human::assessment::report::assess` and written to
//! `<target>/demo/coupled.csv` and the self-contained `<target>/demo/report.html`.

use crate::model_description::ModelInfo;
use fmi_rs::fmi2::log::DefaultLogger;
use fmi_rs::fmi2::types::fmi2Status;
use fmi_rs::fmi2::{CS, FMU2};
use plotters::prelude::*;
use seated_human::assessment::metrics::{ExposureLevel, A8_ACTION, A8_LIMIT, VDV_ACTION, VDV_LIMIT};
use seated_human::assessment::report::{assess, Assessment, Exposure};
use seated_human::assessment::weighting::{weight, Weighting};
use seated_human::cosim::master::{ConnectionTable, Master, Participant, Scheme, Signal};
use seated_human::cosim::{ModelError, ValueReference};
use seated_human::studies::coupled::{cosimulate, relative_rms_error};
use seated_human::models::seat_vehicle::SeatVehicleParameters;
use seated_human::models::seated_human::SeatedHumanParameters;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The scenario: what the report states.
#[derive(Debug, Clone, Copy)]
pub struct Scenario {
    pub road_class: i32,
    pub road_seed: i32,
    pub speed: f64,
    pub duration: f64,
    pub step: f64,
    /// Start of the assessed part: after the road's fade-in and the start-up transient.
    pub settle: f64,
    pub body_mass: f64,
    pub body_height: f64,
    pub seat_stiffness: f64,
    pub seat_damping: f64,
    pub exposure: Exposure,
}

impl Default for Scenario {
    /// Class C road, 15 m/s, 20 s at 1 ms steps, 82 kg / 1.76 m driver with the feet on the
    /// floor, default seat (15 kN/m, 980 N·s/m), 8 h a day.
    fn default() -> Self {
        Scenario {
            road_class: 3,
            road_seed: 1,
            speed: 15.0,
            duration: 20.0,
            step: 1e-3,
            settle: 1.0,
            body_mass: 82.0,
            body_height: 1.76,
            seat_stiffness: 15_000.0,
            seat_damping: 980.0,
            exposure: Exposure::default(),
        }
    }
}

/// Recorded from the vehicle and from the occupant, in CSV column order.
const VEHICLE_RECORDED: [&str; 6] = ["seat_ax", "seat_az", "floor_ax", "floor_az", "seat_deflection", "road_front_z"];
const HUMAN_RECORDED: [&str; 8] = ["L5S1_Fc", "L5S1_Fs", "L4L5_Fc", "L4L5_Fs", "seat_Fz", "feet_Fz", "head_az", "pelvis_az"];
const PLOT_EVERY: usize = 4;

struct Slave {
    fmu: Arc<FMU2<CS>>,
    info: ModelInfo,
}

fn check(status: fmi2Status, call: &str, who: &str) -> crate::Result<()> {
    match status {
        fmi2Status::Ok | fmi2Status::Warning => Ok(()),
        other => Err(format!("{who}: {call} returned {other:?}")),
    }
}

impl Slave {
    fn load(fmu_path: &Path, dir: &Path) -> crate::Result<Slave> {
        if dir.exists() {
            std::fs::remove_dir_all(dir).map_err(|e| format!("cannot clear {}: {e}", dir.display()))?;
        }
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        fmi_rs::zip::extract_zip_archive(fmu_path, dir).map_err(|e| format!("cannot unzip {}: {e:?}", fmu_path.display()))?;
        let info = ModelInfo::from_path(&dir.join("modelDescription.xml"))?;
        let id = info.model_identifier.clone();
        let fmu = FMU2::<CS>::new(dir, &id, &id, &info.guid, false, false, false, Arc::new(DefaultLogger::default()), true)
            .map_err(|e| format!("cannot load and instantiate {id}: {e:?}"))?;
        Ok(Slave { fmu, info })
    }
    fn name(&self) -> &str {
        &self.info.model_identifier
    }
    fn vrs(&self, names: &[&str]) -> crate::Result<Vec<u32>> {
        names.iter().map(|n| self.info.value_reference(n)).collect()
    }
    fn get(&self, vrs: &[u32]) -> crate::Result<Vec<f64>> {
        let mut v = vec![0.0; vrs.len()];
        check(self.fmu.getReal(vrs, &mut v), "fmi2GetReal", self.name())?;
        Ok(v)
    }
    fn set(&self, vrs: &[u32], values: &[f64]) -> crate::Result<()> {
        check(self.fmu.setReal(vrs, values), "fmi2SetReal", self.name())
    }
    fn set_real(&self, name: &str, value: f64) -> crate::Result<()> {
        self.set(&[self.info.value_reference(name)?], &[value])
    }
    fn set_integer(&self, name: &str, value: i32) -> crate::Result<()> {
        check(self.fmu.setInteger(&[self.info.value_reference(name)?], &[value]), "fmi2SetInteger", self.name())
    }
    fn set_boolean(&self, name: &str, value: bool) -> crate::Result<()> {
        check(self.fmu.setBoolean(&[self.info.value_reference(name)?], &[value as i32]), "fmi2SetBoolean", self.name())
    }
}

/// The packaged FMU under the library's master.
impl Participant for Slave {
    fn value_reference(&self, variable: &str) -> Option<ValueReference> {
        self.info.value_reference(variable).ok().map(ValueReference::new)
    }
    fn set_reals(&mut self, value_references: &[ValueReference], values: &[f64]) -> Result<(), ModelError> {
        self.set(seated_human::fmi::value_references::as_raw(value_references), values).map_err(ModelError::Failed)
    }
    fn get_reals(&mut self, value_references: &[ValueReference], values: &mut [f64]) -> Result<(), ModelError> {
        check(self.fmu.getReal(seated_human::fmi::value_references::as_raw(value_references), values), "fmi2GetReal", self.name()).map_err(ModelError::Failed)
    }
    fn do_step(&mut self, current_time_s: f64, step_size_s: f64) -> Result<(), ModelError> {
        check(self.fmu.doStep(current_time_s, step_size_s, 1), "fmi2DoStep", self.name()).map_err(ModelError::Failed)
    }
}

/// The recorded run: time and named columns.
pub struct Run {
    pub time: Vec<f64>,
    pub names: Vec<&'static str>,
    pub columns: Vec<Vec<f64>>,
    /// The occupant's static L5/S1 compression (initialization mode, before any motion).
    pub l5s1_static: f64,
    pub seat_static_load: f64,
    pub feet_static_load: f64,
}

impl Run {
    pub fn column(&self, name: &str) -> &[f64] {
        &self.columns[self.names.iter().position(|n| *n == name).unwrap_or_else(|| panic!("no column {name}"))]
    }
}

/// Drive both FMUs through `fmi-rs` over the road of `s`.
pub fn simulate(human_fmu: &Path, vehicle_fmu: &Path, work_dir: &Path, s: &Scenario) -> crate::Result<Run> {
    let mut human = Slave::load(human_fmu, &work_dir.join("SeatedHuman"))?;
    let mut vehicle = Slave::load(vehicle_fmu, &work_dir.join("SeatVehicle"))?;
    human.set_real("body_mass", s.body_mass)?;
    human.set_real("body_height", s.body_height)?;
    human.set_boolean("feet_on_seat", false)?;
    vehicle.set_boolean("feet_on_seat", false)?;
    vehicle.set_integer("road_class", s.road_class)?;
    vehicle.set_integer("road_seed", s.road_seed)?;
    vehicle.set_real("speed", s.speed)?;
    vehicle.set_real("seat_stiffness", s.seat_stiffness)?;
    vehicle.set_real("seat_damping", s.seat_damping)?;
    for slave in [&human, &vehicle] {
        check(slave.fmu.setupExperiment(None, 0.0, Some(s.duration)), "fmi2SetupExperiment", slave.name())?;
        check(slave.fmu.enterInitializationMode(), "fmi2EnterInitializationMode", slave.name())?;
    }
    // level the seat for this occupant, and start the vehicle's force inputs at its forces
    let statics = human.get(&human.vrs(&["seat_Fz", "feet_Fz", "L5S1_Fc"])?)?;
    vehicle.set(&vehicle.vrs(&["seat_static_load", "feet_static_load"])?, &statics[..2])?;
    let table = ConnectionTable::seated_human_in_vehicle();
    for c in table.connections.iter().filter(|c| c.from_instance == "human") {
        vehicle.set_real(&c.to_variable, human.get(&[human.info.value_reference(&c.from_variable)?])?[0])?;
    }
    for slave in [&human, &vehicle] {
        check(slave.fmu.exitInitializationMode(), "fmi2ExitInitializationMode", slave.name())?;
    }

    let signals: Vec<Signal> = VEHICLE_RECORDED
        .iter()
        .map(|variable| Signal { instance: "vehicle", variable })
        .chain(HUMAN_RECORDED.iter().map(|variable| Signal { instance: "human", variable }))
        .collect();
    let recording = {
        let instances: Vec<(&str, &mut dyn Participant)> = vec![("human", &mut human), ("vehicle", &mut vehicle)];
        let mut master = Master::new(instances, &table, Scheme::default()).map_err(|e| format!("coupled run: {e}"))?;
        master.run(s.step, s.duration, &signals).map_err(|e| format!("coupled run: {e}"))?
    };
    for slave in [&human, &vehicle] {
        check(slave.fmu.terminate(), "fmi2Terminate", slave.name())?;
    }
    let run = Run {
        time: recording.time_s,
        names: VEHICLE_RECORDED.iter().chain(HUMAN_RECORDED.iter()).copied().collect(),
        columns: recording.columns,
        l5s1_static: statics[2],
        seat_static_load: statics[0],
        feet_static_load: statics[1],
    };
    if let Some((name, _)) = run.names.iter().zip(&run.columns).find(|(_, c)| c.iter().any(|x| !x.is_finite())) {
        return Err(format!("coupled run: {name} is not finite"));
    }
    Ok(run)
}

/// The same scenario co-simulated in process (`studies::coupled::cosimulate`, no FMI
/// calls): the largest relative r.m.s. difference of the fmi-rs run from it over the seat
/// acceleration and the L5/S1 forces. The two use the same models and master scheme, so
/// this is round-off (0.0 in practice); anything larger points at the FMI path.
pub fn in_process_difference(run: &Run, s: &Scenario) -> crate::Result<f64> {
    let human = SeatedHumanParameters { body_mass_kg: s.body_mass, body_height_m: s.body_height, feet_on_seat: false, ..Default::default() };
    let vehicle = SeatVehicleParameters {
        speed_m_per_s: s.speed,
        road_class: s.road_class,
        road_seed: s.road_seed as u64,
        seat_stiffness: s.seat_stiffness,
        seat_damping: s.seat_damping,
        feet_on_seat: false,
        ..Default::default()
    };
    let reference = cosimulate(&human, &vehicle, s.step, s.duration).map_err(|e| format!("in-process co-simulation: {e}"))?;
    Ok(["seat_az", "seat_ax", "L5S1_Fc", "L5S1_Fs"]
        .iter()
        .map(|name| relative_rms_error(run.column(name), reference.column(name)))
        .fold(0.0, f64::max))
}

/// The assessment of the part after `settle`.
pub fn assessment(run: &Run, s: &Scenario) -> Assessment {
    let skip = (s.settle / s.step).round() as usize;
    assess(
        1.0 / s.step,
        &run.column("seat_ax")[skip..],
        &run.column("seat_az")[skip..],
        &run.column("L5S1_Fc")[skip..],
        run.l5s1_static,
        s.exposure,
    )
}

pub fn write_csv(path: &Path, run: &Run, seat_az_wk: &[f64]) -> crate::Result<()> {
    let err = |e: std::io::Error| format!("writing {}: {e}", path.display());
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(err)?);
    writeln!(w, "time,{},seat_az_Wk", run.names.join(",")).map_err(err)?;
    for (k, t) in run.time.iter().enumerate() {
        write!(w, "{t:.3}").map_err(err)?;
        for column in &run.columns {
            write!(w, ",{:.6e}", column[k]).map_err(err)?;
        }
        writeln!(w, ",{:.6e}", seat_az_wk[k]).map_err(err)?;
    }
    w.flush().map_err(err)
}

/// One time-series plot as an SVG string.
fn svg_plot(title: &str, y_label: &str, time: &[f64], lines: &[(&str, &[f64])]) -> Result<String, Box<dyn std::error::Error>> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 330)).into_drawing_area();
        root.fill(&WHITE)?;
        let slices: Vec<&[f64]> = lines.iter().map(|(_, s)| *s).collect();
        let t_end = *time.last().unwrap_or(&1.0);
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(time[0]..t_end, crate::demo::range(&slices))?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .x_desc("time [s]")
            .y_desc(y_label)
            .draw()?;
        let colors = [RGBColor(160, 160, 160), BLUE, RED, RGBColor(0, 140, 0)];
        for (k, (name, values)) in lines.iter().enumerate() {
            let color = colors[k % colors.len()];
            chart
                .draw_series(LineSeries::new(time.iter().cloned().zip(values.iter().cloned()).step_by(PLOT_EVERY), color))?
                .label(*name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 14))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

fn level(l: ExposureLevel) -> &'static str {
    match l {
        ExposureLevel::BelowAction => "below the action value",
        ExposureLevel::AboveAction => "above the action value",
        ExposureLevel::AboveLimit => "above the limit value",
    }
}

/// The HTML report: scenario, plots (inline SVG), assessment tables.
pub fn report_html(run: &Run, seat_az_wk: &[f64], a: &Assessment, s: &Scenario) -> crate::Result<String> {
    let plot_err = |e: Box<dyn std::error::Error>| format!("plotting: {e}");
    let t = &run.time;
    let plots = [
        svg_plot(
            "Seat-pan vertical acceleration",
            "seat_az [m/s²]",
            t,
            &[("seat_az (raw)", run.column("seat_az")), ("Wk-weighted", seat_az_wk)],
        )
        .map_err(plot_err)?,
        svg_plot("L5/S1 disc compression (total)", "force [N]", t, &[("L5S1_Fc", run.column("L5S1_Fc"))]).map_err(plot_err)?,
        svg_plot("L5/S1 disc shear (total)", "force [N]", t, &[("L5S1_Fs", run.column("L5S1_Fs"))]).map_err(plot_err)?,
    ];
    let e = &s.exposure;
    let hours = e.daily_s / 3600.0;
    let class = ["smooth", "A", "B", "C", "D", "E"].get(s.road_class as usize).copied().unwrap_or("?");
    let mut h = String::new();
    let w = &mut h;
    // writing to a String cannot fail
    let _ = writeln!(w, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>SeatedHuman in SeatVehicle: ISO 2631 assessment</title>");
    let _ = writeln!(
        w,
        "<style>body{{font-family:sans-serif;max-width:1040px;margin:1em auto;color:#222}}table{{border-collapse:collapse;margin:0.5em 0 1em}}td,th{{border:1px solid #bbb;padding:3px 8px;text-align:right}}th{{background:#eee}}td:first-child,th:first-child{{text-align:left}}svg{{display:block;margin:0.5em 0}}</style></head><body>"
    );
    let _ = writeln!(w, "<h1>Seated occupant on a suspension seat: ISO 2631 assessment</h1>");
    let _ = writeln!(
        w,
        "<p>Co-simulation of <code>SeatedHuman.fmu</code> and <code>SeatVehicle.fmu</code>, both loaded through the FMI 2.0 importer <code>fmi-rs</code> and coupled by name each step \
         (Jacobi: outputs at the end of a step are the next step's inputs). ISO 8608 class {class} road (seed {seed}) at {speed} m/s, {dur} s at {step} ms communication steps. \
         Occupant {mass} kg, {height} m, feet on the cab floor; seat {k} N/m, {c} N·s/m, levelled for the occupant's static forces (seat {sl:.1} N, feet {fl:.1} N). \
         The assessment uses {from} s to {dur} s ({len:.0} s; the road fades in over the first 5 m). Daily exposure {hours} h; ISO 2631-5 risk for {days} days a year from age {age} for {years} years, male.</p>",
        seed = s.road_seed,
        speed = s.speed,
        dur = s.duration,
        step = s.step * 1e3,
        mass = s.body_mass,
        height = s.body_height,
        k = s.seat_stiffness,
        c = s.seat_damping,
        sl = run.seat_static_load,
        fl = run.feet_static_load,
        from = s.settle,
        len = a.duration_s,
        days = e.days_per_year,
        age = e.start_age,
        years = e.years,
    );
    let _ = writeln!(w, "<h2>Time histories</h2>");
    for svg in &plots {
        let _ = writeln!(w, "{svg}");
    }
    let _ = writeln!(w, "<h2>ISO 2631-1:1997 (seat, health)</h2>");
    let _ = writeln!(w, "<table><tr><th>axis</th><th>weighting</th><th>r.m.s. [m/s²]</th><th>VDV [m/s<sup>1.75</sup>]</th><th>MTVV [m/s²]</th><th>crest factor</th><th>peak [m/s²]</th></tr>");
    for (axis, weighting, m) in [("z (vertical)", "Wk", &a.seat_z), ("x (fore-aft)", "Wd", &a.seat_x)] {
        let _ = writeln!(
            w,
            "<tr><td>{axis}</td><td>{weighting}</td><td>{:.3}</td><td>{:.3}</td><td>{:.3}</td><td>{:.2}</td><td>{:.3}</td></tr>",
            m.rms, m.vdv, m.mtvv, m.crest_factor, m.peak
        );
    }
    let _ = writeln!(w, "</table><p>Vector sum (k<sub>x</sub> = 1.4, k<sub>z</sub> = 1): {:.3} m/s².</p>", a.vector_sum_rms);
    let _ = writeln!(w, "<h3>EU Directive 2002/44/EC, {hours} h a day</h3>");
    let _ = writeln!(w, "<table><tr><th>value</th><th>daily</th><th>action</th><th>limit</th><th>result</th></tr>");
    let _ = writeln!(
        w,
        "<tr><td>A(8) [m/s²]</td><td>{:.3}</td><td>{A8_ACTION}</td><td>{A8_LIMIT}</td><td>{}</td></tr>",
        a.daily.a8,
        level(a.daily.a8_level)
    );
    let _ = writeln!(
        w,
        "<tr><td>VDV [m/s<sup>1.75</sup>]</td><td>{:.2}</td><td>{VDV_ACTION}</td><td>{VDV_LIMIT}</td><td>{}</td></tr></table>",
        a.daily.vdv,
        level(a.daily.vdv_level)
    );
    let _ = writeln!(w, "<h2>ISO 2631-5:2018 spinal dose</h2>");
    let _ = writeln!(
        w,
        "<p>From the seat acceleration through the standard's clause-5 lumbar response, and from the model's own L5/S1 compression \
         (equivalent acceleration g·(F − F<sub>static</sub>)/F<sub>static</sub>, F<sub>static</sub> = {:.1} N, no clause-5 filter).</p>",
        run.l5s1_static
    );
    let _ = writeln!(w, "<table><tr><th>source</th><th>D<sub>z</sub> [m/s²]</th><th>S<sub>d</sub> [MPa]</th><th>R</th><th>P</th></tr>");
    for (source, dz, r) in [("seat acceleration", a.dz_seat, &a.risk_seat), ("model L5/S1 force", a.dz_l5s1, &a.risk_l5s1)] {
        let _ = writeln!(
            w,
            "<tr><td>{source}</td><td>{dz:.3}</td><td>{:.3}</td><td>{:.3}</td><td>{:.1} %</td></tr>",
            r.s_d,
            r.r,
            100.0 * r.p
        );
    }
    let _ = writeln!(w, "</table>");
    let _ = writeln!(w, "<h2>L5/S1 compression: class-boundary crossings (Pankoke et al., equation 6)</h2>");
    let _ = writeln!(w, "<p>10 classes between the minimum and maximum of the assessed part; rising crossings per boundary.</p>");
    let _ = write!(w, "<table><tr><th>boundary [N]</th>");
    for b in &a.crossing_boundaries {
        let _ = write!(w, "<td>{b:.0}</td>");
    }
    let _ = write!(w, "</tr>\n<tr><th>crossings</th>");
    for n in &a.crossings {
        let _ = write!(w, "<td>{n}</td>");
    }
    let cycles: f64 = a.rainflow.iter().map(|c| c.count).sum();
    let largest = a.rainflow.iter().map(|c| c.range).fold(0.0, f64::max);
    let _ = writeln!(w, "</tr></table>");
    let _ = writeln!(w, "<p>Rainflow count of the L5/S1 compression: {cycles:.1} cycles, largest range {largest:.0} N.</p>");
    let _ = writeln!(w, "<p>Signals: <code>coupled.csv</code> next to this file.</p></body></html>");
    Ok(h)
}

/// Run the coupled part of the demo; writes coupled.csv and report.html in `out_dir`.
pub fn run(human_fmu: &Path, vehicle_fmu: &Path, out_dir: &Path) -> crate::Result<()> {
    let s = Scenario::default();
    let started = std::time::Instant::now();
    let run = simulate(human_fmu, vehicle_fmu, &out_dir.join("coupled-fmus"), &s)?;
    let simulated = started.elapsed().as_secs_f64();
    let difference = in_process_difference(&run, &s)?;
    let seat_az_wk = weight(Weighting::Wk, run.column("seat_az"), 1.0 / s.step);
    let a = assessment(&run, &s);
    let csv_path: PathBuf = out_dir.join("coupled.csv");
    write_csv(&csv_path, &run, &seat_az_wk)?;
    let html_path = out_dir.join("report.html");
    let html = report_html(&run, &seat_az_wk, &a, &s)?;
    std::fs::write(&html_path, html).map_err(|e| format!("writing {}: {e}", html_path.display()))?;

    let hours = s.exposure.daily_s / 3600.0;
    println!(
        "Coupled demo: SeatedHuman + SeatVehicle through fmi-rs, class C road at {} m/s, {} s at {} ms steps ({simulated:.1} s wall)",
        s.speed,
        s.duration,
        s.step * 1e3
    );
    println!(
        "seat (from {} s): a_wz {:.3} m/s² (Wk), a_wx {:.3} m/s² (Wd), VDV_z {:.3} m/s^1.75, MTVV_z {:.3} m/s², crest factor {:.2}",
        s.settle, a.seat_z.rms, a.seat_x.rms, a.seat_z.vdv, a.seat_z.mtvv, a.seat_z.crest_factor
    );
    println!(
        "EU 2002/44/EC at {hours} h/day: A(8) {:.3} m/s² ({}), VDV {:.2} m/s^1.75 ({})",
        a.daily.a8,
        level(a.daily.a8_level),
        a.daily.vdv,
        level(a.daily.vdv_level)
    );
    println!(
        "ISO 2631-5: D_z {:.2} m/s² from the seat (R {:.3}) vs {:.2} m/s² from the model's L5/S1 force (R {:.3})",
        a.dz_seat, a.risk_seat.r, a.dz_l5s1, a.risk_l5s1.r
    );
    println!("L5S1_Fc crossings per class boundary: {:?}", a.crossings);
    println!("fmi-rs master vs in-process co-simulation: largest relative r.m.s. difference {difference:.1e}");
    if difference > 1e-9 {
        eprintln!("xtask: warning: the FMUs through fmi-rs differ from the in-process models by {difference:.1e}");
    }
    println!("wrote {}", csv_path.display());
    println!("wrote {}", html_path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn synthetic_run() -> (Run, Scenario) {
        let s = Scenario { duration: 4.0, ..Default::default() };
        let n = (s.duration / s.step).round() as usize + 1;
        let time: Vec<f64> = (0..n).map(|i| i as f64 * s.step).collect();
        let sine = |f: f64, a: f64, offset: f64| time.iter().map(|t| offset + a * (2.0 * std::f64::consts::PI * f * t).sin()).collect::<Vec<f64>>();
        let mut columns = Vec::new();
        let names: Vec<&'static str> = VEHICLE_RECORDED.iter().chain(HUMAN_RECORDED.iter()).copied().collect();
        for name in &names {
            columns.push(match *name {
                "seat_az" => sine(4.0, 1.0, 0.0),
                "L5S1_Fc" => sine(4.0, 200.0, 900.0),
                "L5S1_Fs" => sine(4.0, 50.0, 100.0),
                _ => sine(2.0, 0.1, 0.0),
            });
        }
        (Run { time, names, columns, l5s1_static: 900.0, seat_static_load: 570.0, feet_static_load: 170.0 }, s)
    }

    #[test]
    fn report_is_self_contained_html_with_three_plots_and_the_tables() {
        let (run, s) = synthetic_run();
        let wk = weight(Weighting::Wk, run.column("seat_az"), 1.0 / s.step);
        let a = assessment(&run, &s);
        // a 1 m/s² amplitude sine at 4 Hz: r.m.s. 0.707 times |Wk(4 Hz)| ≈ 1
        assert!((a.seat_z.rms - 0.707).abs() < 0.1, "a_wz {}", a.seat_z.rms);
        let html = report_html(&run, &wk, &a, &s).unwrap();
        assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
        assert_eq!(html.matches("<svg").count(), 3);
        for needle in ["A(8)", "VDV", "MTVV", "crest factor", "D<sub>z</sub>", "model L5/S1 force", "crossings"] {
            assert!(html.contains(needle), "missing {needle}");
        }
        // self-contained: nothing loaded from elsewhere
        assert!(!html.contains("src=\"http") && !html.contains("href=\"http") && !html.contains("<script"));
    }
}
