//! Coupling error of the SeatedHuman–SeatVehicle co-simulation against the monolithic
//! reference of the same linear system (same road, end stops not reached), for
//! communication steps 0.1–10 ms. Set SEATED_HUMAN_COUPLING_TABLE=1 for the full table
//! over a longer run (printed; see docs/coupling.md).

use seated_human::studies::coupled::{cosimulate, cosimulate_with, monolithic, relative_rms_error, Trajectory};
use seated_human::models::seat_vehicle::SeatVehicleParameters;
use seated_human::models::seated_human::SeatedHumanParameters;

fn human() -> SeatedHumanParameters {
    SeatedHumanParameters { feet_on_seat: false, body_mass_kg: 82.0, body_height_m: 1.76, ..Default::default() }
}

/// Sub-sample the reference (taken at the finest step) at the co-simulation's points.
fn at_step(reference: &Trajectory, fine: f64, h: f64, name: &str) -> Vec<f64> {
    let every = (h / fine).round() as usize;
    reference.column(name).iter().step_by(every).copied().collect()
}

#[test]
fn coupling_error_is_first_order_in_the_communication_step() {
    let full = std::env::var_os("SEATED_HUMAN_COUPLING_TABLE").is_some();
    let stop = if full { 10.0 } else { 3.0 };
    let vehicle = SeatVehicleParameters::default();
    let fine = 1e-4;
    let reference = monolithic(&human(), &vehicle, fine, stop, fine).expect("monolithic reference");
    let steps: &[f64] = if full { &[1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2] } else { &[1e-4, 1e-3, 1e-2] };
    let signals = ["seat_az", "floor_az", "L5S1_Fc", "L5S1_Fs", "head_az"];
    println!("relative rms coupling error vs monolithic reference, class C road, 15 m/s, {stop} s");
    println!("step_ms {}", signals.join(" "));
    let mut errors = Vec::new();
    for &h in steps {
        let run = cosimulate(&human(), &vehicle, h, stop).expect("co-simulation");
        let e: Vec<f64> = signals.iter().map(|s| relative_rms_error(run.column(s), &at_step(&reference, fine, h, s))).collect();
        println!("{:7.1} {}", h * 1e3, e.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>().join(" "));
        errors.push(e);
    }
    let first = &errors[0];
    let last = errors.last().unwrap();
    // 0.1 ms: below 1 % on every signal; 10 ms: still below 50 %; error falls with the step
    for (i, s) in signals.iter().enumerate() {
        assert!(first[i] < 0.01, "{s}: {} at 0.1 ms", first[i]);
        assert!(last[i] < 0.5, "{s}: {} at 10 ms", last[i]);
        assert!(last[i] > 10.0 * first[i], "{s}: the error should grow with the step ({} vs {})", last[i], first[i]);
    }
}

#[test]
fn monolithic_reference_is_converged_in_its_internal_step() {
    let vehicle = SeatVehicleParameters::default();
    let a = monolithic(&human(), &vehicle, 1e-3, 1.0, 1e-4).unwrap();
    let b = monolithic(&human(), &vehicle, 1e-3, 1.0, 5e-5).unwrap();
    for s in ["seat_az", "L5S1_Fc"] {
        let e = relative_rms_error(a.column(s), b.column(s));
        println!("reference {s}: dt 0.1 ms vs 0.05 ms: {e:.2e}");
        assert!(e < 1e-3, "{s}: {e}");
    }
}

#[test]
fn input_extrapolation_is_more_accurate_at_small_steps_and_unstable_at_large_ones() {
    let full = std::env::var_os("SEATED_HUMAN_COUPLING_TABLE").is_some();
    let stop = if full { 10.0 } else { 2.0 };
    let vehicle = SeatVehicleParameters::default();
    let fine = 1e-4;
    let reference = monolithic(&human(), &vehicle, fine, stop, fine).unwrap();
    let steps: &[f64] = if full { &[1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2] } else { &[1e-3, 1e-2] };
    let signals = ["seat_az", "floor_az", "L5S1_Fc", "L5S1_Fs", "head_az"];
    println!("with first input derivatives (linear extrapolation of the last two exchanged values), {stop} s");
    println!("step_ms {}", signals.join(" "));
    let mut errors = Vec::new();
    for &h in steps {
        let e: Vec<f64> = match cosimulate_with(&human(), &vehicle, h, stop, true) {
            Ok(run) => signals.iter().map(|s| relative_rms_error(run.column(s), &at_step(&reference, fine, h, s))).collect(),
            Err(_) => vec![f64::INFINITY; signals.len()],
        };
        println!("{:7.1} {}", h * 1e3, e.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>().join(" "));
        errors.push((h, e));
    }
    let at = |h: f64| &errors.iter().find(|(s, _)| (*s - h).abs() < 1e-12).unwrap().1;
    for (i, s) in signals.iter().enumerate() {
        assert!(at(1e-3)[i] < 2e-3, "{s}: {} at 1 ms with extrapolation", at(1e-3)[i]);
        // the extrapolated explicit coupling loses stability at 10 ms (docs/coupling.md)
        assert!(!(at(1e-2)[i] < 1.0), "{s}: expected the 10 ms extrapolated run to be unstable");
    }
}
