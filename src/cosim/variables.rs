//! Static description of a model's variables, as `build.rs` generates it from
//! `modelDescription/<modelIdentifier>.xml` (the single source of truth).

pub use super::variable_kinds::{Causality, Initial, ValueType, Variability};
pub use super::value_reference::ValueReference;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One item of an enumeration type (`<TypeDefinitions>/<SimpleType>/<Enumeration>/<Item>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumerationItem {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// An enumeration type; variables of it accept only the item values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumerationType {
    pub name: &'static str,
    pub items: &'static [EnumerationItem],
}

impl EnumerationType {
    pub fn item(&self, value: i32) -> Option<&'static EnumerationItem> {
        self.items.iter().find(|item| item.value == value)
    }
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VariableSpec {
    pub name: &'static str,
    pub value_reference: ValueReference,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    /// As declared, or the default the FMI 2.0 standard implies for this combination.
    pub initial: Option<Initial>,
    pub start: Option<StartValue>,
    /// Declared bounds (Real, Integer); for enumerations the item values bound instead.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// The declared enumeration type of an `Enumeration` variable.
    pub enumeration: Option<&'static EnumerationType>,
}

/// One `<ModelStructure>/<Outputs>/<Unknown>`: which inputs an output depends on directly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputDependencies {
    pub output: ValueReference,
    /// Value references of the variables the output depends on directly; `None` when the
    /// `dependencies` attribute is absent (which means: may depend on everything).
    pub depends_on: Option<&'static [ValueReference]>,
}

/// `<LogCategories>/<Category>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LogCategory {
    pub name: &'static str,
    pub description: &'static str,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// One FMU's model description, as far as the FMI layer needs it at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelDescription {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    /// In `<ModelVariables>` order (index `i` here is ScalarVariable index `i + 1`).
    pub variables: &'static [VariableSpec],
    /// `(value_reference, index into variables)`, sorted by value reference.
    pub value_reference_index: &'static [(ValueReference, u32)],
    pub log_categories: &'static [LogCategory],
    pub outputs: &'static [OutputDependencies],
    pub default_experiment: DefaultExperiment,
}

impl ModelDescription {
    /// Position of a variable in [`ModelDescription::variables`] (binary search).
    pub fn index_of(&self, value_reference: ValueReference) -> Option<usize> {
        self.value_reference_index
            .binary_search_by_key(&value_reference, |&(vr, _)| vr)
            .ok()
            .map(|i| self.value_reference_index[i].1 as usize)
    }

    pub fn variable(&self, value_reference: ValueReference) -> Option<&'static VariableSpec> {
        self.index_of(value_reference).map(|i| &self.variables[i])
    }

    pub fn variable_by_name(&self, name: &str) -> Option<&'static VariableSpec> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn has_log_category(&self, name: &str) -> bool {
        self.log_categories.iter().any(|c| c.name == name)
    }
}
