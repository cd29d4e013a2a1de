//! Just enough of an FMI 2.0 `modelDescription.xml` for packaging and documentation.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Debug, Clone, Default)]
pub struct ModelInfo {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: String,
    pub generation_tool: String,
    /// `modelIdentifier` of the CoSimulation element.
    pub model_identifier: String,
    pub has_model_exchange: bool,
    /// Attributes of the CoSimulation element (capability flags).
    pub co_simulation: BTreeMap<String, String>,
    pub default_experiment: BTreeMap<String, String>,
    /// Enumeration types: name and items (name, value).
    pub enumerations: Vec<(String, Vec<(String, String)>)>,
    pub variables: Vec<Variable>,
}

#[derive(Debug, Clone, Default)]
pub struct Variable {
    pub name: String,
    pub value_reference: String,
    pub description: String,
    pub causality: String,
    pub variability: String,
    pub initial: String,
    /// Real, Integer, Boolean, String or Enumeration.
    pub type_name: String,
    pub declared_type: String,
    pub start: String,
    pub unit: String,
    pub min: String,
    pub max: String,
}

fn attributes(e: &BytesStart) -> crate::Result<BTreeMap<String, String>> {
    let mut map = BTreeMap::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|err| format!("bad XML attribute: {err}"))?;
        let key = attr.key.as_ref().to_string();
        let value = quick_xml::escape::unescape(&attr.value)
            .map_err(|err| format!("bad XML attribute value of {key}: {err}"))?
            .into_owned();
        map.insert(key, value);
    }
    Ok(map)
}

impl ModelInfo {
    pub fn from_path(path: &Path) -> crate::Result<ModelInfo> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        ModelInfo::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    pub fn parse(text: &str) -> crate::Result<ModelInfo> {
        let mut reader = Reader::from_str(text);
        let mut info = ModelInfo::default();
        let mut in_variable = false;
        let mut in_enumeration_type: Option<usize> = None;
        let mut simple_type_name = String::new();
        loop {
            let event = reader
                .read_event()
                .map_err(|e| format!("XML error at byte {}: {e}", reader.error_position()))?;
            let (e, is_empty) = match &event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    match e.name().as_ref() {
                        "ScalarVariable" => in_variable = false,
                        "SimpleType" => in_enumeration_type = None,
                        _ => {}
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let a = attributes(e)?;
            let get = |k: &str| a.get(k).cloned().unwrap_or_default();
            match e.name().as_ref() {
                "fmiModelDescription" => {
                    info.fmi_version = get("fmiVersion");
                    info.model_name = get("modelName");
                    info.guid = get("guid");
                    info.description = get("description");
                    info.generation_tool = get("generationTool");
                }
                "CoSimulation" => {
                    info.model_identifier = get("modelIdentifier");
                    info.co_simulation = a.clone();
                }
                "ModelExchange" => info.has_model_exchange = true,
                "DefaultExperiment" => info.default_experiment = a.clone(),
                "SimpleType" => simple_type_name = get("name"),
                "Enumeration" if !in_variable => {
                    info.enumerations.push((simple_type_name.clone(), Vec::new()));
                    in_enumeration_type = Some(info.enumerations.len() - 1);
                }
                "Item" => {
                    if let Some(i) = in_enumeration_type {
                        info.enumerations[i].1.push((get("name"), get("value")));
                    }
                }
                "ScalarVariable" => {
                    info.variables.push(Variable {
                        name: get("name"),
                        value_reference: get("valueReference"),
                        description: get("description"),
                        causality: a.get("causality").cloned().unwrap_or("local".into()),
                        variability: a.get("variability").cloned().unwrap_or("continuous".into()),
                        initial: get("initial"),
                        ..Variable::default()
                    });
                    in_variable = !is_empty;
                }
                name @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration")
                    if in_variable =>
                {
                    if let Some(v) = info.variables.last_mut() {
                        v.type_name = name.to_string();
                        v.declared_type = get("declaredType");
                        v.start = get("start");
                        v.unit = get("unit");
                        v.min = get("min");
                        v.max = get("max");
                    }
                }
                _ => {}
            }
        }
        if info.fmi_version != "2.0" {
            return Err(format!("fmiVersion is {:?}, expected \"2.0\"", info.fmi_version));
        }
        if info.model_identifier.is_empty() {
            return Err("no CoSimulation element with a modelIdentifier".into());
        }
        Ok(info)
    }

    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn value_reference(&self, name: &str) -> crate::Result<u32> {
        let v = self
            .variable(name)
            .ok_or_else(|| format!("the model description has no variable {name}"))?;
        v.value_reference
            .parse()
            .map_err(|_| format!("bad valueReference of {name}: {:?}", v.value_reference))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}" description="a &amp; b">
  <CoSimulation modelIdentifier="Mid" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions><SimpleType name="P"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="3" causality="parameter" variability="fixed"><Real unit="m" start="1.5"/></ScalarVariable>
    <ScalarVariable name="p" valueReference="4" causality="parameter" variability="fixed"><Enumeration declaredType="P" start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="5" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_and_types() {
        let info = ModelInfo::parse(XML).unwrap();
        assert_eq!(info.model_identifier, "Mid");
        assert_eq!(info.description, "a & b");
        assert_eq!(info.enumerations, vec![("P".to_string(), vec![("a".into(), "1".into()), ("b".into(), "2".into())])]);
        assert_eq!(info.variables.len(), 3);
        assert_eq!(info.variables[0].unit, "m");
        assert_eq!(info.variables[0].start, "1.5");
        assert_eq!(info.variables[1].type_name, "Enumeration");
        assert_eq!(info.variables[1].declared_type, "P");
        assert_eq!(info.variables[2].variability, "continuous");
        assert_eq!(info.value_reference("y").unwrap(), 5);
    }

    #[test]
    fn rejects_other_fmi_versions() {
        assert!(ModelInfo::parse(&XML.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"")).is_err());
    }
}
