//! `cargo xtask demo`: package the FMU and run it the way an importer does — unzip, load
//! `binaries/linux64/<id>.so` through the independent `fmi-rs` importer, instantiate with
//! the GUID of the packaged XML, step at 1 ms over 10 s with a seat excitation, record the
//! lumbar forces — then write `<target>/demo/demo.csv` and `demo.svg`. Then the occupant in
//! the vehicle: both packaged FMUs coupled over a road, assessed by ISO 2631, written to
//! `coupled.csv` and `report.html` (`crate::coupled_demo`).

use crate::model_description::ModelInfo;
use crate::workspace;
use fmi_rs::fmi2::log::DefaultLogger;
use fmi_rs::fmi2::types::fmi2Status;
use fmi_rs::fmi2::{CS, FMU2};
use plotters::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

const STEP: f64 = 1e-3;
const DURATION: f64 = 10.0;
/// Plot every 4th sample (4 ms): enough for the 20 Hz band, a smaller SVG.
const PLOT_EVERY: usize = 4;
/// Outputs recorded, in CSV column order.
const OUTPUTS: [&str; 10] = [
    "L3L4_Fc", "L3L4_Fs", "L4L5_Fc", "L4L5_Fs", "L5S1_Fc", "L5S1_Fs", "seat_Fz", "feet_Fz", "head_az",
    "pelvis_az",
];

/// Reproducible pseudo-random numbers (xorshift64*), uniform in (0, 1).
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        ((x >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// Second-order section (bilinear transform of a Butterworth low- or high-pass).
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    z: [f64; 2],
}

impl Biquad {
    fn new(cutoff_hz: f64, sample_hz: f64, high_pass: bool) -> Biquad {
        let k = (std::f64::consts::PI * cutoff_hz / sample_hz).tan();
        let q = std::f64::consts::FRAC_1_SQRT_2;
        let norm = 1.0 / (1.0 + k / q + k * k);
        let b = if high_pass {
            [norm, -2.0 * norm, norm]
        } else {
            let b0 = k * k * norm;
            [b0, 2.0 * b0, b0]
        };
        let a = [2.0 * (k * k - 1.0) * norm, (1.0 - k / q + k * k) * norm];
        Biquad { b, a, z: [0.0; 2] }
    }

    fn filter(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.z[0];
        self.z[0] = self.b[1] * x - self.a[0] * y + self.z[1];
        self.z[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// Seat excitation seat_az(t) at the communication points: random vibration band-limited
/// to 0.5–20 Hz, scaled to 1 m/s² rms, plus a 4 Hz burst of 2 m/s² amplitude (Hann
/// window) from 6 s to 8 s — 4 Hz is near the apparent-mass resonance of the seated body.
pub fn seat_excitation(n: usize) -> Vec<f64> {
    let fs = 1.0 / STEP;
    let mut rng = Rng(0x5EA7_ED00_u64 ^ 0x9E37_79B9_7F4A_7C15);
    let mut hp = [Biquad::new(0.5, fs, true), Biquad::new(0.5, fs, true)];
    let mut lp = [Biquad::new(20.0, fs, false), Biquad::new(20.0, fs, false)];
    let warmup = 5000;
    let mut noise: Vec<f64> = (0..n + warmup)
        .map(|_| {
            let mut x = rng.normal();
            for f in hp.iter_mut().chain(lp.iter_mut()) {
                x = f.filter(x);
            }
            x
        })
        .skip(warmup)
        .collect();
    let rms = (noise.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt();
    // fade in over the first 0.5 s so the model starts from rest smoothly
    for (i, x) in noise.iter_mut().enumerate() {
        let t = i as f64 * STEP;
        let fade = if t < 0.5 { 0.5 - 0.5 * (std::f64::consts::PI * t / 0.5).cos() } else { 1.0 };
        *x *= fade / rms;
        if (6.0..8.0).contains(&t) {
            let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * (t - 6.0) / 2.0).cos();
            *x += 2.0 * w * (2.0 * std::f64::consts::PI * 4.0 * t).sin();
        }
    }
    noise
}

fn check(status: fmi2Status, call: &str) -> crate::Result<()> {
    match status {
        fmi2Status::Ok | fmi2Status::Warning => Ok(()),
        other => Err(format!("{call} returned {other:?}")),
    }
}

pub fn run(fmu: Option<PathBuf>) -> crate::Result<()> {
    let started = std::time::Instant::now();
    let (fmu_path, vehicle_path) = match fmu {
        // the vehicle FMU is expected next to a given SeatedHuman FMU, as `cargo xtask fmu` lays them out
        Some(path) => {
            let vehicle = path.with_file_name("SeatVehicle.fmu");
            (path, vehicle)
        }
        None => {
            let fmus = crate::package::build_fmus_with(crate::package::Binaries::Host)?;
            let find = |id: &str| {
                fmus.iter().find(|f| f.info.model_identifier == id).map(|f| f.path.clone()).ok_or(format!("no {id} FMU was packaged"))
            };
            (find("SeatedHuman")?, find("SeatVehicle")?)
        }
    };
    let out_dir = workspace::target_dir().join("demo");
    human_alone(&fmu_path, &out_dir)?;
    if !vehicle_path.is_file() {
        return Err(format!("{} not found: the coupled demo needs it next to {}", vehicle_path.display(), fmu_path.display()));
    }
    crate::coupled_demo::run(&fmu_path, &vehicle_path, &out_dir)?;
    println!("demo finished in {:.1} s", started.elapsed().as_secs_f64());
    Ok(())
}

/// The SeatedHuman FMU alone under the synthetic seat excitation: demo.csv, demo.svg.
fn human_alone(fmu_path: &Path, out_dir: &Path) -> crate::Result<()> {
    let unzip_dir = out_dir.join("SeatedHuman");
    if unzip_dir.exists() {
        std::fs::remove_dir_all(&unzip_dir).map_err(|e| format!("cannot clear {}: {e}", unzip_dir.display()))?;
    }
    std::fs::create_dir_all(&unzip_dir).map_err(|e| format!("cannot create {}: {e}", unzip_dir.display()))?;
    fmi_rs::zip::extract_zip_archive(fmu_path, &unzip_dir)
        .map_err(|e| format!("cannot unzip {}: {e:?}", fmu_path.display()))?;
    // What the importer reads: the XML inside the archive.
    let info = ModelInfo::from_path(&unzip_dir.join("modelDescription.xml"))?;
    let (time, seat_az, outputs) = simulate(&unzip_dir, &info)?;

    let csv_path = out_dir.join("demo.csv");
    write_csv(&csv_path, &time, &seat_az, &outputs)?;
    let svg_path = out_dir.join("demo.svg");
    plot(&svg_path, &time, &seat_az, &outputs).map_err(|e| format!("plotting {}: {e}", svg_path.display()))?;

    let l5s1 = &outputs[OUTPUTS.iter().position(|n| *n == "L5S1_Fc").unwrap()];
    let static_part = l5s1[0];
    let dynamic: Vec<f64> = l5s1.iter().map(|x| x - static_part).collect();
    let rms = (dynamic.iter().map(|x| x * x).sum::<f64>() / dynamic.len() as f64).sqrt();
    let peak = l5s1.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = l5s1.iter().cloned().fold(f64::INFINITY, f64::min);
    let seat_rms = (seat_az.iter().map(|x| x * x).sum::<f64>() / seat_az.len() as f64).sqrt();
    println!("SeatedHuman demo: {DURATION} s at {} ms steps, seat_az rms {seat_rms:.3} m/s²", STEP * 1e3);
    println!("L5S1_Fc: static {static_part:.1} N, peak {peak:.1} N, minimum {min:.1} N, dynamic part rms {rms:.1} N");
    println!("wrote {}", csv_path.display());
    println!("wrote {}", svg_path.display());
    Ok(())
}

type Series = (Vec<f64>, Vec<f64>, Vec<Vec<f64>>);

fn simulate(unzip_dir: &Path, info: &ModelInfo) -> crate::Result<Series> {
    let instance: Arc<FMU2<CS>> = FMU2::<CS>::new(
        unzip_dir,
        &info.model_identifier,
        "demo",
        &info.guid,
        false,
        false,
        false,
        Arc::new(DefaultLogger::default()),
        true,
    )
    .map_err(|e| format!("cannot load and instantiate the FMU: {e:?}"))?;
    let seat_az_vr = info.value_reference("seat_az")?;
    let output_vrs = OUTPUTS.iter().map(|n| info.value_reference(n)).collect::<crate::Result<Vec<u32>>>()?;

    let n = (DURATION / STEP).round() as usize;
    let excitation = seat_excitation(n + 1);
    check(instance.setupExperiment(None, 0.0, Some(DURATION)), "fmi2SetupExperiment")?;
    check(instance.enterInitializationMode(), "fmi2EnterInitializationMode")?;
    check(instance.exitInitializationMode(), "fmi2ExitInitializationMode")?;

    let mut time = Vec::with_capacity(n + 1);
    let mut outputs = vec![Vec::with_capacity(n + 1); OUTPUTS.len()];
    let mut values = vec![0.0; OUTPUTS.len()];
    for (i, &u) in excitation.iter().enumerate() {
        let t = i as f64 * STEP;
        check(instance.setReal(&[seat_az_vr], &[u]), "fmi2SetReal")?;
        check(instance.getReal(&output_vrs, &mut values), "fmi2GetReal")?;
        time.push(t);
        for (series, v) in outputs.iter_mut().zip(&values) {
            series.push(*v);
        }
        if i < n {
            check(instance.doStep(t, STEP, 1), "fmi2DoStep")?;
        }
    }
    check(instance.terminate(), "fmi2Terminate")?;
    // dropping the last reference calls fmi2FreeInstance
    drop(instance);
    if let Some((name, _)) = OUTPUTS.iter().zip(&outputs).find(|(_, s)| s.iter().any(|x| !x.is_finite())) {
        return Err(format!("output {name} is not finite"));
    }
    Ok((time, excitation, outputs))
}

fn write_csv(path: &Path, time: &[f64], seat_az: &[f64], outputs: &[Vec<f64>]) -> crate::Result<()> {
    let err = |e: std::io::Error| format!("writing {}: {e}", path.display());
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(err)?);
    write!(w, "time,seat_az").map_err(err)?;
    for name in OUTPUTS {
        write!(w, ",{name}").map_err(err)?;
    }
    writeln!(w).map_err(err)?;
    for i in 0..time.len() {
        write!(w, "{:.3},{:.6}", time[i], seat_az[i]).map_err(err)?;
        for series in outputs {
            write!(w, ",{:.6}", series[i]).map_err(err)?;
        }
        writeln!(w).map_err(err)?;
    }
    w.flush().map_err(err)
}

pub(crate) fn range(series: &[&[f64]]) -> std::ops::Range<f64> {
    let lo = series.iter().flat_map(|s| s.iter()).cloned().fold(f64::INFINITY, f64::min);
    let hi = series.iter().flat_map(|s| s.iter()).cloned().fold(f64::NEG_INFINITY, f64::max);
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad)..(hi + pad)
}

fn plot(path: &Path, time: &[f64], seat_az: &[f64], outputs: &[Vec<f64>]) -> Result<(), Box<dyn std::error::Error>> {
    let series = |name: &str| &outputs[OUTPUTS.iter().position(|n| *n == name).unwrap()][..];
    let root = SVGBackend::new(path, (1100, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((3, 1));
    let t_end = *time.last().unwrap_or(&1.0);
    let panels: [(&str, &str, Vec<(&str, &[f64])>); 3] = [
        ("Seat excitation", "seat_az [m/s²]", vec![("seat_az", seat_az)]),
        (
            "Lumbar disc compression (total)",
            "force [N]",
            vec![("L3L4_Fc", series("L3L4_Fc")), ("L4L5_Fc", series("L4L5_Fc")), ("L5S1_Fc", series("L5S1_Fc"))],
        ),
        (
            "Lumbar disc shear (total)",
            "force [N]",
            vec![("L3L4_Fs", series("L3L4_Fs")), ("L4L5_Fs", series("L4L5_Fs")), ("L5S1_Fs", series("L5S1_Fs"))],
        ),
    ];
    let colors = [BLUE, RED, RGBColor(0, 140, 0)];
    for (area, (title, y_label, lines)) in areas.iter().zip(panels) {
        let slices: Vec<&[f64]> = lines.iter().map(|(_, s)| *s).collect();
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 24))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_end, range(&slices))?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .x_desc("time [s]")
            .y_desc(y_label)
            .draw()?;
        for (k, (name, values)) in lines.iter().enumerate() {
            let color = colors[k % colors.len()];
            chart
                .draw_series(LineSeries::new(
                    time.iter().cloned().zip(values.iter().cloned()).step_by(PLOT_EVERY),
                    color,
                ))?
                .label(*name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 15))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excitation_is_reproducible_and_about_one_rms() {
        let a = seat_excitation(10_001);
        let b = seat_excitation(10_001);
        assert_eq!(a, b);
        let rms_random: f64 = (a[1000..6000].iter().map(|x| x * x).sum::<f64>() / 5000.0).sqrt();
        assert!((0.7..1.3).contains(&rms_random), "rms {rms_random}");
        assert!(a.iter().all(|x| x.is_finite()));
        assert!(a[0].abs() < 1e-6);
    }
}
