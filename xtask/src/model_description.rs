//! Just enough of an FMI 2.0 `modelDescription.xml` for packaging and documentation, read
//! with the serde structs build.rs checks the descriptions with (one reader, one spelling of
//! each element).

#[path = "../../src/model_description_schema.rs"]
mod schema;

use std::collections::BTreeMap;
use std::path::Path;

#[derive(Debug, Clone, Default)]
pub struct ModelInfo {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: String,
    /// `modelIdentifier` of the CoSimulation element.
    pub model_identifier: String,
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

impl ModelInfo {
    pub fn from_path(path: &Path) -> crate::Result<ModelInfo> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        ModelInfo::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The description read by the serde structs build.rs checks with, then flattened to
    /// text for the pages and the packaging.
    pub fn parse(text: &str) -> crate::Result<ModelInfo> {
        let document: schema::XmlModelDescription =
            quick_xml::de::from_str(text).map_err(|e| format!("not a valid FMI 2.0 model description: {e}"))?;
        if document.fmi_version != "2.0" {
            return Err(format!("fmiVersion is {:?}, expected \"2.0\"", document.fmi_version));
        }
        let co_simulation = document.co_simulation.as_ref().filter(|c| !c.model_identifier.is_empty());
        let co_simulation = co_simulation.ok_or("no CoSimulation element with a modelIdentifier")?;
        let mut capabilities: BTreeMap<String, String> =
            co_simulation.capabilities().into_iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
        capabilities.insert("modelIdentifier".into(), co_simulation.model_identifier.clone());
        let mut default_experiment = BTreeMap::new();
        if let Some(d) = &document.default_experiment {
            let attributes = [("startTime", &d.start_time), ("stopTime", &d.stop_time), ("tolerance", &d.tolerance), ("stepSize", &d.step_size)];
            for (name, value) in attributes {
                if let Some(v) = value {
                    default_experiment.insert(name.to_string(), v.clone());
                }
            }
        }
        let simple_types = document.type_definitions.iter().flat_map(|t| &t.simple_types);
        let enumerations = simple_types
            .filter_map(|t| t.enumeration.as_ref().map(|e| (t.name.clone(), e.items.iter().map(|i| (i.name.clone(), i.value.clone())).collect())))
            .collect();
        Ok(ModelInfo {
            fmi_version: document.fmi_version.clone(),
            model_name: document.model_name.clone().unwrap_or_default(),
            guid: document.guid.clone(),
            description: document.description.clone().unwrap_or_default(),
            model_identifier: co_simulation.model_identifier.clone(),
            co_simulation: capabilities,
            default_experiment,
            enumerations,
            variables: document.model_variables.variables.iter().map(variable).collect(),
        })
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

/// One variable as text: its type element's attributes, FMI's defaults for causality and
/// variability.
fn variable(v: &schema::XmlScalarVariable) -> Variable {
    let typed = [("Real", &v.real), ("Integer", &v.integer), ("Boolean", &v.boolean), ("String", &v.string), ("Enumeration", &v.enumeration)];
    let (type_name, attributes) = typed.into_iter().find_map(|(n, a)| a.as_ref().map(|a| (n, a))).unwrap_or(("", &EMPTY));
    let text = |a: &Option<String>| a.clone().unwrap_or_default();
    Variable {
        name: v.name.clone(),
        value_reference: v.value_reference.clone(),
        description: text(&v.description),
        causality: v.causality.clone().unwrap_or("local".into()),
        variability: v.variability.clone().unwrap_or("continuous".into()),
        initial: text(&v.initial),
        type_name: type_name.to_string(),
        declared_type: text(&attributes.declared_type),
        start: text(&attributes.start),
        unit: text(&attributes.unit),
        min: text(&attributes.min),
        max: text(&attributes.max),
    }
}

const EMPTY: schema::XmlTypeAttributes = schema::XmlTypeAttributes {
    declared_type: None,
    unit: None,
    display_unit: None,
    start: None,
    min: None,
    max: None,
    derivative: None,
};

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
  <ModelStructure><Outputs><Unknown index="3"/></Outputs></ModelStructure>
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
