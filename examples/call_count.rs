//! A fixed number of call triples of SeatedHuman through the C API, for a deterministic count
//! of the instructions one costs (a timing on a shared machine drifts, an instruction count
//! does not):
//!
//! ```text
//! cargo build --release --example call_count
//! valgrind --tool=callgrind --callgrind-out-file=1k.out target/release/examples/call_count 1000
//! valgrind --tool=callgrind --callgrind-out-file=11k.out target/release/examples/call_count 11000
//! ```
//!
//! The difference of the two totals over 10 000 is the count per triple (instantiation and
//! initialisation cancel). A triple is what `fmi/call_1in_1out` of `benches/step.rs` times:
//! fmi2SetReal (seat_az) + fmi2DoStep (1 ms) + fmi2GetReal (L5S1_Fc); with a second argument
//! `all` it is `fmi/call_4in_14out` (all four inputs, all 14 outputs).
//!
//! It prints the wall time per triple of the loop alone (instantiation and initialisation
//! left out), which `scripts/bench.py` reads for its interleaved runs against the C floor.

use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::cosim::ValueReference;
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::ffi::CString;
use std::hint::black_box;
use std::time::Instant;

const ALL_INPUTS: [ValueReference; 4] = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ];
const ALL_OUTPUTS: [ValueReference; 14] = [
    vr::L3L4_FC, vr::L3L4_FS, vr::L4L5_FC, vr::L4L5_FS, vr::L5S1_FC, vr::L5S1_FS, vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX,
    vr::FEET_FZ, vr::HEAD_AX, vr::HEAD_AZ, vr::PELVIS_AZ, vr::TORSO_AZ,
];

fn main() {
    let mut args = std::env::args().skip(1);
    let triples: u64 = match args.next().map(|a| a.parse()) {
        None => 1000,
        Some(Ok(n)) => n,
        Some(Err(e)) => {
            eprintln!("call_count [N [all]]: N must be a whole number of call triples ({e})");
            std::process::exit(2);
        }
    };
    let (inputs, outputs): (&[ValueReference], &[ValueReference]) = match args.next().as_deref() {
        Some("all") => (&ALL_INPUTS, &ALL_OUTPUTS),
        _ => (&[vr::SEAT_AZ], &[vr::L5S1_FC]),
    };
    let (name, guid) = (CString::new("call_count").unwrap(), CString::new(GUID).unwrap());
    let comp = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), std::ptr::null(), fmi2False, fmi2False);
    assert!(!comp.is_null(), "fmi2Instantiate failed");
    assert_eq!(fmi2SetupExperiment(comp, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(comp), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(comp), fmi2Status::fmi2OK);
    let (mut u, mut y) = (vec![0.0; inputs.len()], vec![0.0; outputs.len()]);
    let mut time_s = 0.0;
    let started = Instant::now();
    for k in 0..triples {
        for (i, value) in u.iter_mut().enumerate() {
            *value = 0.05 * (((k + 7 * i as u64) % 23) as f64 - 11.0);
        }
        assert_eq!(fmi2SetReal(comp, inputs.as_ptr().cast(), inputs.len(), u.as_ptr()), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(comp, time_s, 1e-3, fmi2True), fmi2Status::fmi2OK);
        time_s += 1e-3;
        assert_eq!(fmi2GetReal(comp, outputs.as_ptr().cast(), outputs.len(), y.as_mut_ptr()), fmi2Status::fmi2OK);
        black_box(&y);
    }
    let per_triple_ns = started.elapsed().as_secs_f64() * 1e9 / triples.max(1) as f64;
    fmi2FreeInstance(comp);
    println!("{triples} call triples, {per_triple_ns:.2} ns each");
}
