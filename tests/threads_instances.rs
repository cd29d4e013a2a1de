//! Memory and threads through the C API: many instances alive at once, instances stepped
//! concurrently from threads (resident memory over many steps: `long_run_memory.rs`).
//!
//! Full sizes (1000 instances, 16 × 5000 steps) run on the packaged release binary
//! (`cargo xtask test`, see `packaged/mod.rs`) or with `cargo test --release`; a debug
//! `cargo test` alone runs reduced sizes.

mod common;
mod packaged;
#[path = "packaged/occupant.rs"]
mod occupant;

use common::Log;
use occupant::{input, INPUT_VRS, OUTPUT_VRS, STEP};
use seated_human::fmi::types::*;

use fmi2Status::*;

fn api() -> packaged::Api {
    static API: std::sync::OnceLock<packaged::Api> = std::sync::OnceLock::new();
    *API.get_or_init(|| packaged::Api::get("threads_instances"))
}

/// An initialized instance; `mass` makes instances differ.
fn initialized(log: &Log, mass: f64) -> fmi2Component {
    occupant::initialized(&api(), log, mass)
}

/// Steps an initialized instance `n` times; all outputs of every step, flattened.
fn ride(c: fmi2Component, seed: u64, n: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(n * OUTPUT_VRS.len());
    let mut y = [0.0; 14];
    for k in 0..n {
        let u = input(seed, k);
        assert_eq!((api().fmi2SetReal)(c, INPUT_VRS.as_ptr().cast(), 2, u.as_ptr()), fmi2OK);
        assert_eq!((api().fmi2DoStep)(c, k as f64 * STEP, STEP, fmi2True), fmi2OK);
        assert_eq!((api().fmi2GetReal)(c, OUTPUT_VRS.as_ptr().cast(), 14, y.as_mut_ptr()), fmi2OK);
        out.extend_from_slice(&y);
    }
    out
}

fn mass_of(i: usize) -> f64 {
    55.0 + (i % 4) as f64 * 10.0
}

#[test]
fn a_thousand_instances_alive_at_once_match_the_sequential_reference() {
    let count = api().size(1000, 40);
    let steps = 5;
    // Reference: one instance at a time, per distinct mass.
    let reference: Vec<Vec<f64>> = (0..4)
        .map(|i| {
            let log = Log::default();
            let c = initialized(&log, mass_of(i));
            let r = ride(c, 1, steps);
            (api().fmi2FreeInstance)(c);
            r
        })
        .collect();
    let log = Log::default();
    let instances: Vec<fmi2Component> = (0..count).map(|i| initialized(&log, mass_of(i))).collect();
    for (i, &c) in instances.iter().enumerate() {
        assert_eq!(ride(c, 1, steps), reference[i % 4], "instance {i} differs from the sequential run");
    }
    for c in instances {
        (api().fmi2FreeInstance)(c);
    }
    assert!(log.take().iter().all(|m| m.status == fmi2OK), "unexpected messages");
}

/// Sends a component pointer to another thread: the standard allows calling one instance
/// from any thread as long as calls to it do not overlap.
struct SendComponent(fmi2Component);
unsafe impl Send for SendComponent {}

#[test]
fn sixteen_instances_stepped_concurrently_are_bit_identical_to_sequential_runs() {
    let threads = 16;
    let steps = api().size(5000, 200);
    let sequential: Vec<Vec<f64>> = (0..threads)
        .map(|i| {
            let log = Log::default();
            let c = initialized(&log, mass_of(i));
            let r = ride(c, i as u64, steps);
            (api().fmi2FreeInstance)(c);
            r
        })
        .collect();
    // Each instance is created on the main thread and stepped on its own thread (as a
    // master with a thread pool does), all 16 at the same time.
    let log = Log::default();
    let components: Vec<SendComponent> = (0..threads).map(|i| SendComponent(initialized(&log, mass_of(i)))).collect();
    let barrier = std::sync::Arc::new(std::sync::Barrier::new(threads));
    let handles: Vec<_> = components
        .into_iter()
        .enumerate()
        .map(|(i, c)| {
            let barrier = barrier.clone();
            std::thread::spawn(move || {
                let c = c;
                barrier.wait();
                let r = ride(c.0, i as u64, steps);
                (api().fmi2FreeInstance)(c.0);
                r
            })
        })
        .collect();
    for (i, handle) in handles.into_iter().enumerate() {
        let concurrent = handle.join().expect("thread panicked");
        assert!(concurrent == sequential[i], "instance {i}: concurrent run differs from the sequential run");
    }
}
