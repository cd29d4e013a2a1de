//! The one fixed-step co-simulation master of this library.
//!
//! Instances (anything that is a [`Participant`]: an in-process [`ModelInstance`] of a
//! [`CoSimulation`], or an FMU loaded by an importer) are connected by variable name
//! through a [`ConnectionTable`] — `(from_instance, from_variable) → (to_instance,
//! to_variable)`, as the connections of an SSP system. The tables of the coupled systems
//! live in `connections/*.csv` of the repository; the SSP archive and the fmpy masters of
//! `sweep/` and `fmu-tests/` read the same files.
//!
//! One step n → n+1 of communication step h (Jacobi):
//! 1. every connected input is set to its connection value (all values are those at t_n);
//!    with [`Scheme::extrapolate_inputs`], also its first derivative, the slope of the
//!    last two connection values (zero on the first step);
//! 2. `do_step(t_n, h)` on every instance;
//! 3. the connected outputs are read; they are the connection values at t_{n+1}.
//!
//! The initial connection values are the outputs after initialization (the instances as
//! handed over). How step 3 reads outputs is the [`Exchange`]. Names are resolved to value
//! references once, in [`Master::new`]; a step allocates nothing (recording appends to
//! columns reserved for the whole run).

use super::{CoSimulation, InputDerivatives, ModelError, Value, ValueReference, ValueType, Values};
use std::fmt;
use crate::tabular::{self, TabularError};

/// The connections of SeatedHuman (`human`) on the seat of SeatVehicle (`vehicle`).
pub const SEATED_HUMAN_IN_VEHICLE_CSV: &str = include_str!("../../connections/seated_human_in_vehicle.csv");
/// The connections of SuspendedDriver (`driver`) on the cab floor of SeatVehicle (`vehicle`).
pub const SUSPENDED_DRIVER_IN_VEHICLE_CSV: &str = include_str!("../../connections/suspended_driver_in_vehicle.csv");

/// Header of a connection table file.
pub const TABLE_HEADER: [&str; 4] = ["from_instance", "from_variable", "to_instance", "to_variable"];

/// One output driving one input, by instance and variable name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Connection {
    pub from_instance: String,
    pub from_variable: String,
    pub to_instance: String,
    pub to_variable: String,
}

/// The connections of a coupled system.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ConnectionTable {
    pub connections: Vec<Connection>,
}

/// Why a master could not be built or run; every message names the instance concerned.
#[derive(Debug, Clone, PartialEq)]
pub enum MasterError {
    /// A line of a connection table file that is not a connection.
    Table { source: String, line: usize, message: String },
    /// The table file is not CSV of the header's width (the reader's error: file, line, column).
    File(TabularError),
    /// Two instances handed to the master under one name.
    DuplicateInstance { instance: String },
    /// A connection names an instance the master was not given.
    UnknownInstance { instance: String },
    /// A connection or recorded signal names a variable the instance has no Real of.
    UnknownVariable { instance: String, variable: String },
    /// Two connections drive the same input.
    InputDrivenTwice { instance: String, variable: String },
    /// Input extrapolation asked of an instance that takes no input derivatives.
    NoInputDerivatives { instance: String },
    /// A call on an instance failed at simulation time `time_s`.
    Model { instance: String, time_s: f64, error: ModelError },
}

impl fmt::Display for MasterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MasterError::Table { source, line, message } => write!(f, "{source}, line {line}: {message}"),
            MasterError::File(error) => error.fmt(f),
            MasterError::DuplicateInstance { instance } => write!(f, "two instances are named {instance}"),
            MasterError::UnknownInstance { instance } => write!(f, "no instance named {instance}"),
            MasterError::UnknownVariable { instance, variable } => write!(f, "instance {instance} has no Real variable {variable}"),
            MasterError::InputDrivenTwice { instance, variable } => write!(f, "input {variable} of {instance} is connected twice"),
            MasterError::NoInputDerivatives { instance } => write!(f, "instance {instance} takes no input derivatives"),
            MasterError::Model { instance, time_s, error } => write!(f, "{instance} at t = {time_s} s: {error}"),
        }
    }
}

impl std::error::Error for MasterError {}

impl ConnectionTable {
    /// Reads a table file with the one CSV reader ([`crate::tabular`]: `#` comment lines,
    /// quoted fields, `,`, `;` or tab): the header [`TABLE_HEADER`], one connection a row
    /// (`source` names the file in messages).
    pub fn parse(source: &str, text: &str) -> Result<ConnectionTable, MasterError> {
        let options = tabular::Options { comments: true };
        // The header alone first: a file of another kind fails by its header, not its rows.
        let header = tabular::read_header(source, text, options).map_err(MasterError::File)?;
        if header.header != TABLE_HEADER {
            return Err(MasterError::Table {
                source: source.to_string(),
                line: header.header_line,
                message: format!("expected the header {}, found {}", TABLE_HEADER.join(","), header.header.join(",")),
            });
        }
        let table = tabular::read(source, text, options).map_err(MasterError::File)?;
        let mut connections = Vec::with_capacity(table.rows.len());
        for row in table.rows {
            if let Some(column) = row.fields.iter().position(String::is_empty) {
                let message = format!("column {} ({}) is empty", column + 1, TABLE_HEADER[column]);
                return Err(MasterError::Table { source: source.to_string(), line: row.line, message });
            }
            let line = row.line;
            let Ok([from_instance, from_variable, to_instance, to_variable]) = <[String; 4]>::try_from(row.fields) else {
                return Err(MasterError::Table { source: source.to_string(), line, message: "expected four names".into() });
            };
            connections.push(Connection { from_instance, from_variable, to_instance, to_variable });
        }
        Ok(ConnectionTable { connections })
    }

    /// `connections/seated_human_in_vehicle.csv`.
    pub fn seated_human_in_vehicle() -> ConnectionTable {
        Self::parse("connections/seated_human_in_vehicle.csv", SEATED_HUMAN_IN_VEHICLE_CSV).expect("the table of the repository reads")
    }

    /// `connections/suspended_driver_in_vehicle.csv`.
    pub fn suspended_driver_in_vehicle() -> ConnectionTable {
        Self::parse("connections/suspended_driver_in_vehicle.csv", SUSPENDED_DRIVER_IN_VEHICLE_CSV).expect("the table of the repository reads")
    }
}

/// What the master needs of an instance: Real variables by value reference, and steps.
/// The instance is initialized (outputs readable) when handed to the master.
pub trait Participant {
    /// The value reference of the Real variable `variable`, if it has one.
    fn value_reference(&self, variable: &str) -> Option<ValueReference>;
    fn set_reals(&mut self, value_references: &[ValueReference], values: &[f64]) -> Result<(), ModelError>;
    /// Outputs as of the current state and inputs.
    fn get_reals(&mut self, value_references: &[ValueReference], values: &mut [f64]) -> Result<(), ModelError>;
    fn do_step(&mut self, current_time_s: f64, step_size_s: f64) -> Result<(), ModelError>;
    /// Whether [`Participant::set_first_derivatives`] is taken (FMI's `canInterpolateInputs`).
    fn takes_input_derivatives(&self) -> bool {
        false
    }
    /// First time derivatives of inputs over the next step (`fmi2SetRealInputDerivatives`).
    fn set_first_derivatives(&mut self, _value_references: &[ValueReference], _derivatives: &[f64]) -> Result<(), ModelError> {
        Err(ModelError::Failed("input derivatives are not taken".into()))
    }
}

/// A [`CoSimulation`] with its variable values, in process: outputs are written from the
/// model when read after a step or an input change, as the FMI layer does.
pub struct ModelInstance {
    model: Box<dyn CoSimulation>,
    values: Values,
    derivatives: InputDerivatives,
    outputs_written: bool,
}

impl ModelInstance {
    pub fn new(model: Box<dyn CoSimulation>, values: Values) -> Self {
        ModelInstance { model, values, derivatives: InputDerivatives::default(), outputs_written: false }
    }

    /// The variable values, outputs as of the current state and inputs.
    pub fn values(&mut self) -> &Values {
        self.write_outputs();
        &self.values
    }

    fn write_outputs(&mut self) {
        if !self.outputs_written {
            self.model.write_outputs(&mut self.values);
            self.outputs_written = true;
        }
    }
}

impl Participant for ModelInstance {
    fn value_reference(&self, variable: &str) -> Option<ValueReference> {
        let spec = self.values.description().variable_by_name(variable)?;
        (spec.value_type == ValueType::Real).then_some(spec.value_reference)
    }

    fn set_reals(&mut self, value_references: &[ValueReference], values: &[f64]) -> Result<(), ModelError> {
        // Checked: the references come from a caller (resolved by name from a connection
        // table, in the master), not from generated constants.
        for (r, x) in value_references.iter().zip(values) {
            self.values.set(*r, Value::Real(*x)).map_err(|e| ModelError::Failed(e.to_string()))?;
        }
        self.outputs_written = false;
        Ok(())
    }

    fn get_reals(&mut self, value_references: &[ValueReference], values: &mut [f64]) -> Result<(), ModelError> {
        self.write_outputs();
        for (r, x) in value_references.iter().zip(values) {
            *x = self.values.try_real(*r).map_err(|e| ModelError::Failed(e.to_string()))?;
        }
        Ok(())
    }

    fn do_step(&mut self, current_time_s: f64, step_size_s: f64) -> Result<(), ModelError> {
        self.model.do_step(current_time_s, step_size_s, &self.values, &self.derivatives)?;
        self.outputs_written = false;
        Ok(())
    }

    fn takes_input_derivatives(&self) -> bool {
        true
    }

    fn set_first_derivatives(&mut self, value_references: &[ValueReference], derivatives: &[f64]) -> Result<(), ModelError> {
        for (r, d) in value_references.iter().zip(derivatives) {
            self.derivatives.set(*r, 1, *d);
        }
        Ok(())
    }
}

/// How outputs are read at a communication point (step 3 of the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Exchange {
    /// All outputs with the inputs held over the step (the fmpy, fmi-rs and `fmpy.ssp`
    /// masters): an output with direct feedthrough sees the inputs at t_n.
    #[default]
    Jacobi,
    /// Instance by instance in the order given to the master, each after its inputs are
    /// set from the connection values read so far at t_{n+1} (OMSimulator's sorted
    /// exchange): outputs with direct feedthrough of an earlier instance's outputs see
    /// them at t_{n+1}. Put instances whose outputs have no direct feedthrough first.
    Sequential,
}

/// The master's scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Scheme {
    pub exchange: Exchange,
    /// Pass the slope of the last two connection values as input derivatives.
    pub extrapolate_inputs: bool,
}

/// One recorded signal: an instance's Real variable by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Signal<'a> {
    pub instance: &'a str,
    pub variable: &'a str,
}

/// A recorded run: time [s] and one column per recorded [`Signal`], in their order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    pub time_s: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
}

/// The value references of one instance's connected inputs or outputs, the connections
/// they belong to, and a buffer for their values.
#[derive(Default)]
struct Ports {
    value_references: Vec<ValueReference>,
    connections: Vec<usize>,
    values: Vec<f64>,
}

impl Ports {
    fn push(&mut self, value_reference: ValueReference, connection: usize) {
        self.value_references.push(value_reference);
        self.connections.push(connection);
        self.values.push(0.0);
    }
}

struct Member<'a> {
    name: String,
    participant: &'a mut dyn Participant,
    inputs: Ports,
    outputs: Ports,
    /// Input slopes, one per input.
    slopes: Vec<f64>,
}

/// The error of a failed call on the instance named `instance` at `time_s`.
fn failed(instance: &str, time_s: f64) -> impl Fn(ModelError) -> MasterError + '_ {
    move |error| MasterError::Model { instance: instance.to_string(), time_s, error }
}

/// Instances wired by a connection table, stepped with a fixed communication step.
pub struct Master<'a> {
    members: Vec<Member<'a>>,
    scheme: Scheme,
    /// Connection values, in table order.
    values: Vec<f64>,
    previous: Vec<f64>,
    has_previous: bool,
}

fn resolve(members: &[Member], instance: &str, variable: &str) -> Result<(usize, ValueReference), MasterError> {
    let index = members.iter().position(|m| m.name == instance).ok_or_else(|| MasterError::UnknownInstance { instance: instance.to_string() })?;
    let value_reference = members[index]
        .participant
        .value_reference(variable)
        .ok_or_else(|| MasterError::UnknownVariable { instance: instance.to_string(), variable: variable.to_string() })?;
    Ok((index, value_reference))
}

impl<'a> Master<'a> {
    /// Wires `instances` (name, instance; the order of [`Exchange::Sequential`]) by `table`.
    pub fn new(instances: Vec<(&str, &'a mut dyn Participant)>, table: &ConnectionTable, scheme: Scheme) -> Result<Master<'a>, MasterError> {
        let mut members: Vec<Member<'a>> = Vec::with_capacity(instances.len());
        for (name, participant) in instances {
            if members.iter().any(|m| m.name == name) {
                return Err(MasterError::DuplicateInstance { instance: name.to_string() });
            }
            members.push(Member { name: name.to_string(), participant, inputs: Ports::default(), outputs: Ports::default(), slopes: Vec::new() });
        }
        for (k, c) in table.connections.iter().enumerate() {
            let (from, output) = resolve(&members, &c.from_instance, &c.from_variable)?;
            let (to, input) = resolve(&members, &c.to_instance, &c.to_variable)?;
            if members[to].inputs.value_references.contains(&input) {
                return Err(MasterError::InputDrivenTwice { instance: c.to_instance.clone(), variable: c.to_variable.clone() });
            }
            members[from].outputs.push(output, k);
            members[to].inputs.push(input, k);
            members[to].slopes.push(0.0);
        }
        if scheme.extrapolate_inputs {
            if let Some(m) = members.iter().find(|m| !m.inputs.connections.is_empty() && !m.participant.takes_input_derivatives()) {
                return Err(MasterError::NoInputDerivatives { instance: m.name.clone() });
            }
        }
        let n = table.connections.len();
        Ok(Master { members, scheme, values: vec![0.0; n], previous: vec![0.0; n], has_previous: false })
    }

    /// Runs from t = 0 to `stop_s` in steps of `step_s`, recording `signals` at every
    /// communication point (t = 0 included).
    pub fn run(&mut self, step_s: f64, stop_s: f64, signals: &[Signal]) -> Result<Recording, MasterError> {
        let steps = (stop_s / step_s).round() as usize;
        let mut recorder = Recorder::new(&self.members, signals, steps + 1)?;
        for m in 0..self.members.len() {
            self.read_outputs(m, 0.0)?;
        }
        recorder.record(&mut self.members, 0.0)?;
        for n in 0..steps {
            let t = n as f64 * step_s;
            self.step(t, step_s)?;
            recorder.record(&mut self.members, (n + 1) as f64 * step_s)?;
        }
        Ok(recorder.recording)
    }

    /// One communication step from `t_s` (module docs).
    fn step(&mut self, t_s: f64, step_s: f64) -> Result<(), MasterError> {
        let extrapolate = self.scheme.extrapolate_inputs && self.has_previous;
        for m in 0..self.members.len() {
            self.set_inputs(m, t_s)?;
            if extrapolate {
                let member = &mut self.members[m];
                for (slope, &k) in member.slopes.iter_mut().zip(&member.inputs.connections) {
                    *slope = (self.values[k] - self.previous[k]) / step_s;
                }
                member.participant.set_first_derivatives(&member.inputs.value_references, &member.slopes).map_err(failed(&member.name, t_s))?;
            }
        }
        self.previous.copy_from_slice(&self.values);
        self.has_previous = true;
        for member in &mut self.members {
            member.participant.do_step(t_s, step_s).map_err(failed(&member.name, t_s))?;
        }
        let t_end = t_s + step_s;
        for m in 0..self.members.len() {
            if self.scheme.exchange == Exchange::Sequential {
                self.set_inputs(m, t_end)?;
            }
            self.read_outputs(m, t_end)?;
        }
        Ok(())
    }

    fn set_inputs(&mut self, m: usize, t_s: f64) -> Result<(), MasterError> {
        let member = &mut self.members[m];
        let inputs = &mut member.inputs;
        for (x, &k) in inputs.values.iter_mut().zip(&inputs.connections) {
            *x = self.values[k];
        }
        if inputs.value_references.is_empty() {
            return Ok(());
        }
        member.participant.set_reals(&inputs.value_references, &inputs.values).map_err(failed(&member.name, t_s))
    }

    fn read_outputs(&mut self, m: usize, t_s: f64) -> Result<(), MasterError> {
        let member = &mut self.members[m];
        let outputs = &mut member.outputs;
        if outputs.value_references.is_empty() {
            return Ok(());
        }
        member.participant.get_reals(&outputs.value_references, &mut outputs.values).map_err(failed(&member.name, t_s))?;
        for (&x, &k) in outputs.values.iter().zip(&outputs.connections) {
            self.values[k] = x;
        }
        Ok(())
    }
}

/// The recorded signals of each instance, read in one call per instance.
struct Recorder {
    /// Per instance: value references, their columns, a buffer.
    reads: Vec<(Vec<ValueReference>, Vec<usize>, Vec<f64>)>,
    recording: Recording,
}

impl Recorder {
    fn new(members: &[Member], signals: &[Signal], samples: usize) -> Result<Recorder, MasterError> {
        let mut reads = vec![(Vec::new(), Vec::new(), Vec::new()); members.len()];
        for (column, s) in signals.iter().enumerate() {
            let (m, r) = resolve(members, s.instance, s.variable)?;
            reads[m].0.push(r);
            reads[m].1.push(column);
            reads[m].2.push(0.0);
        }
        let recording = Recording { time_s: Vec::with_capacity(samples), columns: vec![Vec::with_capacity(samples); signals.len()] };
        Ok(Recorder { reads, recording })
    }

    fn record(&mut self, members: &mut [Member], t_s: f64) -> Result<(), MasterError> {
        self.recording.time_s.push(t_s);
        for (member, (value_references, columns, values)) in members.iter_mut().zip(&mut self.reads) {
            if value_references.is_empty() {
                continue;
            }
            member.participant.get_reals(value_references, values).map_err(failed(&member.name, t_s))?;
            for (&c, &x) in columns.iter().zip(values.iter()) {
                self.recording.columns[c].push(x);
            }
        }
        Ok(())
    }
}
