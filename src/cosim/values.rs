//! Current values of all variables of one instance, addressed by value reference.

use super::variables::{ModelDescription, StartValue, ValueType, VariableSpec};

/// The value of one variable. Enumerations are held as `Integer`.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The zero value of a type (for variables without a start value).
    pub fn zero(value_type: ValueType) -> Value {
        match value_type {
            ValueType::Real => Value::Real(0.0),
            ValueType::Integer | ValueType::Enumeration => Value::Integer(0),
            ValueType::Boolean => Value::Boolean(false),
            ValueType::String => Value::String(String::new()),
        }
    }

    /// Whether a variable of `value_type` holds this kind of value.
    pub fn fits(&self, value_type: ValueType) -> bool {
        matches!(
            (self, value_type),
            (Value::Real(_), ValueType::Real)
                | (Value::Integer(_), ValueType::Integer | ValueType::Enumeration)
                | (Value::Boolean(_), ValueType::Boolean)
                | (Value::String(_), ValueType::String)
        )
    }
}

/// Why [`Values`] refused a value reference or a set of values. `Display` gives the
/// message the FMI layer logs.
#[derive(Debug, Clone, PartialEq)]
pub enum ValuesError {
    /// No variable of the description has this value reference.
    UnknownReference { value_reference: u32 },
    /// The variable exists but holds another type than the value given or asked for.
    WrongType { value_reference: u32, name: &'static str, value_type: ValueType, value: Value },
    /// [`Values::from_slots`] got another number of values than the description has
    /// variables.
    WrongCount { given: usize, expected: usize },
    /// [`Values::from_slots`] got a value of another type than its variable's.
    SlotType { name: &'static str, value_type: ValueType },
}

impl std::fmt::Display for ValuesError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ValuesError::UnknownReference { value_reference } => write!(f, "unknown value reference {value_reference}"),
            ValuesError::WrongType { value_reference, name, value_type, value } => {
                write!(f, "value reference {value_reference} ({name}) is {}, not {value:?}", value_type.name())
            }
            ValuesError::WrongCount { given, expected } => write!(f, "{given} values for {expected} variables"),
            ValuesError::SlotType { name, value_type } => write!(f, "value of {name} is not of type {}", value_type.name()),
        }
    }
}

impl std::error::Error for ValuesError {}

/// Values of every variable, initialised from the start values of the description.
/// Value references are unique across types (checked by `build.rs`).
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    description: &'static ModelDescription,
    slots: Vec<Value>,
}

impl Values {
    pub fn new(description: &'static ModelDescription) -> Self {
        let slots = description
            .variables
            .iter()
            .map(|v| match v.start {
                Some(StartValue::Real(x)) => Value::Real(x),
                Some(StartValue::Integer(i)) => Value::Integer(i),
                Some(StartValue::Boolean(b)) => Value::Boolean(b),
                Some(StartValue::String(s)) => Value::String(s.to_string()),
                None => Value::zero(v.value_type),
            })
            .collect();
        Values { description, slots }
    }

    /// Rebuilds values from [`Values::as_slice`] of the same description (FMU state
    /// deserialization); refuses a wrong count or a type that does not fit.
    pub fn from_slots(description: &'static ModelDescription, slots: Vec<Value>) -> Result<Self, ValuesError> {
        if slots.len() != description.variables.len() {
            return Err(ValuesError::WrongCount { given: slots.len(), expected: description.variables.len() });
        }
        for (spec, value) in description.variables.iter().zip(&slots) {
            if !value.fits(spec.value_type) {
                return Err(ValuesError::SlotType { name: spec.name, value_type: spec.value_type });
            }
        }
        Ok(Values { description, slots })
    }

    pub fn description(&self) -> &'static ModelDescription {
        self.description
    }

    /// All values, in the order of the description's variables.
    pub fn as_slice(&self) -> &[Value] {
        &self.slots
    }

    /// Every variable with its value.
    pub fn iter(&self) -> impl Iterator<Item = (&'static VariableSpec, &Value)> {
        self.description.variables.iter().zip(self.slots.iter())
    }

    /// The value of a variable, `None` for an unknown reference.
    pub fn get(&self, value_reference: u32) -> Option<&Value> {
        self.description.index_of(value_reference).map(|i| &self.slots[i])
    }

    /// Replaces a value and returns the old one; refuses an unknown reference or a value
    /// of another type. Range checks are the FMI layer's business.
    pub fn set(&mut self, value_reference: u32, value: Value) -> Result<Value, ValuesError> {
        let i = self.description.index_of(value_reference).ok_or(ValuesError::UnknownReference { value_reference })?;
        let spec = &self.description.variables[i];
        if !value.fits(spec.value_type) {
            return Err(ValuesError::WrongType { value_reference, name: spec.name, value_type: spec.value_type, value });
        }
        Ok(std::mem::replace(&mut self.slots[i], value))
    }

    fn slot(&self, value_reference: u32) -> &Value {
        self.get(value_reference)
            .unwrap_or_else(|| panic!("unknown value reference {value_reference}"))
    }

    fn set_or_panic(&mut self, value_reference: u32, value: Value) {
        if let Err(message) = self.set(value_reference, value) {
            panic!("{message}");
        }
    }

    /// Value of a Real variable. Panics on an unknown reference or a type mismatch:
    /// models only use the generated `vr::` constants.
    pub fn real(&self, value_reference: u32) -> f64 {
        match self.slot(value_reference) {
            Value::Real(x) => *x,
            other => panic!("value reference {value_reference} is not Real: {other:?}"),
        }
    }

    /// Value of an Integer or Enumeration variable.
    pub fn integer(&self, value_reference: u32) -> i32 {
        match self.slot(value_reference) {
            Value::Integer(i) => *i,
            other => panic!("value reference {value_reference} is not Integer: {other:?}"),
        }
    }

    pub fn boolean(&self, value_reference: u32) -> bool {
        match self.slot(value_reference) {
            Value::Boolean(b) => *b,
            other => panic!("value reference {value_reference} is not Boolean: {other:?}"),
        }
    }

    pub fn string(&self, value_reference: u32) -> &str {
        match self.slot(value_reference) {
            Value::String(s) => s,
            other => panic!("value reference {value_reference} is not String: {other:?}"),
        }
    }

    pub fn set_real(&mut self, value_reference: u32, value: f64) {
        self.set_or_panic(value_reference, Value::Real(value));
    }

    pub fn set_integer(&mut self, value_reference: u32, value: i32) {
        self.set_or_panic(value_reference, Value::Integer(value));
    }

    pub fn set_boolean(&mut self, value_reference: u32, value: bool) {
        self.set_or_panic(value_reference, Value::Boolean(value));
    }

    pub fn set_string(&mut self, value_reference: u32, value: &str) {
        self.set_or_panic(value_reference, Value::String(value.to_string()));
    }
}

/// Time derivatives of Real inputs within the coming communication step
/// (`fmi2SetRealInputDerivatives`, orders 1 and 2); zero when the master gave none.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InputDerivatives {
    entries: Vec<(u32, [f64; 2])>,
}

impl InputDerivatives {
    /// The `order`-th derivative (1 or 2) of the input with this value reference.
    pub fn get(&self, value_reference: u32, order: usize) -> f64 {
        assert!((1..=2).contains(&order), "derivative order {order} not held");
        self.entries
            .iter()
            .find(|(vr, _)| *vr == value_reference)
            .map_or(0.0, |(_, d)| d[order - 1])
    }

    pub fn set(&mut self, value_reference: u32, order: usize, value: f64) {
        assert!((1..=2).contains(&order), "derivative order {order} not held");
        match self.entries.iter_mut().find(|(vr, _)| *vr == value_reference) {
            Some((_, d)) => d[order - 1] = value,
            None => {
                let mut d = [0.0; 2];
                d[order - 1] = value;
                self.entries.push((value_reference, d));
            }
        }
    }

    /// Forgets the derivatives of one input (its value was set anew).
    pub fn remove(&mut self, value_reference: u32) {
        self.entries.retain(|(vr, _)| *vr != value_reference);
    }

    /// `(value_reference, [first, second derivative])` of every input that has any.
    pub fn iter(&self) -> impl Iterator<Item = (u32, [f64; 2])> + '_ {
        self.entries.iter().copied()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    pub fn clear(&mut self) {
        self.entries.clear();
    }
}
