//! SSP 1.0 parameter values (`.ssv`) of a parameter set: what `seated-human calibrate`
//! writes as `calibrated.ssv` beside `calibrated.json`, for an SSP (`.ssd`) to bind to the
//! SeatedHuman component (`<ssd:ParameterBinding source="calibrated.ssv"/>`).
//!
//! Parameter names are the FMU's variable names (no component prefix: the binding's
//! component gives it). The enumeration `posture` is written as its Integer item value
//! (1 standard, 2 bent_forward, 3 relaxed), which importers set with fmi2SetInteger.

use crate::cosim::Value;
use crate::cosim::bindings::seated_human::parameter_values;
use crate::models::seated_human::SeatedHumanParameters;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The `.ssv` document of `parameters`, named `name` (e.g. "calibrated").
pub fn ssv_text(parameters: &SeatedHumanParameters, name: &str) -> String {
    let mut text = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
version=\"1.0\" name=\"{}\" generationTool=\"seated-human {}\">\n  <ssv:Parameters>\n",
        escape(name),
        env!("CARGO_PKG_VERSION")
    );
    for (spec, value) in parameter_values(parameters) {
        let element = match value {
            Value::Real(x) => format!("<ssv:Real value=\"{x:?}\"/>"),
            Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
            Value::String(s) => format!("<ssv:String value=\"{}\"/>", escape(&s)),
        };
        text += &format!("    <ssv:Parameter name=\"{}\">{element}</ssv:Parameter>\n", escape(spec.name));
    }
    text + "  </ssv:Parameters>\n</ssv:ParameterSet>\n"
}

/// Writes `calibrated.ssv` into `dir` from the parameters of a calibration result.
pub fn write_calibrated_ssv(dir: &std::path::Path, calibrated: &serde_json::Value) -> Result<(), super::CliError> {
    let source = dir.join("calibrated.json").display().to_string();
    let parameters = SeatedHumanParameters::from_json(&calibrated.to_string(), &source).map_err(super::CliError::Parameters)?;
    let path = dir.join("calibrated.ssv");
    std::fs::write(&path, ssv_text(&parameters, "calibrated")).map_err(|e| super::CliError::file(&path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One parameter element per FMU parameter, values as set.
    #[test]
    fn every_parameter_is_listed_once_with_its_value() {
        let p = SeatedHumanParameters { body_mass_kg: 81.5, ..Default::default() };
        let text = ssv_text(&p, "s&t");
        assert!(text.contains("name=\"s&amp;t\""));
        assert!(text.contains("<ssv:Parameter name=\"body_mass\"><ssv:Real value=\"81.5\"/></ssv:Parameter>"), "{text}");
        assert!(text.contains("<ssv:Parameter name=\"posture\"><ssv:Integer value=\"1\"/>"));
        assert!(text.contains("<ssv:Parameter name=\"feet_on_seat\"><ssv:Boolean value=\"true\"/>"));
        assert!(!text.contains("parameter_file"));
        assert_eq!(text.matches("<ssv:Parameter ").count(), parameter_values(&p).len());
    }
}
