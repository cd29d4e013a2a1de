//! What a co-simulation model offers, in pure Rust (no FFI).
//!
//! The FMI 2.0 layer (`crate::fmi`) is generic over this: it owns the variable values
//! (described by the tables `build.rs` generates from `modelDescription/*.xml`), enforces
//! the call order, and asks the model to configure itself, step and report outputs.
//! A new FMU is a new `modelDescription/<Id>.xml` plus one binding in [`bindings`] (an
//! `impl CoSimulation`, usually through [`linear_fmu`]), registered in [`registry`]; it
//! never copies FMI glue. Coupled instances run under the one fixed-step master,
//! [`master`], wired by a connection table.

pub mod bindings;
pub mod generated;
pub mod linear_derivatives;
pub mod linear_fmu;
pub mod master;
pub mod registry;
pub mod value_reference;
pub mod values;
pub mod variable_kinds;
pub mod variables;

pub use values::{InputDerivatives, Values, ValuesError};
pub use values::Value;
pub use value_reference::ValueReference;
pub use variables::{
    Causality, Initial, ModelDescription, StartValue, ValueType, VariableSpec, Variability,
};

/// A model failure that the FMI layer reports through the logger.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter or input value is outside what the model can represent
    /// (reported as `fmi2Error` while configuring, `fmi2Discard` for a step).
    InvalidValue { variable: String, message: String },
    /// The model cannot be built or stepped with these values.
    Failed(String),
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::InvalidValue { variable, message } => write!(f, "{variable}: {message}"),
            ModelError::Failed(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for ModelError {}

/// A physics failure as the FMI layer reports it (same variable and message).
impl From<crate::models::PhysicsError> for ModelError {
    fn from(e: crate::models::PhysicsError) -> Self {
        match e {
            crate::models::PhysicsError::InvalidValue { variable, message } => ModelError::InvalidValue { variable, message },
            crate::models::PhysicsError::Failed(message) => ModelError::Failed(message),
        }
    }
}

/// One instance of a co-simulation model.
///
/// Life cycle, driven by the FMI layer:
/// 1. created by the registry's factory with the values after `fmi2ExitInitializationMode`
///    (or earlier, when a calculated parameter or output is read in initialization mode);
/// 2. `write_outputs` whenever outputs or calculated parameters are read;
/// 3. `do_step` per communication step; `retune` when a tunable parameter changes;
/// 4. `state`/`set_state` for `fmi2GetFMUstate`/`fmi2SetFMUstate` and serialization;
/// 5. `output_input_derivative` for `fmi2GetDirectionalDerivative`, when the model has an exact one.
pub trait CoSimulation: Send {
    /// Rebuild from changed tunable parameters, keeping the dynamic state (`context` as at
    /// creation, with `retuning` set).
    fn retune(&mut self, values: &Values, context: &ModelContext) -> Result<(), ModelError>;

    /// Write outputs and calculated parameters from the current state and the current input
    /// values in `values` (inputs are read from there too: outputs with direct feedthrough),
    /// and the values of parameters that the model took from elsewhere than the variables
    /// (a parameter file), so that reading a parameter gives the value in force.
    fn write_outputs(&self, values: &mut Values);

    /// Write the outputs among the variables at `indices` (positions in the description's
    /// variables, [`ModelDescription::index_of`]: the FMI layer looks each reference of a
    /// call up once), as [`CoSimulation::write_outputs`] would; other variables are left
    /// alone: a master that reads few outputs pays for those. `false`: this model writes
    /// only all at once, the caller writes all.
    fn write_requested_outputs(&self, _values: &mut Values, _indices: &[usize]) -> bool {
        false
    }

    /// Advance from `current_time` by `step_size` seconds. Inputs are the values in
    /// `values` at `current_time`, extended within the step by `derivatives`
    /// (`fmi2SetRealInputDerivatives`, zero when not given).
    fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        values: &Values,
        derivatives: &InputDerivatives,
    ) -> Result<(), ModelError>;

    /// The complete dynamic state, for FMU state snapshots (restored bit-exactly).
    fn state(&self) -> Vec<f64>;

    /// Restore a state returned by [`CoSimulation::state`] of a model built from the same values.
    fn set_state(&mut self, state: &[f64]) -> Result<(), ModelError>;

    /// The exact partial derivative ∂(output)/∂(input) at the current state and inputs, for
    /// `fmi2GetDirectionalDerivative`. `None`: the model gives none for this pair (the
    /// default: a model without an exact Jacobian declares `providesDirectionalDerivative="false"`).
    fn output_input_derivative(&self, _output_vr: ValueReference, _input_vr: ValueReference) -> Option<f64> {
        None
    }
}

/// What an instance knows of its surroundings, beyond the variable values.
#[derive(Debug, Clone, Copy, Default)]
pub struct ModelContext<'a> {
    /// The unpacked `resources/` folder of the FMU, when the importer gave one: relative
    /// file names in parameters are resolved against it.
    pub resource_dir: Option<&'a std::path::Path>,
    /// The model is rebuilt because a tunable parameter changed (`fmi2SetReal` after
    /// initialization), keeping its state: a factory may refuse changes it cannot take then.
    pub retuning: bool,
    /// The instance's start values (of the description, or of a baked FMU's
    /// `resources/start_values.json`); `None` outside an FMU instance.
    pub start_values: Option<&'a Values>,
}

/// Creates a model instance from the parameter and input values.
pub type ModelFactory = fn(&Values, &ModelContext) -> Result<Box<dyn CoSimulation>, ModelError>;
