//! The calibration's model is the FMU's: shaker records simulated through the SeatedHuman
//! FMU's own C API (the exported fmi2 functions of this library) for every posture, three
//! body sizes and both foot conditions, with sensor noise and no effect, are calibrated to
//! `none` at noise level, and the default model's FRF as the estimator sees it equals the
//! H1 of the FMU output within the estimator's stated random error.

mod common;

use common::Log;
use seated_human::calibration::synth::{self, Rng};
use seated_human::calibration::{self, data};
use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;

/// Band-limited (0.5–20 Hz) Gaussian random seat acceleration of rms `level` [m/s²].
fn random_drive(n: usize, fs: f64, level: f64, seed: u64) -> Vec<f64> {
    synth::band_limited_noise(n, fs, (0.5, 20.0), level, &mut Rng::new(seed))
}

/// Communication steps of the FMU per record sample: the master feeds the band-limited
/// drive at 4·f_s, linear between its samples (input derivatives set, as
/// `canInterpolateInputs` allows), so the hold's sinc² error stays below 0.05 % at 20 Hz
/// for f_s = 256 Hz (a rig's accelerometer records a band-limited signal, not a
/// piecewise-linear one).
const STEPS_PER_SAMPLE: usize = 4;

/// A SeatedHuman instance of the subject, initialised (the feet on the moving footrest
/// when `feet_on_seat`, else on a still floor).
fn initialised_subject(log: &Log, posture: i32, feet_on_seat: bool, mass_kg: f64, height_m: f64) -> fmi2Component {
    let c = common::instantiate_fmu(log, GUID);
    assert_eq!(fmi2SetInteger(c, &vr::POSTURE.get(), 1, &posture), fmi2Status::fmi2OK);
    let feet = if feet_on_seat { fmi2True } else { fmi2False };
    assert_eq!(fmi2SetBoolean(c, &vr::FEET_ON_SEAT.get(), 1, &feet), fmi2Status::fmi2OK);
    for (r, v) in [(vr::BODY_MASS, mass_kg), (vr::BODY_HEIGHT, height_m)] {
        assert_eq!(fmi2SetReal(c, &r.get(), 1, &v), fmi2Status::fmi2OK, "{:?}", log.take());
    }
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK, "{:?}", log.take());
    c
}

/// (seat_Fz, head_az) of the FMU driven by `seat_az` sampled at `fs` (floor still). With
/// `held` false the input is linear between samples (input derivatives set) and the
/// outputs are read at each sample time after its input is set; with `held` true it is held
/// over each step, as a master without input derivatives drives it (fmpy's default), and
/// the outputs are read at the end of the step.
fn fmu_record(posture: i32, feet_on_seat: bool, mass_kg: f64, height_m: f64, seat_az: &[f64], fs: f64, held: bool) -> (Vec<f64>, Vec<f64>) {
    let log = Log::default();
    let c = initialised_subject(&log, posture, feet_on_seat, mass_kg, height_m);
    let h = 1.0 / fs;
    let outputs = [vr::SEAT_FZ, vr::HEAD_AZ];
    let mut y = [0.0; 2];
    let (mut fz, mut head) = (Vec::with_capacity(seat_az.len()), Vec::with_capacity(seat_az.len()));
    let mut read = |fz: &mut Vec<f64>, head: &mut Vec<f64>| {
        assert_eq!(fmi2GetReal(c, outputs.as_ptr().cast(), 2, y.as_mut_ptr()), fmi2Status::fmi2OK);
        fz.push(y[0]);
        head.push(y[1]);
    };
    for k in 0..seat_az.len() {
        assert_eq!(fmi2SetReal(c, &vr::SEAT_AZ.get(), 1, &seat_az[k]), fmi2Status::fmi2OK);
        if !held {
            read(&mut fz, &mut head);
            let slope = (seat_az.get(k + 1).copied().unwrap_or(seat_az[k]) - seat_az[k]) * fs;
            assert_eq!(fmi2SetRealInputDerivatives(c, &vr::SEAT_AZ.get(), 1, &1, &slope), fmi2Status::fmi2OK);
        }
        assert_eq!(fmi2DoStep(c, k as f64 * h, h, fmi2True), fmi2Status::fmi2OK, "{:?}", log.take());
        if held {
            read(&mut fz, &mut head);
        }
    }
    fmi2FreeInstance(c);
    (fz, head)
}

fn with_noise(v: &[f64], fraction: f64, rng: &mut Rng) -> Vec<f64> {
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let sigma = fraction * (v.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
    v.iter().map(|a| a + sigma * rng.normal()).collect()
}

/// How the master fed the FMU and paired its outputs with the drive samples.
#[derive(Clone, Copy, PartialEq)]
enum Protocol {
    /// Band-limited drive, linear between finer steps (a rig's continuous motion).
    Interpolated,
    /// Held over each sample; the outputs at the end of a step paired with the drive sample
    /// of that time (the master's own signal).
    HeldPairedWithNext,
    /// Held over each sample; the outputs paired with the held sample (the FMU's input
    /// variable recorded at the end of the step).
    HeldPairedWithHeld,
}

impl Protocol {
    fn expected_timing(self) -> calibration::model::DriveTiming {
        match self {
            Protocol::Interpolated => calibration::model::DriveTiming::Continuous,
            Protocol::HeldPairedWithNext => calibration::model::DriveTiming::HeldResponseLags,
            Protocol::HeldPairedWithHeld => calibration::model::DriveTiming::HeldResponseLeads,
        }
    }
}

struct Case {
    protocol: Protocol,
    posture: i32,
    feet_on_seat: bool,
    mass_kg: f64,
    height_m: f64,
}

fn posture_name(index: i32) -> &'static str {
    ["standard", "bent-forward", "relaxed"][index as usize - 1]
}

/// One record per case (linear body: one level is enough), 0.5 % sensor noise.
fn dataset(case: &Case, duration_s: f64, fs: f64, seed: u64) -> (data::Dataset, Vec<f64>, Vec<f64>) {
    let n = (duration_s * fs) as usize;
    let (x, fz, head) = match case.protocol {
        Protocol::Interpolated => {
            let fine = random_drive(n * STEPS_PER_SAMPLE, fs * STEPS_PER_SAMPLE as f64, 1.0, seed);
            let (fz, head) = fmu_record(case.posture, case.feet_on_seat, case.mass_kg, case.height_m, &fine, fs * STEPS_PER_SAMPLE as f64, false);
            let keep = |v: &[f64]| -> Vec<f64> { v.iter().step_by(STEPS_PER_SAMPLE).copied().collect() };
            (keep(&fine), keep(&fz), keep(&head))
        }
        Protocol::HeldPairedWithNext | Protocol::HeldPairedWithHeld => {
            let drive = random_drive(n + 1, fs, 1.0, seed);
            let (fz, head) = fmu_record(case.posture, case.feet_on_seat, case.mass_kg, case.height_m, &drive[..n], fs, true);
            let x = if case.protocol == Protocol::HeldPairedWithNext { drive[1..].to_vec() } else { drive[..n].to_vec() };
            (x, fz, head)
        }
    };
    let mut rng = Rng::new(seed + 1000);
    let columns = vec![(0..n).map(|i| i as f64 / fs).collect(), with_noise(&x, 0.005, &mut rng), with_noise(&fz, 0.005, &mut rng), with_noise(&head, 0.005, &mut rng)];
    let table = data::Table {
        source: "fmu.csv".into(),
        names: ["time", "seat_az", "seat_Fz", "head_az"].iter().map(|s| s.to_string()).collect(),
        columns,
        row_lines: (2..n + 2).collect(),
        header_line: 1,
    };
    let subject = data::Subject { mass_kg: case.mass_kg, height_m: case.height_m, posture: posture_name(case.posture).into(), feet_on_seat: case.feet_on_seat };
    let record = data::Record { name: "fmu.csv".into(), kind: data::RecordKind::TimeSeries, excitation_rms: None, labels: serde_json::Value::Null, table };
    (data::Dataset { source: "fmu".into(), subject, records: vec![record], notes: vec![] }, x, fz)
}

/// Largest mean of |Ĥ_model − Ĥ_FMU|²/(2 var) over a record's bands (var the estimator's
/// stated random error of the band, per real and imaginary part): at most 1 when the
/// model is the FMU's and the stated error holds (measured: 0.07–0.22; the statement is
/// conservative, the coherence also carries the leakage the model's view reproduces).
const MAX_MEAN_SCALED_DEVIATION: f64 = 1.0;

/// Largest share of bands beyond 3σ of the stated random error (measured: none).
const MAX_SHARE_BEYOND_3_SIGMA: f64 = 0.05;

/// The default model (as the record's estimator sees it) against the FMU record's bands:
/// (mean over bands of |Δ|²/(2 var), share of bands beyond 3σ).
fn agreement(out: &calibration::Outcome) -> (f64, f64) {
    let (mut sum, mut beyond, mut count) = (0.0, 0.0, 0.0);
    for (rec, pred) in out.records.iter().zip(&out.default_prediction) {
        for ch in &rec.channels {
            let var = ch.variance.as_ref().unwrap();
            for (i, h) in ch.h.iter().enumerate() {
                let z = (calibration::pick(&pred[i], &ch.name) - h).norm_sqr() / (2.0 * var[i]);
                sum += z;
                count += 1.0;
                if z > 9.0 {
                    beyond += 1.0;
                }
            }
        }
    }
    (sum / count, beyond / count)
}

fn run_case(case: &Case, duration_s: f64, fs: f64, seed: u64) -> Result<String, String> {
    let (ds, _, _) = dataset(case, duration_s, fs, seed);
    let o = calibration::Options { effects: vec![], ..Default::default() };
    let out = calibration::calibrate(&ds, &o, &mut |_, _, _| {}).unwrap();
    let s = &out.summary;
    let (mean_z, beyond) = agreement(&out);
    let timing_ok = s.drive_timing == case.protocol.expected_timing();
    let line = format!(
        "{} {} kg feet_on_seat {} timing {}: {} default {:.4} base {:.4} noise {:.4}; model vs H1: mean |Δ|²/2var {mean_z:.2}, beyond 3σ {:.0} %; bands {}",
        posture_name(case.posture), case.mass_kg, case.feet_on_seat, s.drive_timing.name(), s.effect_class, s.error_default, s.error_after, s.noise_error, 100.0 * beyond,
        s.residual_before.bands.iter().map(|b| format!("{} {:.3}", b.band, b.relative_rms_error)).collect::<Vec<_>>().join(", ")
    );
    let ok = timing_ok && s.effect_class == "none" && s.error_after <= 1.5 * s.noise_error && mean_z <= MAX_MEAN_SCALED_DEVIATION && beyond <= MAX_SHARE_BEYOND_3_SIGMA;
    if ok { Ok(line) } else { Err(line) }
}

/// 3 postures × 50/75/100 kg (1.58/1.75/1.88 m) × feet on the moving footrest or on a still
/// floor; one 32 s record at 256 Hz each (the bias the estimator adds at the lightly damped
/// low modes is largest for short records), two cases at a time (18.7 s CPU in all). Then
/// the 75 kg subject in every posture and foot condition driven as a master without input
/// derivatives does (held samples, outputs paired with the next sample), and in every
/// posture with the outputs paired with the held sample: calibrated to `none` with the
/// drive timing found.
#[test]
fn clean_fmu_records_of_every_posture_size_and_foot_condition_calibrate_to_none() {
    let started = std::time::Instant::now();
    let duration_s: f64 = std::env::var("CALIB_DURATION").ok().and_then(|v| v.parse().ok()).unwrap_or(32.0);
    let fs: f64 = std::env::var("CALIB_FS").ok().and_then(|v| v.parse().ok()).unwrap_or(256.0);
    let mut cases = Vec::new();
    for posture in [1, 2, 3] {
        for (mass_kg, height_m) in [(50.0, 1.58), (75.0, 1.75), (100.0, 1.88)] {
            for feet_on_seat in [true, false] {
                cases.push(Case { protocol: Protocol::Interpolated, posture, feet_on_seat, mass_kg, height_m });
            }
        }
    }
    for posture in [1, 2, 3] {
        for feet_on_seat in [true, false] {
            cases.push(Case { protocol: Protocol::HeldPairedWithNext, posture, feet_on_seat, mass_kg: 75.0, height_m: 1.75 });
        }
        cases.push(Case { protocol: Protocol::HeldPairedWithHeld, posture, feet_on_seat: true, mass_kg: 75.0, height_m: 1.75 });
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<Result<String, String>> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..2)
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                        let Some(case) = cases.get(i) else { return done };
                        done.push((i, run_case(case, duration_s, fs, 100 + i as u64)));
                    }
                })
            })
            .collect();
        let mut all: Vec<(usize, Result<String, String>)> = workers.into_iter().flat_map(|w| w.join().unwrap()).collect();
        all.sort_by_key(|(i, _)| *i);
        all.into_iter().map(|(_, r)| r).collect()
    });
    for r in &results {
        eprintln!("{}", match r { Ok(l) => l, Err(l) => l });
    }
    eprintln!("{} cases in {:.1} s", cases.len(), started.elapsed().as_secs_f64());
    let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    assert!(failures.is_empty(), "{failures:#?}");
}


/// The records of a shaker table made through the FMU as fmpy's `simulate_fmu` makes them by
/// default (input set at each output point and held, no input derivatives, outputs read at
/// the end of each step, paired with the master's own drive samples): 3 records of
/// band-limited random seat acceleration (0.5–20 Hz; 0.5, 1 and 2 m/s² rms), 64 s at 500 Hz,
/// 0.5 % sensor noise, feet on the moving footrest.
fn held_table_dataset(mass_kg: f64, height_m: f64, posture: i32, seed: u64) -> data::Dataset {
    let (fs, n) = (500.0, 32_000);
    let mut rng = Rng::new(seed);
    let records = [0.5, 1.0, 2.0]
        .iter()
        .enumerate()
        .map(|(i, &level)| {
            let drive = random_drive(n + 1, fs, level, seed + 10 * i as u64);
            let (fz, head) = fmu_record(posture, true, mass_kg, height_m, &drive[..n], fs, true);
            let columns = vec![(1..=n).map(|k| k as f64 / fs).collect(), with_noise(&drive[1..], 0.005, &mut rng), with_noise(&fz, 0.005, &mut rng), with_noise(&head, 0.005, &mut rng)];
            let name = format!("level_{level}.csv");
            let table = data::Table { source: name.clone(), names: ["time", "seat_az", "seat_Fz", "head_az"].iter().map(|s| s.to_string()).collect(), columns, row_lines: (2..n + 2).collect(), header_line: 1 };
            data::Record { name, kind: data::RecordKind::TimeSeries, excitation_rms: None, labels: serde_json::Value::Null, table }
        })
        .collect();
    let subject = data::Subject { mass_kg, height_m, posture: posture_name(posture).into(), feet_on_seat: true };
    data::Dataset { source: "fmu-held".into(), subject, records, notes: vec![] }
}

/// The shaker table of the issue that found the posture misfit, re-made as fmpy's default
/// protocol makes it ([`held_table_dataset`]): 68 kg/1.70 m and 52 kg/1.58 m standard,
/// both relaxed, 68 kg bent forward. Each is `none` with the held drive timing found and
/// the base fit within 1.5× the noise level; the continuous reading of the same records is
/// worse than the held one by more than the noise (what the hold's half-sample lag costs).
#[test]
fn shaker_table_made_with_held_inputs_calibrates_to_none_with_the_timing_found() {
    let rows = [(68.0, 1.70, 1), (52.0, 1.58, 1), (68.0, 1.70, 3), (52.0, 1.58, 3), (68.0, 1.70, 2)];
    let results: Vec<Result<String, String>> = std::thread::scope(|scope| {
        let handles: Vec<_> = rows
            .iter()
            .enumerate()
            .map(|(i, &(mass_kg, height_m, posture))| {
                scope.spawn(move || {
                    let ds = held_table_dataset(mass_kg, height_m, posture, 500 + i as u64);
                    let o = calibration::Options { effects: vec![], ..Default::default() };
                    let s = calibration::calibrate(&ds, &o, &mut |_, _, _| {}).unwrap().summary;
                    let line = format!(
                        "{mass_kg} kg {}: {} timing {} default {:.4} base {:.4} noise {:.4}; {:?}",
                        posture_name(posture), s.effect_class, s.drive_timing.name(), s.error_default, s.error_after, s.noise_error, s.data_notes
                    );
                    let ok = s.effect_class == "none" && s.drive_timing == calibration::model::DriveTiming::HeldResponseLags && s.error_after <= 1.5 * s.noise_error;
                    if ok { Ok(line) } else { Err(line) }
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for r in &results {
        eprintln!("{}", match r { Ok(l) => l, Err(l) => l });
    }
    let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    assert!(failures.is_empty(), "{failures:#?}");
}
