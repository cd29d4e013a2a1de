//! One FMU instance in plain Rust: values, the model, time and call-order state. The
//! exported C functions (`super::exports`) only convert arguments and call these methods.

use super::logger::Logger;
use super::snapshot::Snapshot;
use super::state_machine::InstanceState;
use super::types::fmi2Status;
use crate::cosim::ModelContext;
use crate::cosim::registry::RegisteredModel;
use crate::cosim::{
    Causality, CoSimulation, InputDerivatives, ModelDescription, ModelError, Value, ValueReference, ValueType, Values, Variability, VariableSpec,
};
use std::ffi::CString;
use std::path::PathBuf;

/// A failed call: the status to return and the message to log, boxed so that a result
/// of the FMI layer is two machine words (returned in registers by the calls that succeed,
/// a master's every set, step and get).
#[derive(Debug, Clone, PartialEq)]
pub struct Failure(Box<FailureDetail>);

#[derive(Debug, Clone, PartialEq)]
pub struct FailureDetail {
    pub status: fmi2Status,
    pub message: String,
}

impl std::ops::Deref for Failure {
    type Target = FailureDetail;
    fn deref(&self) -> &FailureDetail {
        &self.0
    }
}

impl Failure {
    pub fn into_message(self) -> String {
        self.0.message
    }
}

pub type FmiResult<T = fmi2Status> = Result<T, Failure>;

pub fn error(message: impl Into<String>) -> Failure {
    Failure(Box::new(FailureDetail { status: fmi2Status::fmi2Error, message: message.into() }))
}

pub fn discard(message: impl Into<String>) -> Failure {
    Failure(Box::new(FailureDetail { status: fmi2Status::fmi2Discard, message: message.into() }))
}

/// Communication points of master and FMU agree if they differ by less than this relative
/// tolerance (masters accumulate `t += h`, which drifts by a few ulps per step) plus
/// [`TIME_ABSOLUTE_TOLERANCE`] around zero.
pub const TIME_RELATIVE_TOLERANCE: f64 = 1e-9;
pub const TIME_ABSOLUTE_TOLERANCE: f64 = 1e-12;

pub fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_RELATIVE_TOLERANCE * a.abs().max(b.abs()) + TIME_ABSOLUTE_TOLERANCE
}

/// Marks memory as an [`Instance`] (a cheap guard against a foreign pointer passed as
/// `fmi2Component`, e.g. an FMU state).
pub const INSTANCE_MARKER: u64 = u64::from_le_bytes(*b"SHinst\0\x01");

pub struct Instance {
    pub marker: u64,
    pub model: &'static RegisteredModel,
    pub logger: Logger,
    /// The unpacked `resources/` folder, if the importer gave one.
    pub resource_dir: Option<PathBuf>,
    pub state: InstanceState,
    pub(super) values: Values,
    /// The start values: the description's, or those of `resources/start_values.json`.
    pub(super) start_values: Values,
    pub(super) derivatives: InputDerivatives,
    pub(super) simulation: Option<Box<dyn CoSimulation>>,
    /// Parameters or inputs changed in initialization mode after the model was built on
    /// demand: it is built again before it is used.
    pub(super) simulation_stale: bool,
    /// The output and calculated-parameter values in `values` match the model.
    pub(super) outputs_current: bool,
    /// Bumped whenever the outputs go stale (a step, a set, a state restored); an output
    /// written singly records the generation it was written in (`output_written`, by
    /// variable index), so a repeated read within a step computes nothing.
    output_generation: u64,
    output_written: Vec<u64>,
    /// The variable indices of the references of the current set call (or a get call of
    /// more than [`SHORT_CALL`]), each looked up once; kept between calls so that a call
    /// allocates nothing after the first.
    resolved: Vec<usize>,
    /// The variable index of each value reference, by reference (`NO_VARIABLE`: none): a
    /// look-up per reference of a call instead of a search of the description's sorted list
    /// (empty when the references are too sparse for a table; the list is searched then).
    index_by_reference: Vec<u32>,
    pub(super) time: f64,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) last_step_status: fmi2Status,
    /// Strings returned by `fmi2GetString` stay valid until the next call of it.
    pub(super) string_buffer: Vec<CString>,
}

/// Most references a get call resolves on the stack (a longer call uses the instance's
/// `resolved` buffer).
const SHORT_CALL: usize = 16;

/// Marks a value reference of no variable in [`Instance`]'s table.
const NO_VARIABLE: u32 = u32::MAX;

/// Largest value reference a table by reference is made for (a description numbered beyond
/// it is searched instead).
const LARGEST_TABULATED_REFERENCE: u32 = 1 << 16;

/// The variable index of every value reference of `description`, by reference.
fn index_by_reference(description: &ModelDescription) -> Vec<u32> {
    let largest = description.value_reference_index.iter().map(|(r, _)| r.get()).max().unwrap_or(0);
    if largest > LARGEST_TABULATED_REFERENCE {
        return Vec::new();
    }
    let mut table = vec![NO_VARIABLE; largest as usize + 1];
    for &(reference, index) in description.value_reference_index {
        table[reference.get() as usize] = index;
    }
    table
}

impl Instance {
    /// A new instance at the start values of the description.
    pub fn new(model: &'static RegisteredModel, logger: Logger, resource_dir: Option<PathBuf>) -> Instance {
        Instance::with_start_values(model, logger, resource_dir, Values::new(model.description))
    }

    /// A new instance at the start values of the description and of the FMU's
    /// `resources/start_values.json`, if it has one (errors name the key and the file).
    pub fn from_resources(model: &'static RegisteredModel, logger: Logger, resource_dir: Option<PathBuf>) -> Result<Instance, super::start_values::StartValueError> {
        let start = super::start_values::start_values(model.description, resource_dir.as_deref())?;
        Ok(Instance::with_start_values(model, logger, resource_dir, start))
    }

    fn with_start_values(model: &'static RegisteredModel, logger: Logger, resource_dir: Option<PathBuf>, start_values: Values) -> Instance {
        let start_time = model.description.default_experiment.start_time.unwrap_or(0.0);
        Instance {
            marker: INSTANCE_MARKER,
            model,
            logger,
            resource_dir,
            state: InstanceState::Instantiated,
            values: start_values.clone(),
            start_values,
            derivatives: InputDerivatives::default(),
            simulation: None,
            simulation_stale: false,
            outputs_current: false,
            output_generation: 1,
            output_written: vec![0; model.description.variables.len()],
            resolved: Vec::new(),
            index_by_reference: index_by_reference(model.description),
            time: start_time,
            start_time,
            stop_time: None,
            last_step_status: fmi2Status::fmi2OK,
            string_buffer: Vec::new(),
        }
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    /// `fmi2Reset`: back to the instantiated state with the start values.
    pub fn reset(&mut self) {
        let model = self.model;
        let start_values = self.start_values.clone();
        let fresh = Instance::with_start_values(model, std::mem::replace(&mut self.logger, Logger::silent()), self.resource_dir.take(), start_values);
        *self = fresh;
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> FmiResult {
        if !start_time.is_finite() {
            return Err(error(format!("startTime {start_time} is not finite")));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return Err(error(format!("stopTime {stop} is not a finite time after startTime {start_time}")));
            }
        }
        if let Some(tolerance) = tolerance {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(error(format!("tolerance {tolerance} is not a positive number")));
            }
            // The model is stepped exactly (linear, discretised exactly): no tolerance to apply.
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.time = self.start_time;
        self.state = InstanceState::InitializationMode;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        self.ensure_simulation()?;
        self.state = InstanceState::StepComplete;
        Ok(fmi2Status::fmi2OK)
    }

    pub fn terminate(&mut self) -> FmiResult {
        self.state = InstanceState::Terminated;
        Ok(fmi2Status::fmi2OK)
    }

    fn context(&self, retuning: bool) -> ModelContext<'_> {
        ModelContext { resource_dir: self.resource_dir.as_deref(), retuning, start_values: Some(&self.start_values) }
    }

    /// Builds the model from the current values if there is none or it is stale, and
    /// writes the values in force (outputs, calculated parameters, and parameters a
    /// parameter file set) into the variables.
    pub(super) fn ensure_simulation(&mut self) -> FmiResult<()> {
        if self.simulation.is_none() || self.simulation_stale {
            let simulation = (self.model.factory)(&self.values, &self.context(false))
                .map_err(|e| error(format!("cannot build the model from these parameters: {e}")))?;
            simulation.write_outputs(&mut self.values);
            self.simulation = Some(simulation);
            self.simulation_stale = false;
            self.outputs_current = true;
        }
        Ok(())
    }

    /// The outputs in `values` no longer match the model.
    fn invalidate_outputs(&mut self) {
        self.outputs_current = false;
        self.output_generation += 1;
    }

    /// Brings the outputs among the variables at `indices` up to date, one row each, or
    /// (`all`, or a model that writes only all at once) every output and calculated
    /// parameter; builds the model on demand in initialization mode.
    #[inline]
    fn refresh_outputs(&mut self, indices: &[usize], all: bool) -> FmiResult<()> {
        if self.state == InstanceState::InitializationMode {
            self.ensure_simulation()?;
        }
        if self.outputs_current {
            return Ok(());
        }
        let Some(simulation) = &self.simulation else {
            return Ok(());
        };
        let variables = self.model.description.variables;
        let is_stale_output = |i: usize| variables[i].causality == Causality::Output && self.output_written[i] != self.output_generation;
        let mut all = all;
        if !all && indices.iter().any(|&i| is_stale_output(i)) {
            if simulation.write_requested_outputs(&mut self.values, indices) {
                for &i in indices {
                    self.output_written[i] = self.output_generation;
                }
            } else {
                all = true;
            }
        }
        if all {
            simulation.write_outputs(&mut self.values);
            self.outputs_current = true;
        }
        Ok(())
    }

    /// The index of a variable in the description's variables; the error names the
    /// reference and the model.
    #[inline]
    fn index_of(&self, value_reference: ValueReference) -> FmiResult<usize> {
        self.lookup(value_reference).ok_or_else(|| self.unknown_reference(value_reference))
    }

    #[cold]
    fn unknown_reference(&self, value_reference: ValueReference) -> Failure {
        error(format!("unknown value reference {value_reference} (model {})", self.model.description.model_identifier))
    }

    /// The index of a variable in the description's variables, `None` for an unknown reference.
    #[inline]
    fn lookup(&self, value_reference: ValueReference) -> Option<usize> {
        match self.index_by_reference.get(value_reference.get() as usize) {
            Some(&index) => (index != NO_VARIABLE).then_some(index as usize),
            None if self.index_by_reference.is_empty() => self.model.description.index_of(value_reference),
            None => None,
        }
    }

    fn variable(&self, value_reference: ValueReference) -> FmiResult<&'static VariableSpec> {
        Ok(&self.model.description.variables[self.index_of(value_reference)?])
    }

    /// Hands the values of the variables `value_references`, which must all be of
    /// `value_type` (`Integer` also reads enumerations), to `write(index, value)`. All are
    /// checked before any is handed out; each reference is looked up once, and nothing is
    /// allocated after the first call (this is the hot path of a master's step).
    pub fn get_values(&mut self, value_references: &[ValueReference], value_type: ValueType, write: impl FnMut(usize, &Value)) -> FmiResult {
        if value_references.len() <= SHORT_CALL {
            let mut indices = [0; SHORT_CALL];
            return self.get_resolved(value_references, value_type, &mut indices[..value_references.len()], write);
        }
        let mut indices = std::mem::take(&mut self.resolved);
        indices.clear();
        indices.resize(value_references.len(), 0);
        let result = self.get_resolved(value_references, value_type, &mut indices, write);
        self.resolved = indices;
        result
    }

    /// [`Instance::get_values`] with `indices` (as many as references) to hold the variable
    /// indices.
    fn get_resolved(&mut self, value_references: &[ValueReference], value_type: ValueType, indices: &mut [usize], mut write: impl FnMut(usize, &Value)) -> FmiResult {
        let (mut needs_outputs, mut needs_all) = (false, false);
        for (slot, &vr) in indices.iter_mut().zip(value_references) {
            let index = self.index_of(vr)?;
            let spec = &self.model.description.variables[index];
            check_type(spec, value_type)?;
            needs_outputs |= spec.causality == Causality::Output;
            needs_all |= spec.causality == Causality::CalculatedParameter || (spec.causality == Causality::Parameter && self.simulation_stale);
            *slot = index;
        }
        if needs_outputs || needs_all {
            self.refresh_outputs(indices, needs_all)?;
        }
        for (i, (&index, vr)) in indices.iter().zip(value_references).enumerate() {
            // The values belong to the description that gave every index.
            let Some(value) = self.values.at(index) else {
                return Err(self.unknown_reference(*vr));
            };
            write(i, value);
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Sets variables, the i-th to `value_at(i)`; all are checked before any is changed,
    /// so a refused call changes nothing. Setting an input forgets the derivatives given for
    /// it: they belonged to the previous value (a master sets value, then derivatives, for
    /// each step). Each reference is looked up once; nothing is allocated after the first
    /// call unless a tunable parameter changes in step mode (the old values are kept then,
    /// to restore them if the model refuses the new ones).
    pub fn set_values(&mut self, value_references: &[ValueReference], value_at: impl Fn(usize) -> FmiResult<Value>) -> FmiResult {
        let mut indices = std::mem::take(&mut self.resolved);
        let result = self.set_resolved(value_references, value_at, &mut indices);
        self.resolved = indices;
        result
    }

    /// [`Instance::set_values`] with `indices` to hold the variable indices.
    fn set_resolved(&mut self, value_references: &[ValueReference], value_at: impl Fn(usize) -> FmiResult<Value>, indices: &mut Vec<usize>) -> FmiResult {
        indices.clear();
        let mut parameters_changed = false;
        for (i, &vr) in value_references.iter().enumerate() {
            let index = self.index_of(vr)?;
            let spec = &self.model.description.variables[index];
            let value = value_at(i)?;
            let expected = match value {
                Value::Real(_) => ValueType::Real,
                Value::Integer(_) => ValueType::Integer,
                Value::Boolean(_) => ValueType::Boolean,
                Value::String(_) => ValueType::String,
            };
            check_type(spec, expected)?;
            self.check_settable(spec)?;
            check_value(spec, &value)?;
            parameters_changed |= spec.causality == Causality::Parameter;
            indices.push(index);
        }

        let retune = parameters_changed && self.state == InstanceState::StepComplete;
        let mut previous = Vec::new();
        for (i, (&index, &vr)) in indices.iter().zip(value_references).enumerate() {
            let old = self.values.set_at(index, value_at(i)?).map_err(|e| error(e.to_string()))?;
            if retune {
                previous.push((index, old));
            }
            if self.model.description.variables[index].causality == Causality::Input {
                self.derivatives.remove(vr);
            }
        }
        self.invalidate_outputs();

        match self.state {
            InstanceState::InitializationMode => self.simulation_stale = self.simulation.is_some(),
            InstanceState::StepComplete if retune => {
                let context = ModelContext { resource_dir: self.resource_dir.as_deref(), retuning: true, start_values: Some(&self.start_values) };
                let simulation = self.simulation.as_mut().expect("a model exists after initialization");
                if let Err(e) = simulation.retune(&self.values, &context) {
                    for (index, old) in previous.into_iter().rev() {
                        self.values.set_at(index, old).expect("restoring a value of the right type");
                    }
                    return Err(error(format!("the model refused the new parameter values (restored): {e}")));
                }
                simulation.write_outputs(&mut self.values);
                self.outputs_current = true;
            }
            _ => {}
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetReal`. A call that sets Real inputs only, each to a finite value within its
    /// bounds (a master's every step), writes them at once; any other (a parameter, a value
    /// to refuse) takes [`Instance::set_values`], which also words the errors. Either way the
    /// inputs set forget their derivatives and the outputs go stale.
    pub fn set_reals(&mut self, value_references: &[ValueReference], given: &[f64]) -> FmiResult {
        let inputs_only = value_references.len() == given.len() && value_references.iter().zip(given).all(|(&vr, &x)| self.takes_input(vr, x));
        if !inputs_only {
            return self.set_values(value_references, |i| Ok(Value::Real(given[i])));
        }
        for (&vr, &x) in value_references.iter().zip(given) {
            if let Some(slot) = self.lookup(vr).and_then(|index| self.values.real_slot_at(index)) {
                self.values.set_real_in_slot(slot, x);
            }
        }
        if !self.derivatives.is_empty() {
            for &vr in value_references {
                self.derivatives.remove(vr);
            }
        }
        self.invalidate_outputs();
        if self.state == InstanceState::InitializationMode {
            self.simulation_stale = self.simulation.is_some();
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Whether `x` can be set on `value_reference` without more ado: a Real input, `x`
    /// finite and within its bounds (what [`check_value`] checks of it).
    #[inline]
    fn takes_input(&self, value_reference: ValueReference, x: f64) -> bool {
        let Some(index) = self.lookup(value_reference) else { return false };
        let spec = &self.model.description.variables[index];
        let within = spec.min.is_none_or(|min| x >= min) && spec.max.is_none_or(|max| x <= max);
        spec.causality == Causality::Input && spec.value_type == ValueType::Real && x.is_finite() && within
    }

    fn check_settable(&self, spec: &VariableSpec) -> FmiResult<()> {
        let state = self.state;
        let allowed = match (spec.causality, spec.variability) {
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Fixed) => {
                matches!(state, InstanceState::Instantiated | InstanceState::InitializationMode)
            }
            (Causality::Parameter, Variability::Tunable) => true,
            _ => {
                return Err(error(format!(
                    "value reference {} ({}) has causality {:?} and variability {:?}: it cannot be set",
                    spec.value_reference, spec.name, spec.causality, spec.variability
                )))
            }
        };
        if allowed {
            Ok(())
        } else {
            Err(error(format!(
                "value reference {} ({}) is a fixed parameter: it cannot be set in state {}",
                spec.value_reference,
                spec.name,
                state.name()
            )))
        }
    }

    /// `fmi2SetRealInputDerivatives`: orders 1 and 2 of Real inputs. They hold for the
    /// next `fmi2DoStep` only (cleared after a successful step).
    pub fn set_input_derivatives(&mut self, value_references: &[ValueReference], orders: &[i32], values: &[f64]) -> FmiResult {
        for ((&vr, &order), &value) in value_references.iter().zip(orders).zip(values) {
            let spec = self.variable(vr)?;
            if spec.causality != Causality::Input || spec.value_type != ValueType::Real {
                return Err(error(format!(
                    "value reference {vr} ({}) is not a Real input: no input derivatives",
                    spec.name
                )));
            }
            if !(1..=2).contains(&order) {
                return Err(error(format!(
                    "derivative order {order} for value reference {vr} ({}): only orders 1 and 2 are accepted",
                    spec.name
                )));
            }
            if !value.is_finite() {
                return Err(error(format!(
                    "derivative of order {order} for value reference {vr} ({}) is {value}: not a finite number",
                    spec.name
                )));
            }
        }
        for ((&vr, &order), &value) in value_references.iter().zip(orders).zip(values) {
            self.derivatives.set(vr, order as usize, value);
        }
        Ok(fmi2Status::fmi2OK)
    }

    pub fn do_step(&mut self, current_time: f64, step_size: f64) -> FmiResult {
        if !current_time.is_finite() {
            return Err(error(format!("currentCommunicationPoint {current_time} is not finite")));
        }
        if !(step_size.is_finite() && step_size > 0.0) {
            return Err(error(format!("communicationStepSize {step_size} must be a positive finite number")));
        }
        if !same_time(current_time, self.time) {
            return Err(error(format!(
                "currentCommunicationPoint {current_time} differs from the FMU time {} (by {:e})",
                self.time,
                current_time - self.time
            )));
        }
        let end = current_time + step_size;
        if let Some(stop) = self.stop_time {
            if end > stop && !same_time(end, stop) {
                return Err(error(format!("step to {end} goes beyond stopTime {stop}")));
            }
        }
        let simulation = self.simulation.as_mut().expect("a model exists after initialization");
        match simulation.do_step(current_time, step_size, &self.values, &self.derivatives) {
            Ok(()) => {
                self.time = end;
                self.derivatives.clear();
                self.invalidate_outputs();
                self.last_step_status = fmi2Status::fmi2OK;
                Ok(fmi2Status::fmi2OK)
            }
            Err(e @ ModelError::InvalidValue { .. }) => {
                self.state = InstanceState::StepFailed;
                self.last_step_status = fmi2Status::fmi2Discard;
                self.invalidate_outputs();
                Err(discard(format!("step from t = {current_time} by {step_size} s discarded: {e}")))
            }
            Err(e @ ModelError::Failed(_)) => {
                self.last_step_status = fmi2Status::fmi2Error;
                Err(error(format!("step from t = {current_time} by {step_size} s failed: {e}")))
            }
        }
    }

    /// `fmi2GetFMUstate`.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            guid: self.model.description.guid,
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_step_status: self.last_step_status,
            values: self.values.clone(),
            derivatives: self.derivatives.clone(),
            model_state: match &self.simulation {
                Some(simulation) if !self.simulation_stale => Some(simulation.state()),
                _ => None,
            },
        }
    }

    /// `fmi2SetFMUstate`: the model is built anew from the saved values and given the saved
    /// dynamic state, so everything after is bit-identical to the run that saved it.
    pub fn restore(&mut self, snapshot: &Snapshot) -> FmiResult {
        if snapshot.guid != self.model.description.guid {
            return Err(error(format!(
                "the FMU state belongs to a model with GUID {}, this instance is {}",
                snapshot.guid, self.model.description.guid
            )));
        }
        let simulation = match &snapshot.model_state {
            Some(state) => {
                let mut simulation = (self.model.factory)(&snapshot.values, &self.context(false))
                    .map_err(|e| error(format!("cannot rebuild the model of the FMU state: {e}")))?;
                simulation
                    .set_state(state)
                    .map_err(|e| error(format!("the model refused the saved state: {e}")))?;
                Some(simulation)
            }
            None if matches!(snapshot.state, InstanceState::StepComplete | InstanceState::StepFailed) => Some(
                (self.model.factory)(&snapshot.values, &self.context(false))
                    .map_err(|e| error(format!("cannot rebuild the model of the FMU state: {e}")))?,
            ),
            None => None,
        };
        self.simulation = simulation;
        self.simulation_stale = false;
        self.invalidate_outputs();
        self.state = snapshot.state;
        self.time = snapshot.time;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.last_step_status = snapshot.last_step_status;
        self.values = snapshot.values.clone();
        self.derivatives = snapshot.derivatives.clone();
        Ok(fmi2Status::fmi2OK)
    }
}

#[inline]
fn check_type(spec: &VariableSpec, requested: ValueType) -> FmiResult<()> {
    let fits = spec.value_type == requested
        || (requested == ValueType::Integer && spec.value_type == ValueType::Enumeration);
    if fits {
        Ok(())
    } else {
        Err(wrong_type(spec, requested))
    }
}

#[cold]
fn wrong_type(spec: &VariableSpec, requested: ValueType) -> Failure {
    error(format!("value reference {} ({}) is {}, not {}", spec.value_reference, spec.name, spec.value_type.name(), requested.name()))
}

/// Finite, within the declared bounds, an item of its enumeration.
pub(crate) fn check_value(spec: &VariableSpec, value: &Value) -> FmiResult<()> {
    let number = match value {
        Value::Real(x) => {
            if !x.is_finite() {
                return Err(error(format!(
                    "value reference {} ({}): {x} is not a finite number (value not set)",
                    spec.value_reference, spec.name
                )));
            }
            *x
        }
        Value::Integer(i) => {
            if let Some(enumeration) = spec.enumeration {
                if enumeration.item(*i).is_none() {
                    let items: Vec<String> = enumeration.items.iter().map(|i| format!("{}={}", i.name, i.value)).collect();
                    return Err(error(format!(
                        "value reference {} ({}): {i} is not an item of {} ({})",
                        spec.value_reference,
                        spec.name,
                        enumeration.name,
                        items.join(", ")
                    )));
                }
            }
            f64::from(*i)
        }
        Value::Boolean(_) | Value::String(_) => return Ok(()),
    };
    let below = spec.min.is_some_and(|min| number < min);
    let above = spec.max.is_some_and(|max| number > max);
    if below || above {
        let unit = spec.unit.map(|u| format!(" {u}")).unwrap_or_default();
        return Err(error(format!(
            "value reference {} ({}): {number}{unit} is outside the allowed range [{}, {}] (value not set)",
            spec.value_reference,
            spec.name,
            spec.min.map_or("-inf".to_string(), |m| m.to_string()),
            spec.max.map_or("inf".to_string(), |m| m.to_string()),
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::variables::DefaultExperiment;
    use crate::cosim::{Causality, ModelDescription, StartValue, Variability, ValueType, VariableSpec};

    /// A Real parameter of value reference `reference` and start value `start`.
    const fn parameter(name: &'static str, reference: u32, start: f64) -> VariableSpec {
        VariableSpec {
            name,
            value_reference: ValueReference::new(reference),
            value_type: ValueType::Real,
            causality: Causality::Parameter,
            variability: Variability::Tunable,
            initial: None,
            start: Some(StartValue::Real(start)),
            min: None,
            max: None,
            unit: None,
            description: "",
            enumeration: None,
        }
    }

    /// A Real input of value reference `reference` allowed within [`min`, `max`].
    const fn bounded_input(name: &'static str, reference: u32, min: f64, max: f64) -> VariableSpec {
        VariableSpec {
            causality: Causality::Input,
            variability: Variability::Continuous,
            start: Some(StartValue::Real(0.0)),
            min: Some(min),
            max: Some(max),
            ..parameter(name, reference, 0.0)
        }
    }

    static BOUNDED_VARIABLES: [VariableSpec; 2] = [bounded_input("u", 1, -2.0, 2.0), parameter("p", 2, 1.0)];
    /// A test model's description: its variables and their index, no outputs, categories
    /// or default experiment.
    const fn described(model_identifier: &'static str, guid: &'static str, variables: &'static [VariableSpec], value_reference_index: &'static [(ValueReference, u32)]) -> ModelDescription {
        let default_experiment = DefaultExperiment { start_time: None, stop_time: None, tolerance: None, step_size: None };
        ModelDescription { model_identifier, guid, variables, value_reference_index, log_categories: &[], outputs: &[], default_experiment }
    }

    static BOUNDED: ModelDescription = described("Bounded", "{bounded}", &BOUNDED_VARIABLES, &[(ValueReference::new(1), 0), (ValueReference::new(2), 1)]);
    static BOUNDED_MODEL: RegisteredModel = RegisteredModel { description: &BOUNDED, factory: crate::cosim::bindings::seated_human::create };

    /// `fmi2SetReal` of Real inputs within their bounds (the short path) leaves the instance
    /// as the checked path does: the value set, its derivatives forgotten, the outputs stale.
    /// A value to refuse (NaN, infinite, beyond a bound), an unknown reference or a parameter
    /// in the call takes the checked path: the same message, nothing set.
    #[test]
    fn real_inputs_are_set_as_the_checked_path_sets_them() {
        let (u, p) = (ValueReference::new(1), ValueReference::new(2));
        let mut short = Instance::new(&BOUNDED_MODEL, Logger::silent(), None);
        let mut checked = Instance::new(&BOUNDED_MODEL, Logger::silent(), None);
        for instance in [&mut short, &mut checked] {
            instance.set_input_derivatives(&[u], &[1], &[0.5]).unwrap();
        }
        short.set_reals(&[u], &[1.5]).unwrap();
        checked.set_values(&[u], |_| Ok(Value::Real(1.5))).unwrap();
        assert_eq!(short.values(), checked.values());
        assert_eq!(short.values().get(u), Some(&Value::Real(1.5)));
        assert!(short.derivatives.is_empty() && checked.derivatives.is_empty(), "a new value forgets the derivatives");
        assert_eq!((short.outputs_current, short.output_generation), (checked.outputs_current, checked.output_generation));
        for bad in [f64::NAN, f64::INFINITY, 2.5, -3.0] {
            let refused = short.set_reals(&[u], &[bad]).unwrap_err();
            assert_eq!(refused, checked.set_values(&[u], |_| Ok(Value::Real(bad))).unwrap_err(), "{bad}");
            assert!(refused.message.contains("value reference 1 (u)"), "{}", refused.message);
            assert_eq!(short.values().get(u), Some(&Value::Real(1.5)), "{bad} not set");
        }
        let unknown = short.set_reals(&[u, ValueReference::new(9)], &[0.5, 0.0]).unwrap_err();
        assert!(unknown.message.contains("unknown value reference 9 (model Bounded)"), "{}", unknown.message);
        assert_eq!(short.values().get(u), Some(&Value::Real(1.5)), "a refused call sets nothing");
        short.set_reals(&[u, p], &[0.5, 3.0]).unwrap();
        assert_eq!((short.values().get(u), short.values().get(p)), (Some(&Value::Real(0.5)), Some(&Value::Real(3.0))));
    }

    static SPARSE_VARIABLES: [VariableSpec; 2] = [parameter("low", 3, 1.5), parameter("high", 200_000, 2.5)];
    static SPARSE: ModelDescription = described("Sparse", "{sparse}", &SPARSE_VARIABLES, &[(ValueReference::new(3), 0), (ValueReference::new(200_000), 1)]);
    static SPARSE_MODEL: RegisteredModel = RegisteredModel { description: &SPARSE, factory: crate::cosim::bindings::seated_human::create };

    /// A description numbered beyond the table's limit gets no table: its references are
    /// found by the search of the sorted list, an unknown one (in the gap, or beyond the
    /// last) is refused by number and model, and a set reaches the variable of its reference.
    #[test]
    fn references_beyond_the_table_are_searched() {
        let mut instance = Instance::new(&SPARSE_MODEL, Logger::silent(), None);
        assert!(instance.index_by_reference.is_empty(), "no table for references to 200 000");
        let mut read = [0.0; 2];
        let references = [ValueReference::new(200_000), ValueReference::new(3)];
        instance.get_values(&references, ValueType::Real, |i, v| read[i] = if let Value::Real(x) = v { *x } else { f64::NAN }).unwrap();
        assert_eq!(read, [2.5, 1.5]);
        for unknown in [4, 199_999, 300_000] {
            let failure = instance.get_values(&[ValueReference::new(unknown)], ValueType::Real, |_, _| {}).unwrap_err();
            assert!(failure.message.contains(&format!("unknown value reference {unknown} (model Sparse)")), "{}", failure.message);
        }
        instance.set_values(&[ValueReference::new(200_000)], |_| Ok(Value::Real(7.0))).unwrap();
        assert_eq!(instance.values().get(ValueReference::new(200_000)), Some(&Value::Real(7.0)));
        assert_eq!(instance.values().get(ValueReference::new(3)), Some(&Value::Real(1.5)));
    }
}
