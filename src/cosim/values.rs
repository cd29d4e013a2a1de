//! Current values of all variables of one instance, addressed by value reference.

use super::variables::{ModelDescription, StartValue, ValueReference, ValueType, VariableSpec};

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
    UnknownReference { value_reference: ValueReference },
    /// The variable exists but holds another type than the value given or asked for.
    WrongType { value_reference: ValueReference, name: &'static str, value_type: ValueType, value: Value },
    /// The variable exists but is of another type than the accessor asked for.
    NotOfType { value_reference: ValueReference, name: &'static str, value_type: ValueType, requested: ValueType },
    /// No variable at this index of the description ([`Values::set_at`]).
    UnknownIndex { index: usize, count: usize },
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
            ValuesError::NotOfType { value_reference, name, value_type, requested } => write!(
                f,
                "value reference {value_reference} ({name}) is {}, not {}",
                value_type.name(),
                requested.name()
            ),
            ValuesError::UnknownIndex { index, count } => write!(f, "no variable at index {index} of {count}"),
            ValuesError::WrongCount { given, expected } => write!(f, "{given} values for {expected} variables"),
            ValuesError::SlotType { name, value_type } => write!(f, "value of {name} is not of type {}", value_type.name()),
        }
    }
}

impl std::error::Error for ValuesError {}

/// The position of a Real variable in [`Values`] (see [`Values::real_slot`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RealSlot(usize);

impl RealSlot {
    /// The variable's index in the description's variables.
    pub fn index(self) -> usize {
        self.0
    }
}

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
    pub fn get(&self, value_reference: ValueReference) -> Option<&Value> {
        self.description.index_of(value_reference).map(|i| &self.slots[i])
    }

    /// Replaces a value and returns the old one; refuses an unknown reference or a value
    /// of another type. Range checks are the FMI layer's business.
    pub fn set(&mut self, value_reference: ValueReference, value: Value) -> Result<Value, ValuesError> {
        let i = self.description.index_of(value_reference).ok_or(ValuesError::UnknownReference { value_reference })?;
        self.set_at(i, value)
    }

    /// The value of the variable at `index` of the description's variables (as
    /// [`ModelDescription::index_of`] gives it: a caller that has looked a reference up
    /// once reads by index after), `None` beyond the last.
    pub fn at(&self, index: usize) -> Option<&Value> {
        self.slots.get(index)
    }

    /// [`Values::set`] for the variable at `index` of the description's variables;
    /// refuses an index beyond the last or a value of another type.
    pub fn set_at(&mut self, index: usize, value: Value) -> Result<Value, ValuesError> {
        let count = self.description.variables.len();
        let (Some(spec), Some(slot)) = (self.description.variables.get(index), self.slots.get_mut(index)) else {
            return Err(ValuesError::UnknownIndex { index, count });
        };
        if !value.fits(spec.value_type) {
            return Err(ValuesError::WrongType { value_reference: spec.value_reference, name: spec.name, value_type: spec.value_type, value });
        }
        Ok(std::mem::replace(slot, value))
    }

    /// The value of a variable of type `requested`; refuses an unknown reference or a
    /// variable of another type.
    fn typed(&self, value_reference: ValueReference, requested: ValueType) -> Result<&Value, ValuesError> {
        let i = self.description.index_of(value_reference).ok_or(ValuesError::UnknownReference { value_reference })?;
        let value = &self.slots[i];
        if value.fits(requested) {
            Ok(value)
        } else {
            let spec = &self.description.variables[i];
            Err(ValuesError::NotOfType { value_reference, name: spec.name, value_type: spec.value_type, requested })
        }
    }

    /// Value of a Real variable; refuses an unknown reference or another type.
    /// Where the Real variable `value_reference` is held, for a caller that reads or writes
    /// it every step ([`Values::real_in_slot`], [`Values::set_real_in_slot`]): a look-up
    /// once instead of per access. `None` for an unknown reference or another type.
    pub fn real_slot(&self, value_reference: ValueReference) -> Option<RealSlot> {
        let index = self.description.index_of(value_reference)?;
        matches!(self.slots[index], Value::Real(_)).then_some(RealSlot(index))
    }

    /// The value in a slot of [`Values::real_slot`] (of a Values of the same description).
    pub fn real_in_slot(&self, slot: RealSlot) -> f64 {
        match self.slots[slot.0] {
            Value::Real(x) => x,
            _ => unreachable!("a RealSlot is made for a Real variable"),
        }
    }

    /// Sets the value in a slot of [`Values::real_slot`].
    pub fn set_real_in_slot(&mut self, slot: RealSlot, value: f64) {
        self.slots[slot.0] = Value::Real(value);
    }

    /// The slot of the variable at `index` of the description's variables if it is a Real
    /// variable (a caller that has looked the reference up reads and writes through it).
    #[inline]
    pub fn real_slot_at(&self, index: usize) -> Option<RealSlot> {
        matches!(self.slots.get(index), Some(Value::Real(_))).then_some(RealSlot(index))
    }

    pub fn try_real(&self, value_reference: ValueReference) -> Result<f64, ValuesError> {
        match self.typed(value_reference, ValueType::Real)? {
            Value::Real(x) => Ok(*x),
            _ => unreachable!("typed() checked the type"),
        }
    }

    /// Value of an Integer or Enumeration variable; refuses an unknown reference or
    /// another type.
    pub fn try_integer(&self, value_reference: ValueReference) -> Result<i32, ValuesError> {
        match self.typed(value_reference, ValueType::Integer)? {
            Value::Integer(i) => Ok(*i),
            _ => unreachable!("typed() checked the type"),
        }
    }

    /// Value of a Boolean variable; refuses an unknown reference or another type.
    pub fn try_boolean(&self, value_reference: ValueReference) -> Result<bool, ValuesError> {
        match self.typed(value_reference, ValueType::Boolean)? {
            Value::Boolean(b) => Ok(*b),
            _ => unreachable!("typed() checked the type"),
        }
    }

    /// Value of a String variable; refuses an unknown reference or another type.
    pub fn try_string(&self, value_reference: ValueReference) -> Result<&str, ValuesError> {
        match self.typed(value_reference, ValueType::String)? {
            Value::String(s) => Ok(s),
            _ => unreachable!("typed() checked the type"),
        }
    }

    // The accessors below panic on a wrong reference, and are for value references fixed
    // in the code only: the generated `vr::` constants, which build.rs makes from the same
    // `modelDescription/<id>.xml` as the description, so each exists with its type by
    // construction. References that come from outside (an importer through the C API, a
    // file, a lookup by name, a connection table) go through `get`/`set` or the `try_`
    // accessors, which return a `ValuesError`: the FMI layer checks every reference an
    // importer passes (`Instance::get_values`, `Instance::set_values`) before it reaches a
    // model, and the master's in-process instance reads and writes through `try_real`/`set`.

    /// Value of a Real variable.
    ///
    /// # Panics
    /// On a reference that is not a Real variable of this description (a programming
    /// error: see [`Values::try_real`] for references from outside).
    pub fn real(&self, value_reference: ValueReference) -> f64 {
        self.try_real(value_reference).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Value of an Integer or Enumeration variable.
    ///
    /// # Panics
    /// On a reference that is not an Integer or Enumeration variable of this description.
    pub fn integer(&self, value_reference: ValueReference) -> i32 {
        self.try_integer(value_reference).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Value of a Boolean variable.
    ///
    /// # Panics
    /// On a reference that is not a Boolean variable of this description.
    pub fn boolean(&self, value_reference: ValueReference) -> bool {
        self.try_boolean(value_reference).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Value of a String variable.
    ///
    /// # Panics
    /// On a reference that is not a String variable of this description.
    pub fn string(&self, value_reference: ValueReference) -> &str {
        self.try_string(value_reference).unwrap_or_else(|e| panic!("{e}"))
    }

    fn set_or_panic(&mut self, value_reference: ValueReference, value: Value) {
        if let Err(e) = self.set(value_reference, value) {
            panic!("{e}");
        }
    }

    // The setters below, like the accessors above, are for the generated `vr::`
    // constants; [`Values::set`] refuses instead of panicking.

    /// # Panics
    /// On a reference that is not a Real variable of this description.
    pub fn set_real(&mut self, value_reference: ValueReference, value: f64) {
        self.set_or_panic(value_reference, Value::Real(value));
    }

    /// # Panics
    /// On a reference that is not an Integer or Enumeration variable of this description.
    pub fn set_integer(&mut self, value_reference: ValueReference, value: i32) {
        self.set_or_panic(value_reference, Value::Integer(value));
    }

    /// # Panics
    /// On a reference that is not a Boolean variable of this description.
    pub fn set_boolean(&mut self, value_reference: ValueReference, value: bool) {
        self.set_or_panic(value_reference, Value::Boolean(value));
    }

    /// # Panics
    /// On a reference that is not a String variable of this description.
    pub fn set_string(&mut self, value_reference: ValueReference, value: &str) {
        self.set_or_panic(value_reference, Value::String(value.to_string()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::generated::seated_human::{vr, DESCRIPTION};

    #[test]
    fn typed_accessors_refuse_unknown_references_and_other_types() {
        let values = Values::new(&DESCRIPTION);
        assert_eq!(values.try_real(ValueReference::new(999_999)), Err(ValuesError::UnknownReference { value_reference: ValueReference::new(999_999) }));
        assert_eq!(values.try_integer(ValueReference::new(999_999)).unwrap_err().to_string(), "unknown value reference 999999");
        let error = values.try_integer(vr::SEAT_AZ).unwrap_err();
        assert!(matches!(error, ValuesError::NotOfType { value_reference: vr::SEAT_AZ, .. }), "{error:?}");
        assert!(error.to_string().ends_with("is Real, not Integer"), "{error}");
        assert_eq!(values.try_real(vr::SEAT_AZ), Ok(values.real(vr::SEAT_AZ)));
    }

    #[test]
    fn set_and_from_slots_refuse_with_the_messages_the_fmi_layer_logs() {
        let mut values = Values::new(&DESCRIPTION);
        assert_eq!(values.set(ValueReference::new(999_999), Value::Real(1.0)).unwrap_err().to_string(), "unknown value reference 999999");
        let wrong = values.set(vr::SEAT_AZ, Value::Boolean(true)).unwrap_err();
        assert!(wrong.to_string().starts_with(&format!("value reference {} (", vr::SEAT_AZ)), "{wrong}");
        let count = Values::from_slots(&DESCRIPTION, vec![]).unwrap_err();
        assert_eq!(count.to_string(), format!("0 values for {} variables", DESCRIPTION.variables.len()));
    }
}

/// Time derivatives of Real inputs within the coming communication step
/// (`fmi2SetRealInputDerivatives`, orders 1 and 2); zero when the master gave none.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InputDerivatives {
    entries: Vec<(ValueReference, [f64; 2])>,
}

impl InputDerivatives {
    /// The `order`-th derivative (1 or 2) of the input with this value reference.
    pub fn get(&self, value_reference: ValueReference, order: usize) -> f64 {
        assert!((1..=2).contains(&order), "derivative order {order} not held");
        self.entries
            .iter()
            .find(|(vr, _)| *vr == value_reference)
            .map_or(0.0, |(_, d)| d[order - 1])
    }

    pub fn set(&mut self, value_reference: ValueReference, order: usize, value: f64) {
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
    pub fn remove(&mut self, value_reference: ValueReference) {
        self.entries.retain(|(vr, _)| *vr != value_reference);
    }

    /// `(value_reference, [first, second derivative])` of every input that has any.
    pub fn iter(&self) -> impl Iterator<Item = (ValueReference, [f64; 2])> + '_ {
        self.entries.iter().copied()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    pub fn clear(&mut self) {
        self.entries.clear();
    }
}
