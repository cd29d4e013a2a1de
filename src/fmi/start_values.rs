//! Start values that travel with an FMU: `resources/start_values.json`, written by
//! `seated-human bake` next to a modelDescription.xml with the same start attributes, so the
//! binary starts from the values the description declares (FMI 2.0: after instantiation
//! every variable has its start value).
//!
//! The file is one JSON object `{"variable name": value, …}` of parameters. An unknown
//! name, a variable that is not a parameter, a value of the wrong type, out of the declared
//! range or not an enumeration item makes fmi2Instantiate fail with a message naming the key
//! and the file.

use crate::cosim::{Causality, ModelDescription, Value, ValueType, Values};
use std::path::Path;

/// The file name inside the FMU's `resources/` folder.
pub const START_VALUES_FILE: &str = "start_values.json";

/// The start values of `description`, with those of `resources/start_values.json` when the
/// FMU carries one.
pub fn start_values(description: &'static ModelDescription, resource_dir: Option<&Path>) -> Result<Values, String> {
    let mut values = Values::new(description);
    let Some(path) = resource_dir.map(|d| d.join(START_VALUES_FILE)).filter(|p| p.is_file()) else {
        return Ok(values);
    };
    let source = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{source}: {e}"))?;
    apply(&mut values, &text, &source)?;
    Ok(values)
}

/// Sets the values of the JSON object `text` (from `source`, for messages).
pub fn apply(values: &mut Values, text: &str, source: &str) -> Result<(), String> {
    let json: serde_json::Value =
        serde_json::from_str(text).map_err(|e| format!("{source}: line {}, column {}: {e}", e.line(), e.column()))?;
    let object = json.as_object().ok_or_else(|| format!("{source}: expected a JSON object of variable names and values"))?;
    let description = values.description();
    for (key, given) in object {
        let fail = |message: String| format!("{source}: key '{key}': {message}");
        let spec = description
            .variables
            .iter()
            .find(|v| v.name == key)
            .ok_or_else(|| fail(format!("no variable of {} has this name", description.model_identifier)))?;
        if spec.causality != Causality::Parameter {
            return Err(fail("not a parameter: only parameters have start values here".into()));
        }
        let value = match (spec.value_type, given) {
            (ValueType::Real, serde_json::Value::Number(n)) => Value::Real(n.as_f64().unwrap_or(f64::NAN)),
            (ValueType::Integer | ValueType::Enumeration, serde_json::Value::Number(n)) if n.is_i64() => {
                Value::Integer(i32::try_from(n.as_i64().unwrap_or(i64::MAX)).map_err(|_| fail(format!("{n} is not a 32-bit integer")))?)
            }
            (ValueType::Boolean, serde_json::Value::Bool(b)) => Value::Boolean(*b),
            (ValueType::String, serde_json::Value::String(s)) => Value::String(s.clone()),
            (t, v) => return Err(fail(format!("{v} is not a value of type {}", t.name()))),
        };
        super::instance::check_value(spec, &value).map_err(|e| fail(e.message))?;
        values.set(spec.value_reference, value).map_err(fail)?;
    }
    Ok(())
}
