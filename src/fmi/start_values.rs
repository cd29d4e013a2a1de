//! Start values that travel with an FMU: `resources/start_values.json`, written by
//! `seated-human bake` next to a modelDescription.xml with the same start attributes, so the
//! binary starts from the values the description declares (FMI 2.0: after instantiation
//! every variable has its start value).
//!
//! The file is one JSON object `{"variable name": value, …}` of parameters. An unknown
//! name, a variable that is not a parameter, a value of the wrong type, out of the declared
//! range or not an enumeration item makes fmi2Instantiate fail with a message naming the key
//! and the file.

use crate::cosim::{Causality, ModelDescription, Value, ValueType, Values, ValuesError};
use std::path::Path;

/// The file name inside the FMU's `resources/` folder.
pub const START_VALUES_FILE: &str = "start_values.json";

/// Why the start values of `resources/start_values.json` were refused (fmi2Instantiate
/// fails). `source` is the file, for messages; `Display` gives the message logged.
#[derive(Debug)]
pub enum StartValueError {
    /// The file exists but cannot be read.
    Read { source: String, error: std::io::Error },
    /// The file is not valid JSON.
    Json { source: String, error: serde_json::Error },
    /// The JSON is not an object.
    NotAnObject { source: String },
    /// A key names no variable of the model.
    UnknownName { source: String, key: String, model: &'static str },
    /// A key names a variable that is not a parameter.
    NotAParameter { source: String, key: String },
    /// An Integer or Enumeration value does not fit 32 bits.
    NotAnInteger32 { source: String, key: String, number: String },
    /// The JSON value is not of the variable's type.
    WrongType { source: String, key: String, given: String, value_type: ValueType },
    /// The value is of the right type but not allowed (not finite, out of the declared
    /// range, not an enumeration item): the message of the FMI layer's check.
    NotAllowed { source: String, key: String, message: String },
    /// The values refused the value.
    Values { source: String, key: String, error: ValuesError },
}

impl std::fmt::Display for StartValueError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StartValueError::Read { source, error } => write!(f, "{source}: {error}"),
            StartValueError::Json { source, error } => {
                write!(f, "{source}: line {}, column {}: {error}", error.line(), error.column())
            }
            StartValueError::NotAnObject { source } => {
                write!(f, "{source}: expected a JSON object of variable names and values")
            }
            StartValueError::UnknownName { source, key, model } => {
                write!(f, "{source}: key '{key}': no variable of {model} has this name")
            }
            StartValueError::NotAParameter { source, key } => {
                write!(f, "{source}: key '{key}': not a parameter: only parameters have start values here")
            }
            StartValueError::NotAnInteger32 { source, key, number } => {
                write!(f, "{source}: key '{key}': {number} is not a 32-bit integer")
            }
            StartValueError::WrongType { source, key, given, value_type } => {
                write!(f, "{source}: key '{key}': {given} is not a value of type {}", value_type.name())
            }
            StartValueError::NotAllowed { source, key, message } => write!(f, "{source}: key '{key}': {message}"),
            StartValueError::Values { source, key, error } => write!(f, "{source}: key '{key}': {error}"),
        }
    }
}

impl std::error::Error for StartValueError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            StartValueError::Read { error, .. } => Some(error),
            StartValueError::Json { error, .. } => Some(error),
            StartValueError::Values { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// The start values of `description`, with those of `resources/start_values.json` when the
/// FMU carries one.
pub fn start_values(description: &'static ModelDescription, resource_dir: Option<&Path>) -> Result<Values, StartValueError> {
    let mut values = Values::new(description);
    let Some(path) = resource_dir.map(|d| d.join(START_VALUES_FILE)).filter(|p| p.is_file()) else {
        return Ok(values);
    };
    let source = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|error| StartValueError::Read { source: source.clone(), error })?;
    apply(&mut values, &text, &source)?;
    Ok(values)
}

/// Sets the values of the JSON object `text` (from `source`, for messages).
pub fn apply(values: &mut Values, text: &str, source: &str) -> Result<(), StartValueError> {
    let json: serde_json::Value =
        serde_json::from_str(text).map_err(|error| StartValueError::Json { source: source.to_string(), error })?;
    let object = json.as_object().ok_or_else(|| StartValueError::NotAnObject { source: source.to_string() })?;
    let description = values.description();
    for (key, given) in object {
        let (source, key) = (source.to_string(), key.clone());
        let Some(spec) = description.variables.iter().find(|v| v.name == key) else {
            return Err(StartValueError::UnknownName { source, key, model: description.model_identifier });
        };
        if spec.causality != Causality::Parameter {
            return Err(StartValueError::NotAParameter { source, key });
        }
        let value = match (spec.value_type, given) {
            (ValueType::Real, serde_json::Value::Number(n)) => Value::Real(n.as_f64().unwrap_or(f64::NAN)),
            (ValueType::Integer | ValueType::Enumeration, serde_json::Value::Number(n)) if n.is_i64() => {
                match i32::try_from(n.as_i64().unwrap_or(i64::MAX)) {
                    Ok(i) => Value::Integer(i),
                    Err(_) => return Err(StartValueError::NotAnInteger32 { source, key, number: n.to_string() }),
                }
            }
            (ValueType::Boolean, serde_json::Value::Bool(b)) => Value::Boolean(*b),
            (ValueType::String, serde_json::Value::String(s)) => Value::String(s.clone()),
            (value_type, v) => return Err(StartValueError::WrongType { source, key, given: v.to_string(), value_type }),
        };
        if let Err(failure) = super::instance::check_value(spec, &value) {
            return Err(StartValueError::NotAllowed { source, key, message: failure.into_message() });
        }
        if let Err(error) = values.set(spec.value_reference, value) {
            return Err(StartValueError::Values { source, key, error });
        }
    }
    Ok(())
}
