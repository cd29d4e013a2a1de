//! Speed of one communication step and its floor (`cargo bench --bench step`).
//!
//! - `fmi/call_1in_1out`, `fmi/call_4in_14out` (and `…_tissue_law`): fmi2SetReal (seat_az;
//!   or all 4 inputs) + fmi2DoStep (1 ms) + fmi2GetReal (L5S1_Fc; or all 14 outputs): the
//!   call triple of a master, with outputs computed per row when read;
//! - `fmi/retune_stiffness`: a tunable stiffness set in step mode, then one step;
//!   `fmi/retune_damping_ratio` the same for a damping ratio (the stiffness unchanged: the
//!   undamped modes are kept);
//! - `fmi/doStep_1ms`: fmi2SetReal (2 inputs) + fmi2DoStep (1 ms) + fmi2GetReal (all 14
//!   outputs) through the exported C functions;
//! - `fmi/doStep_1ms_tissue_law`: the same with `pelvis_tissue_softening` = 150 1/m (the
//!   nonlinear tissue: predictor–corrector sub-step);
//! - `simulator/step_and_outputs`: the same step on the Rust simulator, without the FMI layer;
//! - `floor/matvec`: the dense products one step needs, as bare nalgebra gemv of the same
//!   sizes: Φ (56×56)·x + Γ₀ (56×4)·u + C (14×56)·x + D (14×4)·u = 4200 multiply-adds;
//! - `frf/200_frequencies`: the four seated-body frequency responses at 200 frequencies;
//! - `calibration_frf/{second_order,hessenberg_sweep}/{N}`: the calibration's FRF of three
//!   outputs to the seat input at N frequencies (N = 8, 16, 64: a record's bands; 1600: a
//!   64 s record's bins up to 25 Hz) by the per-frequency second-order solve and by one
//!   Hessenberg reduction ([`FrequencySweep`]); `floor/lu_per_frequency`, the state space's
//!   own LU per frequency, is what both improve on.
//!
//! `fmu-tests/.venv/bin/python scripts/bench.py` runs this and prints ns per step, real-time
//! factor, the ratios to the C floor it builds and runs, and the calibration's time.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{DMatrix, DVector};
use seated_human::cosim::ValueReference;
use seated_human::analysis::frf::{frequency_responses, log_grid, seated_body_frf_specs};
use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use seated_human::models::seated_human::{SeatedHuman, SeatedHumanParameters};
use seated_human::calibration::model::second_order_frf;
use seated_human::numerics::discretisation::{discretise, Simulator};
use seated_human::numerics::frequency_sweep::FrequencySweep;
use std::ffi::CString;
use std::hint::black_box;

const OUTPUT_VRS: [ValueReference; 14] = [
    vr::L3L4_FC, vr::L3L4_FS, vr::L4L5_FC, vr::L4L5_FS, vr::L5S1_FC, vr::L5S1_FS, vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX,
    vr::FEET_FZ, vr::HEAD_AX, vr::HEAD_AZ, vr::PELVIS_AZ, vr::TORSO_AZ,
];

/// An initialised SeatedHuman instance, optionally with the pelvis tissue softening [1/m].
fn instance(tissue_softening: Option<f64>) -> fmi2Component {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(GUID).unwrap();
    let comp = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), std::ptr::null(), fmi2False, fmi2False);
    assert!(!comp.is_null());
    if let Some(beta) = tissue_softening {
        assert_eq!(fmi2SetReal(comp, &vr::PELVIS_TISSUE_SOFTENING.get(), 1, &beta), fmi2Status::fmi2OK);
    }
    assert_eq!(fmi2SetupExperiment(comp, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(comp), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(comp), fmi2Status::fmi2OK);
    comp
}

/// fmi2SetReal (seat_ax, seat_az of the call count `k`) + fmi2DoStep (1 ms) + fmi2GetReal
/// (all outputs) on `comp`, which is freed afterwards.
fn bench_do_step(c: &mut Criterion, id: &str, comp: fmi2Component, k: &mut u64, seat_az: fn(u64) -> f64) {
    let inputs = [vr::SEAT_AX, vr::SEAT_AZ];
    let mut t = 0.0;
    let mut y = [0.0; 14];
    c.bench_function(id, |b| {
        b.iter(|| {
            *k += 1;
            let u = [0.1 * ((*k % 17) as f64 - 8.0), seat_az(*k)];
            fmi2SetReal(comp, inputs.as_ptr().cast(), 2, u.as_ptr());
            fmi2DoStep(comp, t, 1e-3, fmi2True);
            t += 1e-3;
            fmi2GetReal(comp, OUTPUT_VRS.as_ptr().cast(), 14, y.as_mut_ptr());
            black_box(&y);
        })
    });
    fmi2FreeInstance(comp);
}

/// The call triple of a master that exchanges little: fmi2SetReal (`inputs`) + fmi2DoStep
/// (1 ms) + fmi2GetReal (`outputs`), on `comp`, which is freed afterwards.
fn bench_call_triple(c: &mut Criterion, id: &str, comp: fmi2Component, inputs: &[ValueReference], outputs: &[ValueReference]) {
    let (mut t, mut k) = (0.0, 0u64);
    let mut u = vec![0.0; inputs.len()];
    let mut y = vec![0.0; outputs.len()];
    c.bench_function(id, |b| {
        b.iter(|| {
            k += 1;
            for (i, value) in u.iter_mut().enumerate() {
                *value = 0.05 * (((k + 7 * i as u64) % 23) as f64 - 11.0);
            }
            fmi2SetReal(comp, inputs.as_ptr().cast(), inputs.len(), u.as_ptr());
            fmi2DoStep(comp, t, 1e-3, fmi2True);
            t += 1e-3;
            fmi2GetReal(comp, outputs.as_ptr().cast(), outputs.len(), y.as_mut_ptr());
            black_box(&y);
        })
    });
    fmi2FreeInstance(comp);
}

/// A retune: a new value of the tunable parameter `reference` (alternating ±1 %) set in
/// step mode, then one step (the model rebuilt from the changed parameter).
fn bench_retune(c: &mut Criterion, name: &str, reference: ValueReference) {
    let comp = instance(None);
    let mut start = 0.0;
    fmi2GetReal(comp, &reference.get(), 1, &mut start);
    let (mut t, mut k) = (0.0, 0u64);
    c.bench_function(name, |b| {
        b.iter(|| {
            k += 1;
            let value = start * if k % 2 == 0 { 1.01 } else { 0.99 };
            assert_eq!(fmi2SetReal(comp, &reference.get(), 1, &value), fmi2Status::fmi2OK);
            fmi2DoStep(comp, t, 1e-3, fmi2True);
            t += 1e-3;
        })
    });
    fmi2FreeInstance(comp);
}

fn bench(c: &mut Criterion) {
    let all_inputs = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ];
    bench_call_triple(c, "fmi/call_1in_1out", instance(None), &[vr::SEAT_AZ], &[vr::L5S1_FC]);
    bench_call_triple(c, "fmi/call_4in_14out", instance(None), &all_inputs, &OUTPUT_VRS);
    bench_call_triple(c, "fmi/call_1in_1out_tissue_law", instance(Some(150.0)), &[vr::SEAT_AZ], &[vr::L5S1_FC]);
    bench_call_triple(c, "fmi/call_4in_14out_tissue_law", instance(Some(150.0)), &all_inputs, &OUTPUT_VRS);
    bench_retune(c, "fmi/retune_stiffness", vr::PELVIS_SEAT_AXIAL_STIFFNESS);
    // A damping ratio leaves the stiffness as it was: the undamped modes are kept.
    bench_retune(c, "fmi/retune_damping_ratio", vr::DAMPING_RATIO_MODE3);
    let mut k = 0u64;
    bench_do_step(c, "fmi/doStep_1ms", instance(None), &mut k, |k| 0.05 * ((k % 23) as f64 - 11.0));
    // The same with the amplitude-dependent pelvis tissue (nonlinear: one 1 ms sub-step with
    // predictor and corrector passes instead of the exact linear step).
    bench_do_step(c, "fmi/doStep_1ms_tissue_law", instance(Some(150.0)), &mut k, |k| 2.0 * ((k % 23) as f64 - 11.0) / 11.0);

    let model = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
    let ss = model.linear.state_space.clone();
    let mut simulator = Simulator::new(ss.clone()).unwrap();
    let mut out = [0.0; 14];
    let mut j = 0u64;
    c.bench_function("simulator/step_and_outputs", |b| {
        b.iter(|| {
            j += 1;
            let u = [0.1 * ((j % 17) as f64 - 8.0), 0.05 * ((j % 23) as f64 - 11.0), 0.0, 0.0];
            simulator.step_zero_order_hold(&u, 1e-3).unwrap();
            simulator.output_into(&u, &mut out).unwrap();
            black_box(&out);
        })
    });

    let d = discretise(&ss.a, &ss.b, 1e-3).unwrap();
    let (phi, gamma, cm, dm): (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) = (d.phi, d.gamma0, ss.c.clone(), ss.d.clone());
    let mut x = DVector::from_fn(phi.nrows(), |i, _| 1e-3 * i as f64);
    let mut x_next = DVector::zeros(phi.nrows());
    let u = DVector::from_vec(vec![0.1, -0.2, 0.1, -0.2]);
    let mut yv = DVector::zeros(cm.nrows());
    c.bench_function("floor/matvec", |b| {
        b.iter(|| {
            x_next.gemv(1.0, &phi, &x, 0.0);
            x_next.gemv(1.0, &gamma, &u, 1.0);
            std::mem::swap(&mut x, &mut x_next);
            yv.gemv(1.0, &cm, &x, 0.0);
            yv.gemv(1.0, &dm, &u, 1.0);
            black_box(&yv);
        })
    });

    let specs = seated_body_frf_specs(true);
    let grid = log_grid(0.1, 50.0, 200).unwrap();
    c.bench_function("frf/200_frequencies", |b| b.iter(|| black_box(frequency_responses(&ss, &specs, &grid).unwrap())));

    let outputs = ["seat_Fz", "head_az", "L5S1_Fc"].map(|n| ss.output_index(n).unwrap());
    let seat = [ss.input_index("seat_az").unwrap()];
    for n in [8usize, 16, 64, 1600] {
        let freqs: Vec<f64> = (1..=n).map(|k| k as f64 * 25.0 / n as f64).collect();
        c.bench_function(&format!("calibration_frf/second_order/{n}"), |b| {
            b.iter(|| black_box(second_order_frf(&model, &outputs, &seat, &freqs).unwrap()))
        });
        c.bench_function(&format!("calibration_frf/hessenberg_sweep/{n}"), |b| {
            b.iter(|| {
                black_box(FrequencySweep::new(&ss, &outputs, &seat).unwrap().responses(&freqs).unwrap())
            })
        });
        c.bench_function(&format!("floor/lu_per_frequency/{n}"), |b| {
            b.iter(|| black_box(freqs.iter().map(|&f| ss.frequency_response(f).unwrap()).collect::<Vec<_>>()))
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_secs(1)).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
