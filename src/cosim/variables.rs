//! Static description of a model's variables, as `build.rs` generates it from
//! `modelDescription/<modelIdentifier>.xml` (the single source of truth).

/// FMI 2.0 base type of a scalar variable. Enumerations travel as `fmi2Integer`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VariableSpec {
    pub name: &'static str,
    pub value_reference: u32,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<StartValue>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

/// One FMU's model description, as far as the FMI layer needs it at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelDescription {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub variables: &'static [VariableSpec],
}

impl ModelDescription {
    pub fn variable(&self, value_reference: u32) -> Option<&'static VariableSpec> {
        self.variables.iter().find(|v| v.value_reference == value_reference)
    }

    pub fn variable_by_name(&self, name: &str) -> Option<&'static VariableSpec> {
        self.variables.iter().find(|v| v.name == name)
    }
}
