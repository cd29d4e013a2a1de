//! FMU states, independent instances, threads, and faults inside the model.

mod common;

use common::*;
use seated_human::fmi::types::fmi2Status::*;
use seated_human::fmi::types::*;
use seated_human::fmi::*;

fn outputs(c: fmi2Component) -> Vec<u64> {
    [vr::X, vr::V, vr::A].iter().map(|&r| get_real(c, r).to_bits()).collect()
}

fn run_steps(c: fmi2Component, from: f64, steps: usize, h: f64) -> f64 {
    let mut t = from;
    for i in 0..steps {
        assert_eq!(set_real(c, vr::FORCE, (i as f64 * 0.37).sin()), fmi2OK);
        assert_eq!(fmi2SetRealInputDerivatives(c, &vr::FORCE.get(), 1, &1, &0.3), fmi2OK);
        assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2OK);
        t += h;
    }
    t
}

#[test]
fn get_set_state_round_trip_is_bit_exact() {
    let log = Log::default();
    let c = initialized(&log);
    let t = run_steps(c, 0.0, 17, 0.013);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut state), fmi2OK);
    assert!(!state.is_null());
    let end = run_steps(c, t, 23, 0.013);
    let reference = outputs(c);

    assert_eq!(fmi2SetFMUstate(c, state), fmi2OK);
    assert_eq!(run_steps(c, t, 23, 0.013), end);
    assert_eq!(outputs(c), reference);

    // Reusing the state object overwrites it.
    let before = state;
    assert_eq!(fmi2GetFMUstate(c, &mut state), fmi2OK);
    assert_eq!(state, before);
    assert_eq!(fmi2FreeFMUstate(c, &mut state), fmi2OK);
    assert!(state.is_null());
    assert_eq!(fmi2FreeFMUstate(c, &mut state), fmi2OK, "freeing NULL is fine");
    assert_eq!(fmi2FreeFMUstate(c, std::ptr::null_mut()), fmi2OK);
    fmi2FreeInstance(c);
}

#[test]
fn serialized_state_restores_bit_exactly_in_another_instance() {
    let log = Log::default();
    let a = initialized(&log);
    assert_eq!(set_real(a, vr::STIFFNESS, 250.0), fmi2OK);
    let t = run_steps(a, 0.0, 31, 0.01);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(a, &mut state), fmi2OK);
    let mut size = 0usize;
    assert_eq!(fmi2SerializedFMUstateSize(a, state, &mut size), fmi2OK);
    let mut bytes = vec![0i8; size];
    assert_eq!(fmi2SerializeFMUstate(a, state, bytes.as_mut_ptr(), size), fmi2OK);
    let end = run_steps(a, t, 11, 0.01);

    // A fresh instance, never initialized, takes the whole state (parameters included).
    let b = instantiate(&log);
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2DeSerializeFMUstate(b, bytes.as_ptr(), size, &mut restored), fmi2OK);
    assert_eq!(fmi2SetFMUstate(b, restored), fmi2OK);
    assert_eq!(get_real(b, vr::STIFFNESS), 250.0);
    assert_eq!(run_steps(b, t, 11, 0.01), end);
    assert_eq!(outputs(b), outputs(a));

    // Serializing the deserialized state gives the same bytes.
    let mut again = vec![0i8; size];
    assert_eq!(fmi2SerializeFMUstate(b, restored, again.as_mut_ptr(), size), fmi2OK);
    assert_eq!(again, bytes);

    // Too small a buffer, a corrupt or a truncated buffer: errors with messages.
    assert_eq!(fmi2SerializeFMUstate(b, restored, again.as_mut_ptr(), size - 1), fmi2Error);
    assert!(log.has(fmi2Error, "too small"));
    let c = instantiate(&log);
    let mut corrupt = bytes.clone();
    corrupt[size / 2] ^= 0x10;
    let mut other: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2DeSerializeFMUstate(c, corrupt.as_ptr(), size, &mut other), fmi2Error);
    assert!(log.has(fmi2Error, "corrupt"));
    assert!(other.is_null());
    let d = instantiate(&log);
    assert_eq!(fmi2DeSerializeFMUstate(d, bytes.as_ptr(), size - 3, &mut other), fmi2Error);
    assert!(log.has(fmi2Error, "fmi2DeSerializeFMUstate"));

    for (instance, state) in [(a, &mut state), (b, &mut restored)] {
        assert_eq!(fmi2FreeFMUstate(instance, state), fmi2OK);
    }
    for c in [a, b, c, d] {
        fmi2FreeInstance(c);
    }
}

#[test]
fn state_restores_the_fmi_state_too() {
    let log = Log::default();
    let c = instantiate(&log);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut state), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
    assert_eq!(fmi2SetFMUstate(c, state), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2Error, "back in the instantiated state");
    assert!(log.has(fmi2Error, "not allowed in state instantiated"));
    // Restoring is allowed from the error state, and leaves it.
    assert_eq!(fmi2SetFMUstate(c, state), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2FreeFMUstate(c, &mut state), fmi2OK);
    fmi2FreeInstance(c);
}

#[test]
fn two_instances_with_different_parameters_do_not_interfere() {
    let (log_a, log_b) = (Log::default(), Log::default());
    let a = instantiate(&log_a);
    let b = instantiate(&log_b);
    assert_eq!(set_real(b, vr::STIFFNESS, 900.0), fmi2OK);
    for c in [a, b] {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    }
    let reference = initialized(&log_a);
    for i in 0..100 {
        let t = i as f64 * 0.01;
        for c in [a, b, reference] {
            assert_eq!(fmi2DoStep(c, t, 0.01, fmi2True), fmi2OK);
        }
    }
    assert_eq!(outputs(a), outputs(reference));
    assert_ne!(outputs(a), outputs(b));
    assert!((get_real(b, vr::NATURAL_FREQUENCY) - 30.0 / std::f64::consts::TAU).abs() < 1e-14);
    assert_eq!(get_real(a, vr::STIFFNESS), 100.0);

    // An error in one leaves the other untouched, and goes to its own logger.
    assert_eq!(fmi2DoStep(b, 0.0, 0.01, fmi2True), fmi2Error);
    assert!(log_b.has(fmi2Error, "differs from the FMU time"));
    assert!(log_a.take().is_empty());
    assert_eq!(fmi2DoStep(a, 1.0, 0.01, fmi2True), fmi2OK);
    for c in [a, b, reference] {
        fmi2FreeInstance(c);
    }
}

#[test]
fn instances_on_different_threads_give_identical_results() {
    let results: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|_| {
                scope.spawn(|| {
                    let log = Log::default();
                    let c = initialized(&log);
                    run_steps(c, 0.0, 500, 0.002);
                    let result = outputs(c);
                    fmi2FreeInstance(c);
                    result
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!(results.windows(2).all(|w| w[0] == w[1]));

    // An instance created on one thread and used on another.
    let log = Log::default();
    let c = initialized(&log) as usize;
    std::thread::spawn(move || {
        let c = c as fmi2Component;
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
        fmi2FreeInstance(c);
    })
    .join()
    .unwrap();
}

#[test]
fn a_panic_in_the_model_is_reported_as_error() {
    let log = Log::default();
    let c = initialized(&log);
    assert_eq!(set_integer(c, vr::FAULT, 1), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2Error);
    assert!(log.has(fmi2Error, "fmi2DoStep: internal error (panic): fault injected: panic in do_step"));
    assert!(get_real(c, vr::X).is_finite(), "values stay readable");
    assert_eq!(fmi2Reset(c), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK, "reset brings the start values back");
    fmi2FreeInstance(c);
}

#[test]
fn model_errors_map_to_discard_or_error() {
    let log = Log::default();
    let c = initialized(&log);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut state), fmi2OK);
    assert_eq!(set_integer(c, vr::FAULT, 2), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2Discard);
    let mut status = fmi2OK;
    assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut status), fmi2OK);
    assert_eq!(status, fmi2Discard);
    // Step failed: the master may go back to a saved state and go on.
    assert_eq!(fmi2SetFMUstate(c, state), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);

    assert_eq!(set_integer(c, vr::FAULT, 3), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.1, 0.1, fmi2True), fmi2Error);
    assert!(log.has(fmi2Error, "fault injected: failure in do_step"));
    assert_eq!(fmi2FreeFMUstate(c, &mut state), fmi2OK);
    fmi2FreeInstance(c);
}
