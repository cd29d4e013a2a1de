//! The exported FMI 2.0 functions (25 common + 9 co-simulation). Each one converts its C
//! arguments, null-checks every pointer, and runs its body through [`run`], which enforces
//! the call order, catches panics and logs failures.
//!
//! The functions are safe `extern "C"` functions that dereference raw pointers: the FMI
//! standard is their contract (valid pointers or NULL, which is checked), as for any C API.
#![allow(non_snake_case, non_upper_case_globals, clippy::not_unsafe_ptr_arg_deref)]

use super::instance::{error, discard, FmiResult, Instance, INSTANCE_MARKER};
use super::logger::Logger;
use super::resource_location::parse_resource_location;
use super::snapshot::{BoxedSnapshot, Snapshot, SNAPSHOT_MARKER};
use super::state_machine::{is_allowed, Call, InstanceState};
use super::types::*;
use crate::cosim::registry::{self, RegisteredModel};
use crate::cosim::{Value, ValueReference, ValueType};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi2Status::*;

/// The text of a panic payload (`panic!` with a literal or a formatted message).
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".into())
}

/// The instance behind a component pointer, or `None` for NULL or memory that is not an
/// instance of this library.
///
/// # Safety
/// `component` is NULL or was returned by `fmi2Instantiate` and not freed.
unsafe fn instance_mut<'a>(component: fmi2Component) -> Option<&'a mut Instance> {
    let instance = (component as *mut Instance).as_mut()?;
    (instance.marker == INSTANCE_MARKER).then_some(instance)
}

/// The common frame of every instance function: checks the component, logs the call
/// under `logCalls`, checks the call order, runs `body` with panics caught, logs a failure
/// and moves the instance to the error state when the result is `fmi2Error` or worse.
fn run(
    component: fmi2Component,
    function: &str,
    call: Call,
    arguments: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance) -> FmiResult,
) -> fmi2Status {
    // SAFETY: the importer passes what fmi2Instantiate returned (checked for NULL and for
    // the marker inside).
    let Some(instance) = (unsafe { instance_mut(component) }) else {
        return fmi2Error; // no instance, so no logger to say so
    };
    // One frame catches a panic of the body and of the logging (a master's every call pays
    // for one, not two).
    let finished = catch_unwind(AssertUnwindSafe(|| {
        if instance.logger.calls_enabled() {
            instance.logger.log(fmi2OK, "logCalls", &format!("{function}({})", arguments()));
        }
        let outcome = if is_allowed(call, instance.state) {
            body(&mut *instance)
        } else {
            let why = if call == Call::CancelStep { " (fmi2DoStep always completes synchronously)" } else { "" };
            Err(error(format!("{function} is not allowed in state {}{why}", instance.state.name())))
        };
        match outcome {
            Ok(status) => status,
            Err(failure) => {
                instance.logger.log_status(failure.status, &format!("{function}: {}", failure.message));
                if failure.status >= fmi2Error && failure.status != fmi2Pending {
                    instance.state = InstanceState::Error;
                }
                failure.status
            }
        }
    }));
    finished.unwrap_or_else(|payload| {
        let message = format!("{function}: internal error (panic): {}", panic_message(payload.as_ref()));
        // A logger that panicked once may again: the instance still goes to the error state.
        let _ = catch_unwind(AssertUnwindSafe(|| instance.logger.log_status(fmi2Error, &message)));
        instance.state = InstanceState::Error;
        fmi2Error
    })
}

/// `n` elements at `pointer`; NULL is accepted for `n == 0` only.
///
/// # Safety
/// A non-NULL `pointer` points at `n` valid elements.
#[inline]
unsafe fn input_slice<'a, T>(pointer: *const T, n: usize, name: &str) -> FmiResult<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if pointer.is_null() {
        Err(error(format!("argument {name} is NULL, but {n} elements were announced")))
    } else {
        Ok(std::slice::from_raw_parts(pointer, n))
    }
}

/// The `n` value references at `pointer` (an importer's `fmi2ValueReference` array),
/// converted in place; NULL is accepted for `n == 0` only.
///
/// # Safety
/// A non-NULL `pointer` points at `n` valid elements.
#[inline]
unsafe fn value_references<'a>(pointer: *const fmi2ValueReference, n: usize, name: &str) -> FmiResult<&'a [ValueReference]> {
    Ok(super::value_references::from_raw(input_slice(pointer, n, name)?))
}

/// # Safety
/// A non-NULL `pointer` points at `n` writable elements.
#[inline]
unsafe fn output_slice<'a, T>(pointer: *mut T, n: usize, name: &str) -> FmiResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if pointer.is_null() {
        Err(error(format!("argument {name} is NULL, but {n} elements were announced")))
    } else {
        Ok(std::slice::from_raw_parts_mut(pointer, n))
    }
}

/// # Safety
/// A non-NULL `pointer` is a NUL-terminated string.
unsafe fn required_str<'a>(pointer: fmi2String, name: &str) -> FmiResult<&'a str> {
    if pointer.is_null() {
        return Err(error(format!("argument {name} is NULL")));
    }
    CStr::from_ptr(pointer).to_str().map_err(|_| error(format!("argument {name} is not UTF-8")))
}

/// # Safety
/// A non-NULL `pointer` points at a writable `T`.
unsafe fn output<'a, T>(pointer: *mut T, name: &str) -> FmiResult<&'a mut T> {
    pointer.as_mut().ok_or_else(|| error(format!("argument {name} is NULL")))
}

/// The snapshot behind an `fmi2FMUstate`, or an error for NULL or foreign memory.
///
/// # Safety
/// `state` is NULL or was returned by this library and not freed.
unsafe fn snapshot_mut<'a>(state: fmi2FMUstate) -> FmiResult<&'a mut BoxedSnapshot> {
    let boxed = (state as *mut BoxedSnapshot).as_mut().ok_or_else(|| error("argument FMUstate is NULL"))?;
    if boxed.marker == SNAPSHOT_MARKER {
        Ok(boxed)
    } else {
        Err(error("FMUstate is not an FMU state of this library (or was freed)"))
    }
}

// ---------------------------------------------------------------------------------------
// Inquire platform and version; logging.

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    run(
        c,
        "fmi2SetDebugLogging",
        Call::SetDebugLogging,
        || format!("loggingOn = {loggingOn}, nCategories = {nCategories}"),
        |instance| {
            let pointers = unsafe { input_slice(categories, nCategories, "categories")? };
            let names = pointers
                .iter()
                .map(|&p| unsafe { required_str(p, "categories[i]") }.map(str::to_string))
                .collect::<FmiResult<Vec<String>>>()?;
            instance.logger.set_debug_logging(loggingOn != fmi2False, &names).map_err(|e| error(e.to_string()))?;
            Ok(fmi2OK)
        },
    )
}

// ---------------------------------------------------------------------------------------
// Creation and destruction.

#[no_mangle]
pub extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: arguments as the standard defines them, each checked for NULL inside.
    unsafe {
        instantiate(
            registry::find_by_guid,
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            visible,
            loggingOn,
        )
    }
}

/// `fmi2Instantiate` for a given model instead of one found in [`registry::models`]: lets
/// tests (and future hosts) serve models that are not in the registry. The GUID is still
/// compared with the model's.
///
/// # Safety
/// The arguments are those of `fmi2Instantiate`: NULL or valid C strings, NULL or a valid
/// callback structure.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_registered(
    model: &'static RegisteredModel,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    instantiate(|_| Some(model), instance_name, fmu_type, fmu_guid, fmu_resource_location, functions, visible, logging_on)
}

#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    find_model: impl FnOnce(&str) -> Option<&'static RegisteredModel>,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let created = catch_unwind(AssertUnwindSafe(|| {
        let callbacks = functions.as_ref();
        let name_for_messages = if instance_name.is_null() {
            "(NULL)".to_string()
        } else {
            CStr::from_ptr(instance_name).to_string_lossy().into_owned()
        };
        let refuse = |categories, message: String| {
            Logger::new(callbacks, &name_for_messages, categories, false)
                .log(fmi2Error, "logStatusError", &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        let name = match required_str(instance_name, "instanceName") {
            Ok(name) => name,
            Err(e) => return refuse(&[], e.into_message()),
        };
        let guid = match required_str(fmu_guid, "fmuGUID") {
            Ok(guid) => guid,
            Err(e) => return refuse(&[], e.into_message()),
        };
        let Some(model) = find_model(guid) else {
            let served: Vec<String> = registry::models()
                .iter()
                .map(|m| format!("{} {}", m.description.model_identifier, m.description.guid))
                .collect();
            return refuse(
                &[],
                format!(
                    "no model with GUID {guid} in this library (it serves: {}); the modelDescription.xml \
                     does not belong to this binary",
                    if served.is_empty() { "none".to_string() } else { served.join(", ") }
                ),
            );
        };
        let description = model.description;
        if description.guid != guid {
            return refuse(
                description.log_categories,
                format!(
                    "GUID mismatch: the importer passed {guid}, this binary implements {} {}; the FMU was \
                     packaged with a modelDescription.xml that does not belong to this library",
                    description.model_identifier, description.guid
                ),
            );
        }
        match fmu_type {
            fmi2CoSimulation => {}
            fmi2ModelExchange => {
                return refuse(
                    description.log_categories,
                    format!("{} supports co-simulation only, not model exchange", description.model_identifier),
                )
            }
            other => return refuse(description.log_categories, format!("unknown fmuType {other}")),
        }
        let location = if fmu_resource_location.is_null() {
            None
        } else {
            match CStr::from_ptr(fmu_resource_location).to_str() {
                Ok(text) => Some(text),
                Err(_) => return refuse(description.log_categories, "fmuResourceLocation is not UTF-8".into()),
            }
        };
        let resource_dir = match parse_resource_location(location) {
            Ok(dir) => dir,
            Err(e) => return refuse(description.log_categories, e.to_string()),
        };
        let logger = Logger::new(callbacks, name, description.log_categories, logging_on != fmi2False);
        logger.log(
            fmi2OK,
            "logEvents",
            &format!(
                "instantiated {} (resources: {})",
                description.model_identifier,
                resource_dir.as_ref().map_or("none".to_string(), |d| d.display().to_string())
            ),
        );
        let instance = match Instance::from_resources(model, logger, resource_dir) {
            Ok(instance) => Box::new(instance),
            Err(e) => return refuse(description.log_categories, e.to_string()),
        };
        Box::into_raw(instance) as fmi2Component
    }));
    created.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or an instance of fmi2Instantiate (checked by the marker).
        if let Some(instance) = unsafe { instance_mut(c) } {
            if instance.logger.calls_enabled() {
                instance.logger.log(fmi2OK, "logCalls", "fmi2FreeInstance()");
            }
            instance.marker = 0;
            // SAFETY: the pointer came from Box::into_raw in fmi2Instantiate.
            drop(unsafe { Box::from_raw(c as *mut Instance) });
        }
    }));
}

// ---------------------------------------------------------------------------------------
// Initialization, termination, reset.

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    run(
        c,
        "fmi2SetupExperiment",
        Call::SetupExperiment,
        || format!("toleranceDefined = {toleranceDefined}, tolerance = {tolerance}, startTime = {startTime}, stopTimeDefined = {stopTimeDefined}, stopTime = {stopTime}"),
        |instance| {
            instance.setup_experiment(
                (toleranceDefined != fmi2False).then_some(tolerance),
                startTime,
                (stopTimeDefined != fmi2False).then_some(stopTime),
            )
        },
    )
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    run(c, "fmi2EnterInitializationMode", Call::EnterInitializationMode, String::new, |i| {
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    run(c, "fmi2ExitInitializationMode", Call::ExitInitializationMode, String::new, |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    run(c, "fmi2Terminate", Call::Terminate, String::new, |i| i.terminate())
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    run(c, "fmi2Reset", Call::Reset, String::new, |i| {
        i.reset();
        Ok(fmi2OK)
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values.

fn get_values<T>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    value_type: ValueType,
    mut write: impl FnMut(&mut T, &Value),
) -> fmi2Status {
    run(c, function, Call::GetValues, || format!("nvr = {nvr}"), |instance| {
        let references = unsafe { value_references(vr, nvr, "vr")? };
        let out = unsafe { output_slice(value, nvr, "value")? };
        instance.get_values(references, value_type, |i, v| write(&mut out[i], v))
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    get_values(c, "fmi2GetReal", vr, nvr, value, ValueType::Real, |slot, v| {
        if let Value::Real(x) = v {
            *slot = *x;
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status {
    get_values(c, "fmi2GetInteger", vr, nvr, value, ValueType::Integer, |slot, v| {
        if let Value::Integer(i) = v {
            *slot = *i;
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status {
    get_values(c, "fmi2GetBoolean", vr, nvr, value, ValueType::Boolean, |slot, v| {
        if let Value::Boolean(b) = v {
            *slot = if *b { fmi2True } else { fmi2False };
        }
    })
}

/// The returned strings stay valid until the next `fmi2GetString` on this instance.
#[no_mangle]
pub extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    run(c, "fmi2GetString", Call::GetValues, || format!("nvr = {nvr}"), |instance| {
        let references = unsafe { value_references(vr, nvr, "vr")? };
        let out = unsafe { output_slice(value, nvr, "value")? };
        let mut strings = Vec::with_capacity(nvr);
        instance.get_values(references, ValueType::String, |_, v| {
            if let Value::String(s) = v {
                strings.push(super::logger::c_string(s));
            }
        })?;
        // Moving the CStrings into the buffer keeps their heap data where it is.
        instance.string_buffer = strings;
        for (slot, s) in out.iter_mut().zip(&instance.string_buffer) {
            *slot = s.as_ptr();
        }
        Ok(fmi2OK)
    })
}

fn set_values<T: Copy>(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> FmiResult<Value>,
) -> fmi2Status {
    run(c, function, Call::SetValues, || format!("nvr = {nvr}"), |instance| {
        let references = unsafe { value_references(vr, nvr, "vr")? };
        let given = unsafe { input_slice(value, nvr, "value")? };
        instance.set_values(references, |i| convert(given[i]))
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    run(c, "fmi2SetReal", Call::SetValues, || format!("nvr = {nvr}"), |instance| {
        let references = unsafe { value_references(vr, nvr, "vr")? };
        let given = unsafe { input_slice(value, nvr, "value")? };
        instance.set_reals(references, given)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status {
    set_values(c, "fmi2SetInteger", vr, nvr, value, |i| Ok(Value::Integer(i)))
}

#[no_mangle]
pub extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", vr, nvr, value, |b| Ok(Value::Boolean(b != fmi2False)))
}

#[no_mangle]
pub extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
    set_values(c, "fmi2SetString", vr, nvr, value, |s| {
        Ok(Value::String(unsafe { required_str(s, "value[i]")? }.to_string()))
    })
}

// ---------------------------------------------------------------------------------------
// FMU state.

#[no_mangle]
pub extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    run(c, "fmi2GetFMUstate", Call::FmuState, String::new, |instance| {
        let target = unsafe { output(FMUstate, "FMUstate")? };
        let snapshot = instance.snapshot();
        if target.is_null() {
            *target = Box::into_raw(Box::new(BoxedSnapshot { marker: SNAPSHOT_MARKER, snapshot })) as fmi2FMUstate;
        } else {
            // The standard: a non-NULL state is one allocated before, to be overwritten.
            unsafe { snapshot_mut(*target)? }.snapshot = snapshot;
        }
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    run(c, "fmi2SetFMUstate", Call::FmuState, String::new, |instance| {
        let boxed = unsafe { snapshot_mut(FMUstate)? };
        instance.restore(&boxed.snapshot)
    })
}

#[no_mangle]
pub extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    run(c, "fmi2FreeFMUstate", Call::FmuState, String::new, |_| {
        let Some(target) = (unsafe { FMUstate.as_mut() }) else { return Ok(fmi2OK) };
        if target.is_null() {
            return Ok(fmi2OK);
        }
        let boxed = unsafe { snapshot_mut(*target)? };
        boxed.marker = 0;
        // SAFETY: allocated by Box::into_raw in fmi2GetFMUstate / fmi2DeSerializeFMUstate.
        drop(unsafe { Box::from_raw(boxed as *mut BoxedSnapshot) });
        *target = std::ptr::null_mut();
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    run(c, "fmi2SerializedFMUstateSize", Call::FmuState, String::new, |_| {
        let boxed = unsafe { snapshot_mut(FMUstate)? };
        *unsafe { output(size, "size")? } = boxed.snapshot.to_bytes().len();
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    run(c, "fmi2SerializeFMUstate", Call::FmuState, || format!("size = {size}"), |_| {
        let boxed = unsafe { snapshot_mut(FMUstate)? };
        let bytes = boxed.snapshot.to_bytes();
        if size < bytes.len() {
            return Err(error(format!(
                "buffer of {size} bytes is too small: the serialized state needs {} (fmi2SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        let out = unsafe { output_slice(serializedState as *mut u8, bytes.len(), "serializedState")? };
        out.copy_from_slice(&bytes);
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    run(c, "fmi2DeSerializeFMUstate", Call::FmuState, || format!("size = {size}"), |instance| {
        let bytes = unsafe { input_slice(serializedState as *const u8, size, "serializedState")? };
        let target = unsafe { output(FMUstate, "FMUstate")? };
        let snapshot = Snapshot::from_bytes(bytes, instance.model.description).map_err(|e| error(e.to_string()))?;
        if target.is_null() {
            *target = Box::into_raw(Box::new(BoxedSnapshot { marker: SNAPSHOT_MARKER, snapshot })) as fmi2FMUstate;
        } else {
            unsafe { snapshot_mut(*target)? }.snapshot = snapshot;
        }
        Ok(fmi2OK)
    })
}

// ---------------------------------------------------------------------------------------
// Derivatives.

/// dvUnknown = ∂(outputs)/∂(inputs) · dvKnown ([`Instance::directional_derivative`]);
/// dvUnknown is left as it was when the call is refused.
#[no_mangle]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    run(
        c,
        "fmi2GetDirectionalDerivative",
        Call::GetDirectionalDerivative,
        || format!("nUnknown = {nUnknown}, nKnown = {nKnown}"),
        |instance| {
            let unknowns = unsafe { value_references(vUnknown_ref, nUnknown, "vUnknown_ref")? };
            let knowns = unsafe { value_references(vKnown_ref, nKnown, "vKnown_ref")? };
            let dv_known = unsafe { input_slice(dvKnown, nKnown, "dvKnown")? };
            let dv_unknown = unsafe { output_slice(dvUnknown, nUnknown, "dvUnknown")? };
            instance.directional_derivative(unknowns, knowns, dv_known, dv_unknown)
        },
    )
}

#[no_mangle]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    run(c, "fmi2SetRealInputDerivatives", Call::SetRealInputDerivatives, || format!("nvr = {nvr}"), |instance| {
        let references = unsafe { value_references(vr, nvr, "vr")? };
        let orders = unsafe { input_slice(order, nvr, "order")? };
        let values = unsafe { input_slice(value, nvr, "value")? };
        instance.set_input_derivatives(references, orders, values)
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    run(c, "fmi2GetRealOutputDerivatives", Call::GetRealOutputDerivatives, String::new, |_| {
        Err(error("not supported (maxOutputDerivativeOrder=\"0\")"))
    })
}

// ---------------------------------------------------------------------------------------
// Stepping and status.

#[no_mangle]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    run(
        c,
        "fmi2DoStep",
        Call::DoStep,
        || format!("currentCommunicationPoint = {currentCommunicationPoint}, communicationStepSize = {communicationStepSize}, noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"),
        |instance| instance.do_step(currentCommunicationPoint, communicationStepSize),
    )
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    run(c, "fmi2CancelStep", Call::CancelStep, String::new, |_| Ok(fmi2OK))
}

fn no_such_status(kind: fmi2StatusKind, function: &str) -> FmiResult {
    Err(discard(match kind {
        fmi2PendingStatus => "no asynchronous step is pending (fmi2DoStep always completes synchronously)".to_string(),
        fmi2DoStepStatus | fmi2LastSuccessfulTime | fmi2Terminated => {
            format!("status kind {kind} is not provided by {function}")
        }
        _ => format!("unknown status kind {kind}"),
    }))
}

#[no_mangle]
pub extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    run(c, "fmi2GetStatus", Call::GetStatus, || format!("s = {s}"), |instance| {
        let out = unsafe { output(value, "value")? };
        match s {
            fmi2DoStepStatus => {
                *out = instance.last_step_status;
                Ok(fmi2OK)
            }
            _ => no_such_status(s, "fmi2GetStatus"),
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    run(c, "fmi2GetRealStatus", Call::GetStatus, || format!("s = {s}"), |instance| {
        let out = unsafe { output(value, "value")? };
        match s {
            fmi2LastSuccessfulTime => {
                *out = instance.time();
                Ok(fmi2OK)
            }
            _ => no_such_status(s, "fmi2GetRealStatus"),
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
    run(c, "fmi2GetIntegerStatus", Call::GetStatus, || format!("s = {s}"), |_| {
        unsafe { output(value, "value")? };
        no_such_status(s, "fmi2GetIntegerStatus")
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    run(c, "fmi2GetBooleanStatus", Call::GetStatus, || format!("s = {s}"), |_| {
        let out = unsafe { output(value, "value")? };
        match s {
            // The model never asks the master to end the simulation.
            fmi2Terminated => {
                *out = fmi2False;
                Ok(fmi2OK)
            }
            _ => no_such_status(s, "fmi2GetBooleanStatus"),
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    run(c, "fmi2GetStringStatus", Call::GetStatus, || format!("s = {s}"), |_| {
        unsafe { output(value, "value")? };
        no_such_status(s, "fmi2GetStringStatus")
    })
}
