//! Shared by the FMI tests: a damped mass-spring test model served through
//! `seated_human::fmi::instantiate_registered`, a capturing logger, and small wrappers.
#![allow(dead_code)]

use seated_human::cosim::ValueReference;
use seated_human::cosim::registry::RegisteredModel;
use seated_human::cosim::{CoSimulation, InputDerivatives, ModelError, Values};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

include!(concat!(env!("OUT_DIR"), "/test_model_descriptions.rs"));

pub use mass_spring::vr;

pub static MASS_SPRING: RegisteredModel = RegisteredModel { description: &mass_spring::DESCRIPTION, factory: create };

/// m ẍ + c ẋ + k x = F, integrated with fixed substeps (deterministic, so state round trips
/// can be compared bit for bit).
pub struct MassSpring {
    mass: f64,
    stiffness: f64,
    damping: f64,
    fault: i32,
    use_input_derivatives: bool,
    position: f64,
    velocity: f64,
}

fn create(values: &Values, _context: &seated_human::cosim::ModelContext) -> Result<Box<dyn CoSimulation>, ModelError> {
    let mut model = MassSpring {
        mass: values.real(vr::MASS),
        stiffness: 0.0,
        damping: 0.0,
        fault: 0,
        use_input_derivatives: true,
        position: values.real(vr::X0),
        velocity: 0.0,
    };
    model.retune(values, _context)?;
    Ok(Box::new(model))
}

impl CoSimulation for MassSpring {
    fn retune(&mut self, values: &Values, _context: &seated_human::cosim::ModelContext) -> Result<(), ModelError> {
        let stiffness = values.real(vr::STIFFNESS);
        if stiffness == 0.0 {
            return Err(ModelError::InvalidValue { variable: "stiffness".into(), message: "must be positive".into() });
        }
        self.stiffness = stiffness;
        self.damping = values.real(vr::DAMPING);
        self.fault = values.integer(vr::FAULT);
        self.use_input_derivatives = values.boolean(vr::USE_INPUT_DERIVATIVES);
        Ok(())
    }

    fn write_outputs(&self, values: &mut Values) {
        let force = values.real(vr::FORCE);
        values.set_real(vr::X, self.position);
        values.set_real(vr::V, self.velocity);
        values.set_real(vr::A, (force - self.stiffness * self.position - self.damping * self.velocity) / self.mass);
        values.set_real(vr::NATURAL_FREQUENCY, (self.stiffness / self.mass).sqrt() / std::f64::consts::TAU);
    }

    fn do_step(&mut self, _t: f64, h: f64, values: &Values, derivatives: &InputDerivatives) -> Result<(), ModelError> {
        match self.fault {
            1 => panic!("fault injected: panic in do_step"),
            2 => return Err(ModelError::InvalidValue { variable: "force".into(), message: "fault injected".into() }),
            3 => return Err(ModelError::Failed("fault injected: failure in do_step".into())),
            _ => {}
        }
        let (f, df, ddf) = (
            values.real(vr::FORCE),
            derivatives.get(vr::FORCE, 1),
            derivatives.get(vr::FORCE, 2),
        );
        let substeps = (h / 1e-4).ceil().max(1.0) as usize;
        let dt = h / substeps as f64;
        for i in 0..substeps {
            let tau = i as f64 * dt;
            let force = if self.use_input_derivatives { f + df * tau + 0.5 * ddf * tau * tau } else { f };
            let a = (force - self.stiffness * self.position - self.damping * self.velocity) / self.mass;
            self.velocity += a * dt;
            self.position += self.velocity * dt;
        }
        Ok(())
    }

    fn state(&self) -> Vec<f64> {
        vec![self.position, self.velocity]
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), ModelError> {
        match state {
            [x, v] => {
                self.position = *x;
                self.velocity = *v;
                Ok(())
            }
            _ => Err(ModelError::Failed(format!("state of {} numbers, expected 2", state.len()))),
        }
    }
}

/// One logged message.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

/// Messages of one instance, reached through `componentEnvironment`.
#[derive(Default)]
pub struct Log {
    pub messages: Mutex<Vec<Message>>,
}

impl Log {
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut self.messages.lock().unwrap())
    }

    /// Whether a message with this status contains `text` (and drops all messages).
    pub fn has(&self, status: fmi2Status, text: &str) -> bool {
        let messages = self.take();
        let found = messages.iter().any(|m| m.status == status && m.text.contains(text));
        if !found {
            eprintln!("no {status:?} message containing {text:?} in {messages:#?}");
        }
        found
    }
}

/// The importer's logger as the tests implement it. The FMU calls the C-variadic
/// `fmi2CallbackLogger` as `(env, name, status, category, "%s", message)`; stable Rust
/// cannot define a C-variadic function, but on x86_64 (System V and Windows) and aarch64
/// Linux the first variadic argument travels in the same register as a sixth fixed
/// pointer argument, so this non-variadic function receives the message correctly. This is
/// for tests on these platforms only, not a pattern for importers.
unsafe extern "C" fn capturing_logger(
    environment: fmi2ComponentEnvironment,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    let text = |p: *const c_char| if p.is_null() { "(NULL)".to_string() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    assert_eq!(text(format), "%s", "the FMU must log with the format \"%s\"");
    let log = &*(environment as *const Log);
    log.messages.lock().unwrap().push(Message {
        instance: text(instance_name),
        status,
        category: text(category),
        text: text(message),
    });
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    // SAFETY: same ABI as the variadic logger for the one string argument (see above).
    let logger: fmi2CallbackLogger = unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char),
            fmi2CallbackLogger,
        >(capturing_logger)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

/// Instantiates the mass-spring model with `log` as logger; `guid` defaults to the right one.
pub fn instantiate_with(log: &Log, guid: &str, resource_location: Option<&str>, fmu_type: fmi2Type) -> fmi2Component {
    let callbacks = callbacks(log);
    let name = CString::new("mass spring").unwrap();
    let guid = CString::new(guid).unwrap();
    let location = resource_location.map(|l| CString::new(l).unwrap());
    // SAFETY: valid strings and callbacks, alive for the call (the FMU copies them).
    unsafe {
        instantiate_registered(
            &MASS_SPRING,
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            location.as_ref().map_or(std::ptr::null(), |l| l.as_ptr()),
            &callbacks,
            fmi2False,
            fmi2False,
        )
    }
}

pub fn instantiate(log: &Log) -> fmi2Component {
    let c = instantiate_with(log, mass_spring::GUID, Some("file:///tmp/mass_spring/resources"), fmi2CoSimulation);
    assert!(!c.is_null(), "{:?}", log.take());
    c
}

/// Instantiated, set up from t = 0, initialized: ready for `fmi2DoStep`.
pub fn initialized(log: &Log) -> fmi2Component {
    let c = instantiate(log);
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    c
}

pub fn get_real(c: fmi2Component, vr: ValueReference) -> f64 {
    let mut value = f64::NAN;
    assert_eq!(fmi2GetReal(c, &vr.get(), 1, &mut value), fmi2Status::fmi2OK);
    value
}

pub fn set_real(c: fmi2Component, vr: ValueReference, value: f64) -> fmi2Status {
    fmi2SetReal(c, &vr.get(), 1, &value)
}

pub fn set_integer(c: fmi2Component, vr: ValueReference, value: i32) -> fmi2Status {
    fmi2SetInteger(c, &vr.get(), 1, &value)
}

/// A registered FMU of this library (chosen by its GUID), instantiated for co-simulation with
/// `log` as logger; panics with the logged messages when refused.
pub fn instantiate_fmu(log: &Log, guid: &str) -> fmi2Component {
    let callbacks = callbacks(log);
    let name = CString::new("instance").unwrap();
    let guid = CString::new(guid).unwrap();
    let location = CString::new("file:///tmp/fmu/resources").unwrap();
    let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), location.as_ptr(), &callbacks, fmi2False, fmi2False);
    assert!(!c.is_null(), "{:?}", log.take());
    c
}

/// [`instantiate_fmu`], the real parameters set, set up from t = 0 and initialized.
pub fn initialized_fmu(log: &Log, guid: &str, parameters: &[(ValueReference, f64)]) -> fmi2Component {
    let c = instantiate_fmu(log, guid);
    for (r, v) in parameters {
        assert_eq!(fmi2SetReal(c, &r.get(), 1, v), fmi2Status::fmi2OK, "vr {r}: {:?}", log.take());
    }
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    c
}

/// The real values of `vrs`, in order.
pub fn get_reals(c: fmi2Component, vrs: &[ValueReference]) -> Vec<f64> {
    let mut values = vec![f64::NAN; vrs.len()];
    assert_eq!(fmi2GetReal(c, vrs.as_ptr().cast(), vrs.len(), values.as_mut_ptr()), fmi2Status::fmi2OK);
    values
}
