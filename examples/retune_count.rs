//! A fixed number of retunes of SeatedHuman through the C API, for a deterministic count of
//! the instructions a retune costs (a timing on a shared machine drifts, an instruction count
//! does not):
//!
//! ```text
//! cargo build --release --example retune_count
//! valgrind --tool=callgrind --callgrind-out-file=10.out target/release/examples/retune_count 10
//! valgrind --tool=callgrind --callgrind-out-file=60.out target/release/examples/retune_count 60
//! ```
//!
//! The difference of the two totals over 50 is the count per retune (instantiation and
//! initialisation cancel). A retune is what `fmi/retune_stiffness` of `benches/step.rs`
//! times: `pelvis_seat_axial_stiffness` set in step mode (alternating ±1 %), then one 1 ms
//! step; with a second argument `damping` it is `damping_ratio_mode3`, as
//! `fmi/retune_damping_ratio` times.
//!
//! It prints the wall time per retune of the loop alone (instantiation and initialisation
//! left out), which `scripts/bench.py` reads for its interleaved runs.

use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::ffi::CString;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let retunes: usize = match args.next().map(|a| a.parse()) {
        None => 50,
        Some(Ok(n)) => n,
        Some(Err(e)) => {
            eprintln!("retune_count [N [damping]]: N must be a whole number of retunes ({e})");
            std::process::exit(2);
        }
    };
    let reference = match args.next().as_deref() {
        Some("damping") => vr::DAMPING_RATIO_MODE3.get(),
        _ => vr::PELVIS_SEAT_AXIAL_STIFFNESS.get(),
    };
    let (name, guid) = (CString::new("retune_count").unwrap(), CString::new(GUID).unwrap());
    let comp = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), std::ptr::null(), fmi2False, fmi2False);
    assert!(!comp.is_null(), "fmi2Instantiate failed");
    assert_eq!(fmi2SetupExperiment(comp, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(comp), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(comp), fmi2Status::fmi2OK);
    let mut start = 0.0;
    assert_eq!(fmi2GetReal(comp, &reference, 1, &mut start), fmi2Status::fmi2OK);
    let mut time_s = 0.0;
    let started = Instant::now();
    for k in 0..retunes {
        let value = start * if k % 2 == 0 { 1.01 } else { 0.99 };
        assert_eq!(fmi2SetReal(comp, &reference, 1, &value), fmi2Status::fmi2OK, "retune {k}");
        assert_eq!(fmi2DoStep(comp, time_s, 1e-3, fmi2True), fmi2Status::fmi2OK, "step {k}");
        time_s += 1e-3;
    }
    let per_retune_us = started.elapsed().as_secs_f64() * 1e6 / retunes.max(1) as f64;
    fmi2FreeInstance(comp);
    println!("{retunes} retunes, {per_retune_us:.2} µs each");
}
