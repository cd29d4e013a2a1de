//! The one reader of an FMI 2.0 `modelDescription.xml`: the serde structs of the document,
//! as far as this project checks or uses it. Both readers of the descriptions include this
//! file (`#[path]`): `build.rs`, which checks them and generates the Rust tables, and
//! `xtask/src/model_description.rs`, which packages and documents the FMUs; so an element
//! or attribute is spelled once. Attributes are read as text: the readers parse numbers
//! themselves, so that a malformed one gets a message naming the variable.
//!
//! Not a module of the library: it depends on serde only, and nothing here may name the
//! rest of the crate (build.rs compiles it before the crate exists).

// Each reader uses its own part of the document (build.rs the units and the model
// structure, xtask the names and capability flags).
#![allow(dead_code)]

use serde::de::IgnoredAny;
use serde::Deserialize;

#[derive(Deserialize)]
pub struct XmlModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@modelName")]
    pub model_name: Option<String>,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: Option<XmlCoSimulation>,
    #[serde(rename = "ModelExchange")]
    pub model_exchange: Option<IgnoredAny>,
    #[serde(rename = "UnitDefinitions")]
    pub unit_definitions: Option<XmlUnitDefinitions>,
    #[serde(rename = "TypeDefinitions")]
    pub type_definitions: Option<XmlTypeDefinitions>,
    #[serde(rename = "LogCategories")]
    pub log_categories: Option<XmlLogCategories>,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<XmlDefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: XmlModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: XmlModelStructure,
}

#[derive(Deserialize)]
pub struct XmlCoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: Option<String>,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: Option<String>,
    #[serde(rename = "@canInterpolateInputs")]
    pub can_interpolate_inputs: Option<String>,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: Option<String>,
    #[serde(rename = "@canRunAsynchronuously")]
    pub can_run_asynchronuously: Option<String>,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: Option<String>,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    pub can_not_use_memory_management_functions: Option<String>,
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub can_get_and_set_fmu_state: Option<String>,
    #[serde(rename = "@canSerializeFMUstate")]
    pub can_serialize_fmu_state: Option<String>,
    #[serde(rename = "@providesDirectionalDerivative")]
    pub provides_directional_derivative: Option<String>,
}

#[derive(Deserialize)]
pub struct XmlUnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<XmlUnit>,
}

#[derive(Deserialize)]
pub struct XmlUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit")]
    pub base_unit: Option<IgnoredAny>,
    #[serde(rename = "DisplayUnit", default)]
    pub display_units: Vec<XmlNamed>,
}

#[derive(Deserialize)]
pub struct XmlNamed {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
}

#[derive(Deserialize)]
pub struct XmlTypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<XmlSimpleType>,
}

#[derive(Deserialize)]
pub struct XmlSimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Real")]
    pub real: Option<IgnoredAny>,
    #[serde(rename = "Integer")]
    pub integer: Option<IgnoredAny>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<IgnoredAny>,
    #[serde(rename = "String")]
    pub string: Option<IgnoredAny>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<XmlEnumerationType>,
}

#[derive(Deserialize)]
pub struct XmlEnumerationType {
    #[serde(rename = "Item", default)]
    pub items: Vec<XmlItem>,
}

#[derive(Deserialize)]
pub struct XmlItem {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
}

#[derive(Deserialize)]
pub struct XmlLogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<XmlNamed>,
}

#[derive(Deserialize)]
pub struct XmlDefaultExperiment {
    #[serde(rename = "@startTime")]
    pub start_time: Option<String>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<String>,
    #[serde(rename = "@tolerance")]
    pub tolerance: Option<String>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<String>,
}

#[derive(Deserialize)]
pub struct XmlModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<XmlScalarVariable>,
}

#[derive(Deserialize)]
pub struct XmlScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "@causality")]
    pub causality: Option<String>,
    #[serde(rename = "@variability")]
    pub variability: Option<String>,
    #[serde(rename = "@initial")]
    pub initial: Option<String>,
    #[serde(rename = "Real")]
    pub real: Option<XmlTypeAttributes>,
    #[serde(rename = "Integer")]
    pub integer: Option<XmlTypeAttributes>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<XmlTypeAttributes>,
    #[serde(rename = "String")]
    pub string: Option<XmlTypeAttributes>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<XmlTypeAttributes>,
}

#[derive(Deserialize, Default)]
pub struct XmlTypeAttributes {
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
    #[serde(rename = "@start")]
    pub start: Option<String>,
    #[serde(rename = "@min")]
    pub min: Option<String>,
    #[serde(rename = "@max")]
    pub max: Option<String>,
    #[serde(rename = "@derivative")]
    pub derivative: Option<String>,
}

#[derive(Deserialize)]
pub struct XmlModelStructure {
    #[serde(rename = "Outputs")]
    pub outputs: Option<XmlUnknowns>,
    #[serde(rename = "Derivatives")]
    pub derivatives: Option<XmlUnknowns>,
    #[serde(rename = "InitialUnknowns")]
    pub initial_unknowns: Option<XmlUnknowns>,
}

#[derive(Deserialize, Default)]
pub struct XmlUnknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<XmlUnknown>,
}

#[derive(Deserialize)]
pub struct XmlUnknown {
    #[serde(rename = "@index")]
    pub index: String,
    #[serde(rename = "@dependencies")]
    pub dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind")]
    pub dependencies_kind: Option<String>,
}

impl XmlCoSimulation {
    /// The capability attributes present, by their XML names (FMI 2.0 table 4.3.1), in the
    /// standard's order.
    pub fn capabilities(&self) -> Vec<(&'static str, &str)> {
        let flags = [
            ("needsExecutionTool", &self.needs_execution_tool),
            ("canHandleVariableCommunicationStepSize", &self.can_handle_variable_communication_step_size),
            ("canInterpolateInputs", &self.can_interpolate_inputs),
            ("maxOutputDerivativeOrder", &self.max_output_derivative_order),
            ("canRunAsynchronuously", &self.can_run_asynchronuously),
            ("canBeInstantiatedOnlyOncePerProcess", &self.can_be_instantiated_only_once_per_process),
            ("canNotUseMemoryManagementFunctions", &self.can_not_use_memory_management_functions),
            ("canGetAndSetFMUstate", &self.can_get_and_set_fmu_state),
            ("canSerializeFMUstate", &self.can_serialize_fmu_state),
            ("providesDirectionalDerivative", &self.provides_directional_derivative),
        ];
        flags.into_iter().filter_map(|(name, value)| value.as_deref().map(|v| (name, v))).collect()
    }
}
