//! Resident memory stays flat over many doSteps (its own test binary: the RSS of the
//! process must not be disturbed by other tests running in parallel).
//!
//! 10⁶ steps on the packaged release binary (`cargo xtask test`) or with
//! `cargo test --release`; 2·10⁴ in a debug `cargo test` alone. 10⁷ steps (≈ 30 s):
//! `SEATED_HUMAN_FMU=<target>/fmu/SeatedHuman.fmu RSS_STEPS=10000000 cargo test --test long_run_memory -- --nocapture`.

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
    *API.get_or_init(|| packaged::Api::get("long_run_memory"))
}

/// An initialized instance; `mass` makes instances differ.
fn initialized(log: &Log, mass: f64) -> fmi2Component {
    occupant::initialized(&api(), log, mass)
}

/// Resident set size in bytes, from /proc/self/statm (Linux).
fn rss_bytes() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) };
    Some(pages * page as u64)
}

#[test]
fn rss_stays_flat_over_many_steps() {
    let steps: usize = std::env::var("RSS_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(api().size(1_000_000, 20_000));
    let Some(_) = rss_bytes() else {
        eprintln!("SKIPPED: /proc/self/statm is not readable on this system");
        return;
    };
    let log = Log::default();
    let c = initialized(&log, 75.0);
    let mut y = [0.0; 14];
    let mut run = |from: usize, to: usize| {
        for k in from..to {
            let u = input(3, k);
            assert_eq!((api().fmi2SetReal)(c, INPUT_VRS.as_ptr().cast(), 2, u.as_ptr()), fmi2OK);
            assert_eq!((api().fmi2DoStep)(c, k as f64 * STEP, STEP, fmi2True), fmi2OK);
            assert_eq!((api().fmi2GetReal)(c, OUTPUT_VRS.as_ptr().cast(), 14, y.as_mut_ptr()), fmi2OK);
        }
    };
    // Warm up: the discretisation is computed and cached on the first step.
    let warm = 1000;
    run(0, warm);
    let before = rss_bytes().unwrap();
    let started = std::time::Instant::now();
    run(warm, warm + steps);
    let elapsed = started.elapsed();
    let after = rss_bytes().unwrap();
    (api().fmi2FreeInstance)(c);
    let growth = after as i64 - before as i64;
    eprintln!(
        "RSS before {} KiB, after {steps} doSteps {} KiB (growth {} KiB); {:.2} µs per SetReal+DoStep+GetReal",
        before / 1024,
        after / 1024,
        growth / 1024,
        elapsed.as_secs_f64() * 1e6 / steps as f64
    );
    // A leak of even 8 bytes per step would be 8 MB at 10⁶ steps.
    assert!(growth < 256 * 1024, "resident memory grew by {growth} bytes over {steps} steps");
}
