//! The kinds of an FMI 2.0 scalar variable (type, causality, variability, initial).
//! Shared by the library and `build.rs` (included there with `#[path]`), so the build-time
//! checks and the run-time tables use the same definitions.

/// FMI 2.0 base type of a scalar variable. Enumerations travel as `fmi2Integer`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl ValueType {
    /// The FMI element name (`Real`, `Integer`, ...).
    pub fn name(self) -> &'static str {
        match self {
            ValueType::Real => "Real",
            ValueType::Integer => "Integer",
            ValueType::Boolean => "Boolean",
            ValueType::String => "String",
            ValueType::Enumeration => "Enumeration",
        }
    }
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
