//! The FMI 2.0 entry points called directly (the crate is also an rlib), with the mass-spring
//! test model of `tests/common`: call order, argument and value checks, logging.

mod common;

use common::*;
use seated_human::fmi::instance::Instance;
use seated_human::fmi::types::fmi2Status::*;
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::ffi::{CStr, CString};
use std::path::PathBuf;

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn do_step_before_initialization_is_an_error_with_a_message() {
    let log = Log::default();
    let c = instantiate(&log);
    assert_eq!(fmi2DoStep(c, 0.0, 0.001, fmi2True), fmi2Error);
    assert!(log.has(fmi2Error, "fmi2DoStep is not allowed in state instantiated"));
    // After fmi2Error only reads, state restore, reset and free remain.
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
    assert!(log.has(fmi2Error, "not allowed in state error"));
    assert_eq!(fmi2Reset(c), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.001, fmi2True), fmi2Error);
    assert!(log.has(fmi2Error, "not allowed in state initialization mode"));
    fmi2FreeInstance(c);
}

#[test]
fn set_after_terminate_and_step_after_terminate_are_errors() {
    let log = Log::default();
    let c = initialized(&log);
    assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), fmi2OK);
    assert_eq!(fmi2Terminate(c), fmi2OK);
    assert!(get_real(c, vr::X).is_finite(), "outputs stay readable after terminate");
    assert_eq!(set_real(c, vr::FORCE, 1.0), fmi2Error);
    assert!(log.has(fmi2Error, "fmi2SetReal is not allowed in state terminated"));
    fmi2FreeInstance(c);

    let c = initialized(&log);
    assert_eq!(fmi2Terminate(c), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), fmi2Error);
    assert!(log.has(fmi2Error, "fmi2DoStep is not allowed in state terminated"));
    fmi2FreeInstance(c);
}

#[test]
fn terminate_and_free_are_safe_from_any_state() {
    fmi2FreeInstance(std::ptr::null_mut());
    assert_eq!(fmi2Terminate(std::ptr::null_mut()), fmi2Error);
    let log = Log::default();
    for steps in 0..4 {
        let c = instantiate(&log);
        if steps >= 1 {
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        }
        if steps >= 2 {
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        }
        if steps >= 3 {
            assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), fmi2OK);
        }
        assert_eq!(fmi2Terminate(c), fmi2OK);
        assert_eq!(fmi2Terminate(c), fmi2OK);
        fmi2FreeInstance(c);
    }
    // In the error state, terminate is refused (not crashed) and free still works.
    let c = instantiate(&log);
    assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), fmi2Error);
    assert_eq!(fmi2Terminate(c), fmi2Error);
    fmi2FreeInstance(c);
}

#[test]
fn unknown_value_reference_and_type_mismatch_name_the_reference() {
    let log = Log::default();
    let c = initialized(&log);
    let mut value = 0.0;
    assert_eq!(fmi2GetReal(c, &999, 1, &mut value), fmi2Error);
    assert!(log.has(fmi2Error, "unknown value reference 999"));
    // References between and below those of the description (the instance's table by
    // reference has holes there) are unknown too.
    for unknown in [0, 150, 299] {
        let c = initialized(&log);
        assert_eq!(fmi2SetReal(c, &unknown, 1, &value), fmi2Error);
        assert!(log.has(fmi2Error, &format!("unknown value reference {unknown}")));
        fmi2FreeInstance(c);
    }

    let c2 = initialized(&log);
    let mut integer = 0;
    assert_eq!(fmi2GetInteger(c2, &vr::X.get(), 1, &mut integer), fmi2Error);
    assert!(log.has(fmi2Error, "value reference 300 (x) is Real, not Integer"));

    let c3 = initialized(&log);
    assert_eq!(fmi2SetBoolean(c3, &vr::FORCE.get(), 1, &fmi2True), fmi2Error);
    assert!(log.has(fmi2Error, "value reference 200 (force) is Real, not Boolean"));
    for c in [c, c2, c3] {
        fmi2FreeInstance(c);
    }
}

#[test]
fn null_buffers_are_errors_unless_nothing_is_transferred() {
    let log = Log::default();
    let c = initialized(&log);
    assert_eq!(fmi2GetReal(c, std::ptr::null(), 0, std::ptr::null_mut()), fmi2OK);
    assert_eq!(fmi2GetReal(c, &vr::X.get(), 1, std::ptr::null_mut()), fmi2Error);
    assert!(log.has(fmi2Error, "argument value is NULL"));
    fmi2FreeInstance(c);

    let c = initialized(&log);
    assert_eq!(fmi2SetReal(c, std::ptr::null(), 1, &1.0), fmi2Error);
    assert!(log.has(fmi2Error, "argument vr is NULL"));
    fmi2FreeInstance(c);

    let c = initialized(&log);
    assert_eq!(fmi2GetFMUstate(c, std::ptr::null_mut()), fmi2Error);
    assert!(log.has(fmi2Error, "argument FMUstate is NULL"));
    fmi2FreeInstance(c);

    let c = initialized(&log);
    assert_eq!(fmi2SetString(c, &vr::LABEL.get(), 1, &std::ptr::null()), fmi2Error);
    assert!(log.has(fmi2Error, "argument value[i] is NULL"));
    fmi2FreeInstance(c);

    // Functions taking a component refuse NULL without crashing.
    let mut x = 0.0;
    assert_eq!(fmi2GetReal(std::ptr::null_mut(), &vr::X.get(), 1, &mut x), fmi2Error);
    assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, fmi2True), fmi2Error);
}

#[test]
fn non_finite_and_out_of_range_values_are_refused_and_not_stored() {
    let log = Log::default();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let c = initialized(&log);
        assert_eq!(set_real(c, vr::FORCE, bad), fmi2Error);
        assert!(log.has(fmi2Error, "value reference 200 (force)"));
        assert_eq!(get_real(c, vr::FORCE), 0.0, "value not stored");
        fmi2FreeInstance(c);
    }
    let c = instantiate(&log);
    assert_eq!(set_real(c, vr::MASS, -1.0), fmi2Error);
    assert!(log.has(fmi2Error, "value reference 1 (mass): -1 kg is outside the allowed range [0.001, inf]"));
    fmi2FreeInstance(c);

    let c = instantiate(&log);
    assert_eq!(set_integer(c, vr::FAULT, 7), fmi2Error);
    assert!(log.has(fmi2Error, "7 is not an item of Fault"));
    fmi2FreeInstance(c);

    // All-or-nothing: a bad element leaves the good ones unset.
    let c = initialized(&log);
    let references = [vr::DAMPING, vr::FORCE];
    assert_eq!(fmi2SetReal(c, references.as_ptr().cast(), 2, [2.0, f64::NAN].as_ptr()), fmi2Error);
    assert_eq!(get_real(c, vr::DAMPING), 0.5);
    fmi2FreeInstance(c);
}

#[test]
fn which_variables_can_be_set_when() {
    let log = Log::default();
    let c = initialized(&log);
    assert_eq!(set_real(c, vr::MASS, 2.0), fmi2Error);
    assert!(log.has(fmi2Error, "value reference 1 (mass) is a fixed parameter: it cannot be set in state step complete"));
    fmi2FreeInstance(c);

    for output in [vr::X, vr::NATURAL_FREQUENCY] {
        let c = instantiate(&log);
        assert_eq!(set_real(c, output, 1.0), fmi2Error);
        assert!(log.has(fmi2Error, "cannot be set"));
        fmi2FreeInstance(c);
    }

    // Tunable parameters and inputs may change between steps; fixed ones before.
    let c = instantiate(&log);
    assert_eq!(set_real(c, vr::MASS, 2.0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert_eq!(set_real(c, vr::X0, 0.2), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    assert_eq!(get_real(c, vr::X), 0.2);
    assert_eq!(set_real(c, vr::STIFFNESS, 50.0), fmi2OK);
    assert_eq!(set_real(c, vr::FORCE, 1.0), fmi2OK);
    assert!((get_real(c, vr::NATURAL_FREQUENCY) - 5.0 / std::f64::consts::TAU).abs() < 1e-15);
    fmi2FreeInstance(c);
}

#[test]
fn calculated_values_are_right_in_initialization_mode() {
    let log = Log::default();
    let c = instantiate(&log);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert!((get_real(c, vr::NATURAL_FREQUENCY) - 10.0 / std::f64::consts::TAU).abs() < 1e-15);
    assert_eq!(get_real(c, vr::X), 0.1);
    // A parameter set after the on-demand build is taken into account.
    assert_eq!(set_real(c, vr::STIFFNESS, 400.0), fmi2OK);
    assert_eq!(set_real(c, vr::X0, -0.3), fmi2OK);
    assert!((get_real(c, vr::NATURAL_FREQUENCY) - 20.0 / std::f64::consts::TAU).abs() < 1e-15);
    assert_eq!(get_real(c, vr::X), -0.3);
    assert_eq!(get_real(c, vr::A), 120.0);
    fmi2FreeInstance(c);
}

#[test]
fn retune_refusal_rolls_back_the_value() {
    let log = Log::default();
    let c = initialized(&log);
    assert_eq!(set_real(c, vr::STIFFNESS, 0.0), fmi2Error);
    assert!(log.has(fmi2Error, "the model refused the new parameter values (restored): stiffness: must be positive"));
    assert_eq!(get_real(c, vr::STIFFNESS), 100.0);
    fmi2FreeInstance(c);
}

#[test]
fn communication_points_are_compared_with_a_relative_tolerance() {
    let log = Log::default();
    let c = initialized(&log);
    let h = 0.1;
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(fmi2DoStep(c, t, h, fmi2True), fmi2OK, "{:?}", log.take());
        t += h; // accumulates rounding errors, as masters do
    }
    assert_eq!(fmi2DoStep(c, t + 1e-6, h, fmi2True), fmi2Error);
    assert!(log.has(fmi2Error, "differs from the FMU time"));
    fmi2FreeInstance(c);
}

#[test]
fn step_size_must_be_positive_and_finite() {
    let log = Log::default();
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        let c = initialized(&log);
        assert_eq!(fmi2DoStep(c, 0.0, h, fmi2True), fmi2Error);
        assert!(log.has(fmi2Error, "communicationStepSize"));
        fmi2FreeInstance(c);
    }
}

#[test]
fn guid_mismatch_and_model_exchange_are_refused_with_a_message() {
    let log = Log::default();
    let c = instantiate_with(&log, "{00000000-0000-0000-0000-000000000000}", None, fmi2CoSimulation);
    assert!(c.is_null());
    assert!(log.has(fmi2Error, "GUID mismatch"));

    let c = instantiate_with(&log, mass_spring::GUID, None, fmi2ModelExchange);
    assert!(c.is_null());
    assert!(log.has(fmi2Error, "co-simulation only"));

    // The library's own fmi2Instantiate knows no test model.
    let name = CString::new("x").unwrap();
    let guid = CString::new(mass_spring::GUID).unwrap();
    let callbacks = callbacks(&log);
    let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
    assert!(c.is_null());
    assert!(log.has(fmi2Error, "no model with GUID"));

    // NULL callbacks, NULL GUID: refused quietly, no crash.
    let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, std::ptr::null(), std::ptr::null(), std::ptr::null(), 0, 0);
    assert!(c.is_null());
}

#[test]
fn resource_location_forms_and_null_logger() {
    let log = Log::default();
    for location in [
        "file:///tmp/a%20b/resources",
        "file:/tmp/a%20b/resources/",
        "file:////tmp/a%20b/resources",
        "file://localhost/tmp/a%20b/resources/",
    ] {
        let c = instantiate_with(&log, mass_spring::GUID, Some(location), fmi2CoSimulation);
        let instance = unsafe { &*(c as *const Instance) };
        assert_eq!(instance.resource_dir, Some(PathBuf::from("/tmp/a b/resources")), "{location}");
        fmi2FreeInstance(c);
    }
    let c = instantiate_with(&log, mass_spring::GUID, None, fmi2CoSimulation);
    assert!(unsafe { &*(c as *const Instance) }.resource_dir.is_none());
    fmi2FreeInstance(c);
    assert!(instantiate_with(&log, mass_spring::GUID, Some("http://host/r"), fmi2CoSimulation).is_null());
    assert!(log.has(fmi2Error, "only file: URIs"));

    // No logger and no environment at all: errors are returned, nothing crashes.
    let mut callbacks = callbacks(&log);
    callbacks.logger = None;
    callbacks.componentEnvironment = std::ptr::null_mut();
    let name = CString::new("quiet").unwrap();
    let guid = CString::new(mass_spring::GUID).unwrap();
    let c = unsafe {
        instantiate_registered(&MASS_SPRING, name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 1)
    };
    assert!(!c.is_null());
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2Error);
    fmi2FreeInstance(c);
}

#[test]
fn debug_logging_categories_are_honoured() {
    let log = Log::default();
    let c = instantiate(&log);
    log.take();
    // Off: only errors reach the logger.
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    assert!(log.take().is_empty());

    let categories = [CString::new("logCalls").unwrap()];
    let pointers: Vec<fmi2String> = categories.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, pointers.as_ptr()), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    let messages = log.take();
    assert!(messages.iter().any(|m| m.category == "logCalls" && m.text == "fmi2ExitInitializationMode()"));
    assert!(messages.iter().all(|m| m.category == "logCalls" && m.instance == "mass spring"), "{messages:?}");

    let unknown = [CString::new("logNonsense").unwrap()];
    let pointers: Vec<fmi2String> = unknown.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, pointers.as_ptr()), fmi2Error);
    assert!(log.take().iter().any(|m| m.category == "logStatusError" && m.text.contains("unknown log category")));
    fmi2FreeInstance(c);
}

#[test]
fn unsupported_functions_return_errors_with_messages() {
    let log = Log::default();
    let c = initialized(&log);
    let mut out = 0.0;
    assert_eq!(fmi2GetDirectionalDerivative(c, &vr::X.get(), 1, &vr::FORCE.get(), 1, &1.0, &mut out), fmi2Error);
    assert!(log.has(fmi2Error, "not supported"));
    fmi2FreeInstance(c);

    let c = initialized(&log);
    assert_eq!(fmi2GetRealOutputDerivatives(c, &vr::X.get(), 1, &1, &mut out), fmi2Error);
    assert!(log.has(fmi2Error, "maxOutputDerivativeOrder"));
    fmi2FreeInstance(c);

    let c = initialized(&log);
    assert_eq!(fmi2CancelStep(c), fmi2Error);
    assert!(log.has(fmi2Error, "synchronously"));
    fmi2FreeInstance(c);
}

#[test]
fn status_functions() {
    let log = Log::default();
    let c = initialized(&log);
    assert_eq!(fmi2DoStep(c, 0.0, 0.25, fmi2True), fmi2OK);
    let mut time = 0.0;
    assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut time), fmi2OK);
    assert_eq!(time, 0.25);
    let mut terminated = fmi2True;
    assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut terminated), fmi2OK);
    assert_eq!(terminated, fmi2False);
    let mut status = fmi2Fatal;
    assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut status), fmi2OK);
    assert_eq!(status, fmi2OK);
    assert_eq!(fmi2GetStatus(c, fmi2PendingStatus, &mut status), fmi2Discard);
    let mut integer = 0;
    assert_eq!(fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut integer), fmi2Discard);
    let mut string: fmi2String = std::ptr::null();
    assert_eq!(fmi2GetStringStatus(c, fmi2PendingStatus, &mut string), fmi2Discard);
    // Discard is not an error: stepping goes on.
    assert_eq!(fmi2DoStep(c, 0.25, 0.25, fmi2True), fmi2OK);
    fmi2FreeInstance(c);
}

#[test]
fn input_derivatives_orders_and_targets() {
    let log = Log::default();
    let c = initialized(&log);
    assert_eq!(fmi2SetRealInputDerivatives(c, &vr::FORCE.get(), 1, &1, &2.0), fmi2OK);
    assert_eq!(fmi2SetRealInputDerivatives(c, &vr::FORCE.get(), 1, &2, &-1.0), fmi2OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
    assert_eq!(fmi2SetRealInputDerivatives(c, &vr::FORCE.get(), 1, &3, &1.0), fmi2Error);
    assert!(log.has(fmi2Error, "only orders 1 and 2"));
    fmi2FreeInstance(c);

    let c = initialized(&log);
    assert_eq!(fmi2SetRealInputDerivatives(c, &vr::STIFFNESS.get(), 1, &1, &1.0), fmi2Error);
    assert!(log.has(fmi2Error, "value reference 2 (stiffness) is not a Real input"));
    fmi2FreeInstance(c);

    // A ramp given by its derivative moves the mass like the same ramp given by values at
    // the end of a longer run of small steps would; without derivatives it does not.
    let with_derivative = initialized(&log);
    let without = initialized(&log);
    assert_eq!(fmi2SetRealInputDerivatives(with_derivative, &vr::FORCE.get(), 1, &1, &100.0), fmi2OK);
    assert_eq!(fmi2DoStep(with_derivative, 0.0, 0.1, fmi2True), fmi2OK);
    assert_eq!(fmi2DoStep(without, 0.0, 0.1, fmi2True), fmi2OK);
    assert_ne!(get_real(with_derivative, vr::X), get_real(without, vr::X));
    // Setting the input's value forgets its derivative.
    assert_eq!(fmi2SetRealInputDerivatives(with_derivative, &vr::FORCE.get(), 1, &1, &100.0), fmi2OK);
    assert_eq!(set_real(with_derivative, vr::FORCE, 0.0), fmi2OK);
    assert_eq!(fmi2SetRealInputDerivatives(with_derivative, &vr::FORCE.get(), 1, &1, &0.0), fmi2OK);
    fmi2FreeInstance(with_derivative);
    fmi2FreeInstance(without);
}

#[test]
fn strings_booleans_and_enumerations_round_trip() {
    let log = Log::default();
    let c = instantiate(&log);
    let text = CString::new("Feder ü").unwrap();
    assert_eq!(fmi2SetString(c, &vr::LABEL.get(), 1, &text.as_ptr()), fmi2OK);
    assert_eq!(fmi2SetBoolean(c, &vr::USE_INPUT_DERIVATIVES.get(), 1, &fmi2False), fmi2OK);
    assert_eq!(set_integer(c, vr::FAULT, 0), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    let mut out: fmi2String = std::ptr::null();
    assert_eq!(fmi2GetString(c, &vr::LABEL.get(), 1, &mut out), fmi2OK);
    assert_eq!(unsafe { CStr::from_ptr(out) }.to_str().unwrap(), "Feder ü");
    let mut flag = fmi2True;
    assert_eq!(fmi2GetBoolean(c, &vr::USE_INPUT_DERIVATIVES.get(), 1, &mut flag), fmi2OK);
    assert_eq!(flag, fmi2False);
    let mut fault = -1;
    assert_eq!(fmi2GetInteger(c, &vr::FAULT.get(), 1, &mut fault), fmi2OK);
    assert_eq!(fault, 0);
    fmi2FreeInstance(c);
}
