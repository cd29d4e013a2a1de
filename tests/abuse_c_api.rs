//! Abuse suite of the C API: a seeded random sequence of fmi2 calls on the SeatedHuman FMU,
//! legal and illegal, with NULL and foreign pointers, unknown value references, wrong
//! types, NaN/Inf/denormal/huge values and step sizes.
//!
//! The test keeps its own model of the FMI 2.0 co-simulation state machine (the oracle) and
//! checks every call against it:
//! - a legal call in the right state returns `fmi2OK` (or `fmi2Discard` for a step that the
//!   extreme values set before make non-finite);
//! - an illegal call returns `fmi2Error` (or `fmi2Discard` where the standard says so),
//!   never `fmi2OK`, and a non-empty message with that status reached the logger;
//! - after `fmi2Error` only Get, FMU-state, Reset and Free remain; `fmi2Reset` brings the
//!   instance back to `instantiated`, and the model then runs exactly like a fresh one.
//!
//! Reproduce a failure with `ABUSE_SEED=<seed> cargo test --test abuse_c_api`.

mod common;

use common::{callbacks, Log};
use seated_human::cosim::ValueReference;
use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::collections::BTreeMap;
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

use fmi2Status::*;

const OUTPUT_VRS: [ValueReference; 14] = [
    vr::L3L4_FC, vr::L3L4_FS, vr::L4L5_FC, vr::L4L5_FS, vr::L5S1_FC, vr::L5S1_FS, vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX,
    vr::FEET_FZ, vr::HEAD_AX, vr::HEAD_AZ, vr::PELVIS_AZ, vr::TORSO_AZ,
];
const INPUT_VRS: [ValueReference; 4] = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ];
const UNKNOWN_VRS: [u32; 4] = [0, 99_999, u32::MAX, 4242];
const STEP: f64 = 1e-3;

/// xorshift64*: small, deterministic, good enough to pick calls.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
    fn chance(&mut self, p: f64) -> bool {
        ((self.next() >> 11) as f64 / (1u64 << 53) as f64) < p
    }
}

/// The oracle's view of the instance state (standard, section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

/// What the oracle expects of one call.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Expect {
    Ok,
    /// Legal, but values set before (huge inputs, absurd tunable parameters) may make the
    /// result non-finite: `fmi2OK` or a logged `fmi2Discard`.
    OkOrDiscard,
    /// Legal with values the model may refuse to build from: `fmi2OK` or a logged `fmi2Error`.
    OkOrError,
    Refused(fmi2Status),
}

struct Saved {
    state: fmi2FMUstate,
    s: S,
    time: f64,
    extreme: bool,
}

/// Memory that is not an instance or FMU state of the library (the marker check must
/// refuse it without touching more than its first word).
#[repr(C, align(8))]
struct Foreign([u8; 64]);

struct Harness {
    log: Box<Log>,
    c: fmi2Component,
    s: S,
    time: f64,
    /// Inputs or parameters hold extreme values (huge, denormal): a step may be discarded.
    extreme: bool,
    saved: Vec<Saved>,
    foreign: Box<Foreign>,
    calls: usize,
    refused: BTreeMap<&'static str, usize>,
    accepted: BTreeMap<&'static str, usize>,
    discarded_steps: usize,
    panics_caught: usize,
}

fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

impl Harness {
    fn new() -> Harness {
        let mut h = Harness {
            log: Box::default(),
            c: null_mut(),
            s: S::Instantiated,
            time: 0.0,
            extreme: false,
            saved: Vec::new(),
            foreign: Box::new(Foreign([0x5a; 64])),
            calls: 0,
            refused: BTreeMap::new(),
            accepted: BTreeMap::new(),
            discarded_steps: 0,
            panics_caught: 0,
        };
        h.instantiate();
        h
    }

    fn raw_instantiate(&self, name: *const c_char, ty: fmi2Type, guid: *const c_char, location: *const c_char) -> fmi2Component {
        let cb = callbacks(&self.log);
        fmi2Instantiate(name, ty, guid, location, &cb, fmi2False, fmi2False)
    }

    fn instantiate(&mut self) {
        let (name, guid, location) = (cstr("abused"), cstr(GUID), cstr("file:///tmp/SeatedHuman/resources"));
        self.c = self.raw_instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), location.as_ptr());
        self.calls += 1;
        assert!(!self.c.is_null(), "{:?}", self.log.take());
        self.s = S::Instantiated;
        self.time = 0.0;
        self.extreme = false;
        self.enable_discard_messages();
    }

    /// Discard messages reach the logger only with debug logging on for their category.
    fn enable_discard_messages(&mut self) {
        let categories = [cstr("logStatusDiscard"), cstr("logStatusError"), cstr("logStatusWarning")];
        let pointers: Vec<*const c_char> = categories.iter().map(|c| c.as_ptr()).collect();
        let status = fmi2SetDebugLogging(self.c, fmi2True, pointers.len(), pointers.as_ptr());
        self.check("fmi2SetDebugLogging", status, Expect::Ok);
    }

    /// Checks one call's status against the oracle and the logger, and updates the state.
    fn check(&mut self, function: &'static str, got: fmi2Status, expect: Expect) {
        self.calls += 1;
        let messages = self.log.take();
        if messages.iter().any(|m| m.text.contains("internal error (panic)")) {
            self.panics_caught += 1;
        }
        let context = || format!("{function} in state {:?} at t = {}: got {got:?}, expected {expect:?}; log: {messages:#?}", self.s, self.time);
        let fine = match expect {
            Expect::Ok => got == fmi2OK,
            Expect::OkOrDiscard => got == fmi2OK || got == fmi2Discard,
            Expect::OkOrError => got == fmi2OK || got == fmi2Error,
            Expect::Refused(status) => got == status,
        };
        assert!(fine, "{}", context());
        if got != fmi2OK {
            let logged = messages.iter().any(|m| m.status == got && !m.text.trim().is_empty());
            assert!(logged, "refused without a message: {}", context());
            *self.refused.entry(function).or_default() += 1;
        } else {
            *self.accepted.entry(function).or_default() += 1;
        }
        if got == fmi2Error {
            self.s = S::Error;
        }
    }

    /// A call on a component that is not an instance: refused without a logger to tell.
    fn check_no_instance(&mut self, function: &'static str, got: fmi2Status) {
        self.calls += 1;
        assert_eq!(got, fmi2Error, "{function} on a non-instance");
        assert!(self.log.take().is_empty(), "{function} on a non-instance logged to another instance's logger");
        *self.refused.entry(function).or_default() += 1;
    }

    fn may_set(&self) -> bool {
        matches!(self.s, S::Instantiated | S::Init | S::StepComplete)
    }

    fn may_get(&self) -> bool {
        self.s != S::Instantiated
    }

    fn gate(&self, allowed: bool, expect: Expect) -> Expect {
        if allowed {
            expect
        } else {
            Expect::Refused(fmi2Error)
        }
    }

    // ---- the actions ------------------------------------------------------------------

    fn initialize(&mut self) {
        let ok = self.s == S::Instantiated;
        let status = fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
        self.check("fmi2SetupExperiment", status, self.gate(ok, Expect::Ok));
        let ok = self.s == S::Instantiated;
        let status = fmi2EnterInitializationMode(self.c);
        self.check("fmi2EnterInitializationMode", status, self.gate(ok, Expect::Ok));
        if status == fmi2OK {
            self.s = S::Init;
        }
        let ok = self.s == S::Init;
        let status = fmi2ExitInitializationMode(self.c);
        let expect = if self.extreme { Expect::OkOrError } else { Expect::Ok };
        self.check("fmi2ExitInitializationMode", status, self.gate(ok, expect));
        if status == fmi2OK {
            self.s = S::StepComplete;
        }
    }

    fn setup_experiment_bad(&mut self, rng: &mut Rng) {
        let (start, stop_defined, stop, tol_defined, tol) = match rng.below(4) {
            0 => (f64::NAN, fmi2False, 0.0, fmi2False, 0.0),
            1 => (0.0, fmi2True, -1.0, fmi2False, 0.0),
            2 => (0.0, fmi2False, 0.0, fmi2True, -1e-6),
            _ => (f64::INFINITY, fmi2True, f64::NAN, fmi2True, f64::NAN),
        };
        let status = fmi2SetupExperiment(self.c, tol_defined, tol, start, stop_defined, stop);
        self.check("fmi2SetupExperiment", status, Expect::Refused(fmi2Error));
    }

    fn state_transition_any(&mut self, rng: &mut Rng) {
        match rng.below(3) {
            0 => {
                let ok = self.s == S::Instantiated;
                let status = fmi2EnterInitializationMode(self.c);
                self.check("fmi2EnterInitializationMode", status, self.gate(ok, Expect::Ok));
                if status == fmi2OK {
                    self.s = S::Init;
                }
            }
            1 => {
                let ok = self.s == S::Init;
                let status = fmi2ExitInitializationMode(self.c);
                let expect = if self.extreme { Expect::OkOrError } else { Expect::Ok };
                self.check("fmi2ExitInitializationMode", status, self.gate(ok, expect));
                if status == fmi2OK {
                    self.s = S::StepComplete;
                }
            }
            _ => {
                let ok = self.s != S::Error;
                let status = fmi2Terminate(self.c);
                self.check("fmi2Terminate", status, self.gate(ok, Expect::Ok));
                if status == fmi2OK {
                    self.s = S::Terminated;
                }
            }
        }
    }

    fn step(&mut self, rng: &mut Rng, size: f64) {
        let t = self.time;
        let ok = self.s == S::StepComplete;
        let status = fmi2DoStep(self.c, t, size, rng.pick(&[fmi2True, fmi2False]));
        let huge = size > 1.0;
        let expect = if self.extreme || huge { Expect::OkOrDiscard } else { Expect::Ok };
        self.check("fmi2DoStep", status, self.gate(ok, expect));
        match status {
            fmi2OK => self.time = t + size,
            fmi2Discard => {
                self.s = S::StepFailed;
                self.discarded_steps += 1;
            }
            _ => {}
        }
    }

    fn step_bad(&mut self, rng: &mut Rng) {
        let t = self.time;
        let (current, size) = match rng.below(7) {
            0 => (t, 0.0),
            1 => (t, -STEP),
            2 => (t, f64::NAN),
            3 => (t, f64::INFINITY),
            4 => (t, f64::NEG_INFINITY),
            5 => (t + 0.5, STEP),
            _ => (f64::NAN, STEP),
        };
        let status = fmi2DoStep(self.c, current, size, fmi2True);
        self.check("fmi2DoStep", status, Expect::Refused(fmi2Error));
    }

    fn set_input(&mut self, rng: &mut Rng) {
        let r = rng.pick(&INPUT_VRS);
        let value = rng.pick(&[0.0, 1.5, -9.81, 5e-324, -2.2e-308, 1e300, -1e300, f64::MAX, f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
        let status = fmi2SetReal(self.c, &r.get(), 1, &value);
        let expect = if value.is_finite() { Expect::Ok } else { Expect::Refused(fmi2Error) };
        let allowed = self.may_set();
        self.check("fmi2SetReal", status, self.gate(allowed, expect));
        if status == fmi2OK && value.abs() > 1e100 {
            self.extreme = true;
        }
    }

    fn set_input_derivatives(&mut self, rng: &mut Rng) {
        let r = rng.pick(&INPUT_VRS);
        let (order, value, fine) = match rng.below(5) {
            0 => (1, 2.0, true),
            1 => (2, -40.0, true),
            2 => (3, 1.0, false),
            3 => (0, 1.0, false),
            _ => (1, f64::NAN, false),
        };
        let status = fmi2SetRealInputDerivatives(self.c, &r.get(), 1, &order, &value);
        let expect = if fine { Expect::Ok } else { Expect::Refused(fmi2Error) };
        let allowed = self.may_set();
        self.check("fmi2SetRealInputDerivatives", status, self.gate(allowed, expect));
        // A derivative on an output is refused too.
        let status = fmi2SetRealInputDerivatives(self.c, &vr::L5S1_FC.get(), 1, &1, &1.0);
        self.check("fmi2SetRealInputDerivatives", status, Expect::Refused(fmi2Error));
    }

    fn set_parameter(&mut self, rng: &mut Rng) {
        match rng.below(4) {
            0 => {
                // Fixed, bounded parameter: only before initialization is done, only in range.
                let value = rng.pick(&[82.0, 30.0, 250.0, 29.999, 1e300, -1.0, 0.0, 5e-324, f64::NAN, f64::INFINITY]);
                let status = fmi2SetReal(self.c, &vr::BODY_MASS.get(), 1, &value);
                let in_range = (30.0..=250.0).contains(&value);
                let allowed = matches!(self.s, S::Instantiated | S::Init);
                self.check("fmi2SetReal", status, self.gate(allowed, if in_range { Expect::Ok } else { Expect::Refused(fmi2Error) }));
                // In range, but 30 or 250 kg at the default height is a body-mass index the
                // model refuses when it is built.
                if status == fmi2OK && value != 82.0 {
                    self.extreme = true;
                }
            }
            1 => {
                // Enumeration: items 1..3 only.
                let value = rng.pick(&[1, 2, 3, 0, 4, -1, i32::MAX, i32::MIN]);
                let status = fmi2SetInteger(self.c, &vr::POSTURE.get(), 1, &value);
                let allowed = matches!(self.s, S::Instantiated | S::Init);
                let expect = if (1..=3).contains(&value) { Expect::Ok } else { Expect::Refused(fmi2Error) };
                self.check("fmi2SetInteger", status, self.gate(allowed, expect));
            }
            2 => {
                // Tunable stiffness (min 0, no max): retuned during the simulation.
                let value = rng.pick(&[4.0e5, 1.2e5, 5e-324, 1e300, -1.0, f64::NAN]);
                let status = fmi2SetReal(self.c, &vr::LUMBAR_DISC_AXIAL_STIFFNESS.get(), 1, &value);
                let finite_in_range = value.is_finite() && value >= 0.0;
                let plain = (1e3..=1e8).contains(&value);
                let expect = if !finite_in_range {
                    Expect::Refused(fmi2Error)
                } else if plain {
                    Expect::Ok
                } else {
                    Expect::OkOrError
                };
                let allowed = self.may_set();
                self.check("fmi2SetReal", status, self.gate(allowed, expect));
                if status == fmi2OK && !plain {
                    self.extreme = true;
                }
            }
            _ => {
                // Outputs and calculated parameters cannot be set.
                let r = rng.pick(&[vr::L5S1_FC, vr::TOTAL_MASS, vr::MODE1_F]);
                let status = fmi2SetReal(self.c, &r.get(), 1, &1.0);
                self.check("fmi2SetReal", status, Expect::Refused(fmi2Error));
            }
        }
    }

    fn wrong_type_or_reference(&mut self, rng: &mut Rng) {
        let mut real = 0.0;
        let mut integer = 0;
        let mut boolean = 0;
        let mut string: fmi2String = null();
        let (function, status) = match rng.below(8) {
            0 => ("fmi2GetReal", fmi2GetReal(self.c, &rng.pick(&UNKNOWN_VRS), 1, &mut real)),
            1 => ("fmi2SetReal", fmi2SetReal(self.c, &rng.pick(&UNKNOWN_VRS), 1, &1.0)),
            2 => ("fmi2GetInteger", fmi2GetInteger(self.c, &vr::L5S1_FC.get(), 1, &mut integer)),
            3 => ("fmi2SetInteger", fmi2SetInteger(self.c, &vr::BODY_MASS.get(), 1, &80)),
            4 => ("fmi2GetBoolean", fmi2GetBoolean(self.c, &vr::SEAT_AZ.get(), 1, &mut boolean)),
            5 => ("fmi2SetBoolean", fmi2SetBoolean(self.c, &vr::POSTURE.get(), 1, &fmi2True)),
            6 => ("fmi2GetString", fmi2GetString(self.c, &vr::FEET_ON_SEAT.get(), 1, &mut string)),
            _ => {
                let text = cstr("seventy");
                let p = text.as_ptr();
                ("fmi2SetString", fmi2SetString(self.c, &vr::BODY_MASS.get(), 1, &p))
            }
        };
        self.check(function, status, Expect::Refused(fmi2Error));
    }

    fn null_arrays(&mut self, rng: &mut Rng) {
        let mut y = [0.0; 14];
        let (function, status) = match rng.below(5) {
            0 => ("fmi2GetReal", fmi2GetReal(self.c, null(), 3, y.as_mut_ptr())),
            1 => ("fmi2GetReal", fmi2GetReal(self.c, OUTPUT_VRS.as_ptr().cast(), 14, null_mut())),
            2 => ("fmi2SetReal", fmi2SetReal(self.c, INPUT_VRS.as_ptr().cast(), 2, null())),
            3 => ("fmi2SetRealInputDerivatives", fmi2SetRealInputDerivatives(self.c, INPUT_VRS.as_ptr().cast(), 1, null(), null())),
            _ => {
                let p: [fmi2String; 1] = [null()];
                ("fmi2SetString", fmi2SetString(self.c, &vr::BODY_MASS.get(), 1, p.as_ptr()))
            }
        };
        self.check(function, status, Expect::Refused(fmi2Error));
    }

    fn get_outputs(&mut self) {
        let mut y = [f64::NAN; 14];
        let status = fmi2GetReal(self.c, OUTPUT_VRS.as_ptr().cast(), OUTPUT_VRS.len(), y.as_mut_ptr());
        let allowed = self.may_get();
        // In initialization mode a read builds the model, which absurd parameters may prevent.
        let expect = if self.s == S::Init && self.extreme { Expect::OkOrError } else { Expect::Ok };
        self.check("fmi2GetReal", status, self.gate(allowed, expect));
        // An empty request is legal wherever Get is, with NULL arrays.
        let status = fmi2GetReal(self.c, null(), 0, null_mut());
        let allowed = self.may_get();
        self.check("fmi2GetReal", status, self.gate(allowed, Expect::Ok));
        if status == fmi2OK && !self.extreme && self.s == S::StepComplete {
            assert!(y.iter().all(|v| v.is_finite()), "non-finite outputs without extreme values: {y:?}");
        }
    }

    fn status_queries(&mut self, rng: &mut Rng) {
        let allowed = matches!(self.s, S::StepComplete | S::StepFailed | S::Terminated);
        let mut status_value = fmi2Error;
        let mut real = 0.0;
        let mut boolean = 0;
        let mut integer = 0;
        let mut string: fmi2String = null();
        let (function, got, expect) = match rng.below(7) {
            0 => ("fmi2GetStatus", fmi2GetStatus(self.c, fmi2DoStepStatus, &mut status_value), Expect::Ok),
            1 => ("fmi2GetRealStatus", fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut real), Expect::Ok),
            2 => ("fmi2GetBooleanStatus", fmi2GetBooleanStatus(self.c, fmi2Terminated, &mut boolean), Expect::Ok),
            3 => ("fmi2GetStatus", fmi2GetStatus(self.c, fmi2PendingStatus, &mut status_value), Expect::Refused(fmi2Discard)),
            4 => ("fmi2GetIntegerStatus", fmi2GetIntegerStatus(self.c, rng.pick(&[fmi2DoStepStatus, 17, -3]), &mut integer), Expect::Refused(fmi2Discard)),
            5 => ("fmi2GetStringStatus", fmi2GetStringStatus(self.c, fmi2PendingStatus, &mut string), Expect::Refused(fmi2Discard)),
            _ => ("fmi2GetStatus", fmi2GetStatus(self.c, fmi2DoStepStatus, null_mut()), Expect::Refused(fmi2Error)),
        };
        self.check(function, got, self.gate(allowed, expect));
        if got == fmi2OK && function == "fmi2GetRealStatus" {
            assert_eq!(real, self.time, "fmi2LastSuccessfulTime");
        }
    }

    fn unsupported(&mut self, rng: &mut Rng) {
        let mut out = [0.0; 2];
        let (function, status) = match rng.below(3) {
            0 => ("fmi2CancelStep", fmi2CancelStep(self.c)),
            1 => return self.directional_derivative(rng),
            _ => ("fmi2GetRealOutputDerivatives", fmi2GetRealOutputDerivatives(self.c, &vr::L5S1_FC.get(), 1, &1, out.as_mut_ptr())),
        };
        self.check(function, status, Expect::Refused(fmi2Error));
    }

    /// Legal wherever Get is: in initialization mode the model is built on demand (which
    /// absurd parameters may prevent), after an error there may be no model. An output
    /// given as a known is always refused, and a refused call writes nothing.
    fn directional_derivative(&mut self, rng: &mut Rng) {
        let unknowns = [vr::L5S1_FC, vr::FEET_FZ];
        let mut out = [f64::NAN; 2];
        if rng.chance(0.3) {
            let status = fmi2GetDirectionalDerivative(self.c, unknowns.as_ptr().cast(), 2, &vr::L5S1_FC.get(), 1, &1.0, out.as_mut_ptr());
            self.check("fmi2GetDirectionalDerivative", status, Expect::Refused(fmi2Error));
            assert!(out.iter().all(|d| d.is_nan()), "a refused fmi2GetDirectionalDerivative wrote {out:?}");
            return;
        }
        let status = fmi2GetDirectionalDerivative(self.c, unknowns.as_ptr().cast(), 2, &vr::SEAT_AZ.get(), 1, &1.0, out.as_mut_ptr());
        let expect = match self.s {
            S::Init if self.extreme => Expect::OkOrError,
            S::Error => Expect::OkOrError,
            _ => Expect::Ok,
        };
        let allowed = self.may_get();
        self.check("fmi2GetDirectionalDerivative", status, self.gate(allowed, expect));
        if status == fmi2OK && !self.extreme {
            assert!(out.iter().all(|d| d.is_finite()), "non-finite directional derivatives: {out:?}");
        }
    }

    fn debug_logging_bad(&mut self, rng: &mut Rng) {
        let status = if rng.chance(0.5) {
            let bogus = [cstr("logNonsense")];
            let p: Vec<*const c_char> = bogus.iter().map(|c| c.as_ptr()).collect();
            fmi2SetDebugLogging(self.c, fmi2True, 1, p.as_ptr())
        } else {
            fmi2SetDebugLogging(self.c, fmi2True, 2, null())
        };
        self.check("fmi2SetDebugLogging", status, Expect::Refused(fmi2Error));
    }

    fn get_fmu_state(&mut self) {
        let mut state: fmi2FMUstate = null_mut();
        let status = fmi2GetFMUstate(self.c, &mut state);
        self.check("fmi2GetFMUstate", status, Expect::Ok);
        assert!(!state.is_null());
        self.saved.push(Saved { state, s: self.s, time: self.time, extreme: self.extreme });
        if self.saved.len() > 6 {
            let mut oldest = self.saved.remove(0);
            let status = fmi2FreeFMUstate(self.c, &mut oldest.state);
            self.check("fmi2FreeFMUstate", status, Expect::Ok);
            assert!(oldest.state.is_null(), "fmi2FreeFMUstate sets the state to NULL");
        }
    }

    fn set_fmu_state(&mut self, rng: &mut Rng) {
        if self.saved.is_empty() {
            return;
        }
        let i = rng.below(self.saved.len());
        let status = fmi2SetFMUstate(self.c, self.saved[i].state);
        self.check("fmi2SetFMUstate", status, Expect::Ok);
        let saved = &self.saved[i];
        (self.s, self.time, self.extreme) = (saved.s, saved.time, saved.extreme);
    }

    fn serialize_round_trip(&mut self, rng: &mut Rng) {
        if self.saved.is_empty() {
            return;
        }
        let i = rng.below(self.saved.len());
        let state = self.saved[i].state;
        let mut size = 0usize;
        let status = fmi2SerializedFMUstateSize(self.c, state, &mut size);
        self.check("fmi2SerializedFMUstateSize", status, Expect::Ok);
        let mut bytes = vec![0 as fmi2Byte; size];
        let status = fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size - 1);
        self.check("fmi2SerializeFMUstate", status, Expect::Refused(fmi2Error));
        let status = fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size);
        self.check("fmi2SerializeFMUstate", status, Expect::Ok);
        // Damaged copies are refused: truncated, bit-flipped header, garbage.
        let mut damaged = bytes.clone();
        let cut = rng.below(size.max(1));
        let mut out: fmi2FMUstate = null_mut();
        let status = fmi2DeSerializeFMUstate(self.c, damaged.as_ptr(), cut, &mut out);
        self.check("fmi2DeSerializeFMUstate", status, Expect::Refused(fmi2Error));
        damaged[0] ^= 0x40;
        let status = fmi2DeSerializeFMUstate(self.c, damaged.as_ptr(), size, &mut out);
        self.check("fmi2DeSerializeFMUstate", status, Expect::Refused(fmi2Error));
        assert!(out.is_null());
        let status = fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), size, &mut out);
        self.check("fmi2DeSerializeFMUstate", status, Expect::Ok);
        let saved = &self.saved[i];
        let (s, time, extreme) = (saved.s, saved.time, saved.extreme);
        self.saved.push(Saved { state: out, s, time, extreme });
    }

    fn fmu_state_bad(&mut self, rng: &mut Rng) {
        let foreign = self.foreign.as_mut() as *mut Foreign as fmi2FMUstate;
        let mut foreign_slot = foreign;
        let mut size = 0usize;
        let mut bytes = [0 as fmi2Byte; 16];
        let (function, status, expect) = match rng.below(9) {
            0 => ("fmi2GetFMUstate", fmi2GetFMUstate(self.c, null_mut()), Expect::Refused(fmi2Error)),
            1 => ("fmi2GetFMUstate", fmi2GetFMUstate(self.c, &mut foreign_slot), Expect::Refused(fmi2Error)),
            2 => ("fmi2SetFMUstate", fmi2SetFMUstate(self.c, null_mut()), Expect::Refused(fmi2Error)),
            3 => ("fmi2SetFMUstate", fmi2SetFMUstate(self.c, foreign), Expect::Refused(fmi2Error)),
            4 => ("fmi2FreeFMUstate", fmi2FreeFMUstate(self.c, &mut foreign_slot), Expect::Refused(fmi2Error)),
            // The standard: a NULL pointer (or NULL state) to free is ignored.
            5 => ("fmi2FreeFMUstate", fmi2FreeFMUstate(self.c, null_mut()), Expect::Ok),
            6 => ("fmi2SerializedFMUstateSize", fmi2SerializedFMUstateSize(self.c, foreign, &mut size), Expect::Refused(fmi2Error)),
            7 => ("fmi2SerializeFMUstate", fmi2SerializeFMUstate(self.c, null_mut(), bytes.as_mut_ptr(), 16), Expect::Refused(fmi2Error)),
            _ => {
                let mut out: fmi2FMUstate = null_mut();
                ("fmi2DeSerializeFMUstate", fmi2DeSerializeFMUstate(self.c, null(), 100, &mut out), Expect::Refused(fmi2Error))
            }
        };
        self.check(function, status, expect);
        assert_eq!(foreign_slot, foreign, "a refused call must not touch the caller's pointer");
        assert!(self.foreign.0.iter().all(|&b| b == 0x5a), "foreign memory was written");
    }

    fn not_an_instance(&mut self, rng: &mut Rng) {
        let c = if rng.chance(0.5) { null_mut() } else { self.foreign.as_mut() as *mut Foreign as fmi2Component };
        let mut y = 0.0;
        match rng.below(6) {
            0 => self.check_no_instance("fmi2DoStep", fmi2DoStep(c, 0.0, STEP, fmi2True)),
            1 => self.check_no_instance("fmi2GetReal", fmi2GetReal(c, &vr::L5S1_FC.get(), 1, &mut y)),
            2 => self.check_no_instance("fmi2Reset", fmi2Reset(c)),
            3 => self.check_no_instance("fmi2SetupExperiment", fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)),
            4 => self.check_no_instance("fmi2Terminate", fmi2Terminate(c)),
            _ => {
                fmi2FreeInstance(c); // ignored
                self.calls += 1;
            }
        }
        assert!(self.foreign.0.iter().all(|&b| b == 0x5a), "foreign memory was written");
    }

    fn instantiate_bad(&mut self, rng: &mut Rng) {
        let (name, guid, location) = (cstr("bad"), cstr(GUID), cstr("file:///tmp/r"));
        let wrong_guid = cstr("{00000000-0000-0000-0000-000000000000}");
        let remote = cstr("file://elsewhere.example/tmp/r");
        let http = cstr("http://localhost/r");
        let c = match rng.below(6) {
            0 => self.raw_instantiate(null(), fmi2CoSimulation, guid.as_ptr(), location.as_ptr()),
            1 => self.raw_instantiate(name.as_ptr(), fmi2CoSimulation, null(), location.as_ptr()),
            2 => self.raw_instantiate(name.as_ptr(), fmi2CoSimulation, wrong_guid.as_ptr(), location.as_ptr()),
            3 => self.raw_instantiate(name.as_ptr(), fmi2ModelExchange, guid.as_ptr(), location.as_ptr()),
            4 => self.raw_instantiate(name.as_ptr(), 7, guid.as_ptr(), location.as_ptr()),
            _ => self.raw_instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), if rng.chance(0.5) { remote.as_ptr() } else { http.as_ptr() }),
        };
        self.calls += 1;
        assert!(c.is_null(), "fmi2Instantiate accepted bad arguments");
        let messages = self.log.take();
        assert!(
            messages.iter().any(|m| m.status == fmi2Error && m.text.starts_with("fmi2Instantiate: ") && m.text.len() > 20),
            "refused fmi2Instantiate without a message: {messages:?}"
        );
        *self.refused.entry("fmi2Instantiate").or_default() += 1;
    }

    fn reset(&mut self) {
        let status = fmi2Reset(self.c);
        self.check("fmi2Reset", status, Expect::Ok);
        self.s = S::Instantiated;
        self.time = 0.0;
        self.extreme = false;
    }

    fn free_and_instantiate(&mut self) {
        fmi2FreeInstance(self.c);
        self.calls += 1;
        // FMU states outlive the instance that made them and can be given to the new one.
        self.instantiate();
    }

    fn free_saved(&mut self) {
        for mut saved in std::mem::take(&mut self.saved) {
            let status = fmi2FreeFMUstate(self.c, &mut saved.state);
            self.check("fmi2FreeFMUstate", status, Expect::Ok);
        }
    }
}

/// Outputs after `n` steps of a fixed excitation from a freshly initialized state.
fn reference_run(h: &mut Harness, n: usize) -> Vec<[f64; 14]> {
    let mut rows = Vec::with_capacity(n);
    for k in 0..n {
        let t = k as f64 * STEP;
        let u = [0.3 * (7.0 * t).sin(), (2.0 * std::f64::consts::PI * 4.0 * t).sin(), 0.0, 0.0];
        assert_eq!(fmi2SetReal(h.c, INPUT_VRS.as_ptr().cast(), 4, u.as_ptr()), fmi2OK, "{:?}", h.log.take());
        assert_eq!(fmi2DoStep(h.c, t, STEP, fmi2True), fmi2OK, "{:?}", h.log.take());
        let mut y = [0.0; 14];
        assert_eq!(fmi2GetReal(h.c, OUTPUT_VRS.as_ptr().cast(), 14, y.as_mut_ptr()), fmi2OK);
        rows.push(y);
    }
    rows
}

fn fresh_reference(n: usize) -> Vec<[f64; 14]> {
    let mut h = Harness::new();
    h.initialize();
    let rows = reference_run(&mut h, n);
    fmi2FreeInstance(h.c);
    rows
}

#[test]
fn random_call_sequences_never_crash_and_every_refusal_is_logged() {
    let seed = std::env::var("ABUSE_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x5eed_0005_u64);
    let actions = if cfg!(debug_assertions) { 2000 } else { 20_000 };
    let mut rng = Rng(seed);
    let mut h = Harness::new();
    let mut visited = BTreeMap::new();

    for _ in 0..actions {
        *visited.entry(format!("{:?}", h.s)).or_insert(0usize) += 1;
        // Bias towards the productive paths so that all states are visited often.
        if h.s == S::Error && rng.chance(0.85) {
            match rng.below(4) {
                0 => h.free_and_instantiate(),
                1 => h.set_fmu_state(&mut rng),
                _ => h.reset(),
            }
            continue;
        }
        if h.s == S::Instantiated && rng.chance(0.4) {
            if rng.chance(0.3) {
                // Stay in initialization mode for the next calls.
                let status = fmi2EnterInitializationMode(h.c);
                h.check("fmi2EnterInitializationMode", status, Expect::Ok);
                h.s = S::Init;
            } else {
                h.initialize();
            }
            continue;
        }
        match rng.below(27) {
            0..=5 => {
                if rng.chance(0.5) {
                    h.set_input(&mut rng);
                }
                h.step(&mut rng, STEP);
            }
            6 => {
                let size = rng.pick(&[2.5e-4, 5e-324, 1e-3, 1e6, 1e308]);
                h.step(&mut rng, size)
            }
            7 => h.step_bad(&mut rng),
            8 => h.set_input(&mut rng),
            9 => h.set_input_derivatives(&mut rng),
            10 => h.set_parameter(&mut rng),
            11 => h.wrong_type_or_reference(&mut rng),
            12 => h.null_arrays(&mut rng),
            13 => h.get_outputs(),
            14 => h.status_queries(&mut rng),
            15 => h.unsupported(&mut rng),
            16 => h.debug_logging_bad(&mut rng),
            17 => h.get_fmu_state(),
            18 => h.set_fmu_state(&mut rng),
            19 => h.serialize_round_trip(&mut rng),
            20 => h.fmu_state_bad(&mut rng),
            21 => h.not_an_instance(&mut rng),
            22 => {
                if rng.chance(0.3) {
                    h.instantiate_bad(&mut rng)
                } else if rng.chance(0.5) {
                    h.setup_experiment_bad(&mut rng)
                } else {
                    h.state_transition_any(&mut rng)
                }
            }
            24 => h.step(&mut rng, 1e308), // the exponential overflows: discarded
            25 => {
                let status = fmi2Terminate(h.c);
                let allowed = h.s != S::Error;
                h.check("fmi2Terminate", status, h.gate(allowed, Expect::Ok));
                if status == fmi2OK {
                    h.s = S::Terminated;
                }
            }
            _ => {
                if rng.chance(0.15) {
                    h.free_and_instantiate()
                } else if rng.chance(0.3) {
                    h.reset()
                } else {
                    h.get_outputs()
                }
            }
        }
    }

    // Whatever happened, Reset leads back to a model that runs exactly like a fresh one.
    h.free_saved();
    h.reset();
    h.initialize();
    assert_eq!(h.s, S::StepComplete);
    let after_abuse = reference_run(&mut h, 200);
    fmi2FreeInstance(h.c);
    assert_eq!(after_abuse, fresh_reference(200), "after the abuse and fmi2Reset the model runs differently");

    let refused: usize = h.refused.values().sum();
    let accepted: usize = h.accepted.values().sum();
    eprintln!(
        "abuse suite (seed {seed:#x}): {actions} actions, {} calls, {accepted} accepted, {refused} refused, \
         {} steps discarded, {} panics caught inside the FMU\nstates visited: {visited:?}\nrefused per function: {:#?}",
        h.calls, h.discarded_steps, h.panics_caught, h.refused
    );
    assert!(h.calls > 2000, "only {} calls", h.calls);
    for state in ["Instantiated", "Init", "StepComplete", "StepFailed", "Terminated", "Error"] {
        assert!(visited.get(state).copied().unwrap_or(0) > 0, "state {state} never visited: {visited:?}");
    }
    assert_eq!(h.panics_caught, 0, "a call panicked inside the FMU (caught, but a bug)");
}
