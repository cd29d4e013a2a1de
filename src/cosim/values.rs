//! Current values of all variables of one instance, addressed by value reference.

use super::variables::{ModelDescription, StartValue, ValueType};

/// Values of every variable, initialised from the start values of the description.
/// Value references are unique across types (checked by `build.rs`).
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    description: &'static ModelDescription,
    slots: Vec<Slot>,
}

#[derive(Debug, Clone, PartialEq)]
enum Slot {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Values {
    pub fn new(description: &'static ModelDescription) -> Self {
        let slots = description
            .variables
            .iter()
            .map(|v| match (v.value_type, v.start) {
                (_, Some(StartValue::Real(x))) => Slot::Real(x),
                (_, Some(StartValue::Integer(i))) => Slot::Integer(i),
                (_, Some(StartValue::Boolean(b))) => Slot::Boolean(b),
                (_, Some(StartValue::String(s))) => Slot::String(s.to_string()),
                (ValueType::Real, None) => Slot::Real(0.0),
                (ValueType::Integer | ValueType::Enumeration, None) => Slot::Integer(0),
                (ValueType::Boolean, None) => Slot::Boolean(false),
                (ValueType::String, None) => Slot::String(String::new()),
            })
            .collect();
        Values { description, slots }
    }

    pub fn description(&self) -> &'static ModelDescription {
        self.description
    }

    fn index(&self, value_reference: u32) -> usize {
        self.description
            .variables
            .iter()
            .position(|v| v.value_reference == value_reference)
            .unwrap_or_else(|| panic!("unknown value reference {value_reference}"))
    }

    /// Value of a Real variable. Panics on an unknown reference or a type mismatch:
    /// models only use the generated `vr::` constants.
    pub fn real(&self, value_reference: u32) -> f64 {
        match &self.slots[self.index(value_reference)] {
            Slot::Real(x) => *x,
            other => panic!("value reference {value_reference} is not Real: {other:?}"),
        }
    }

    /// Value of an Integer or Enumeration variable.
    pub fn integer(&self, value_reference: u32) -> i32 {
        match &self.slots[self.index(value_reference)] {
            Slot::Integer(i) => *i,
            other => panic!("value reference {value_reference} is not Integer: {other:?}"),
        }
    }

    pub fn boolean(&self, value_reference: u32) -> bool {
        match &self.slots[self.index(value_reference)] {
            Slot::Boolean(b) => *b,
            other => panic!("value reference {value_reference} is not Boolean: {other:?}"),
        }
    }

    pub fn string(&self, value_reference: u32) -> &str {
        match &self.slots[self.index(value_reference)] {
            Slot::String(s) => s,
            other => panic!("value reference {value_reference} is not String: {other:?}"),
        }
    }

    pub fn set_real(&mut self, value_reference: u32, value: f64) {
        let i = self.index(value_reference);
        self.slots[i] = Slot::Real(value);
    }

    pub fn set_integer(&mut self, value_reference: u32, value: i32) {
        let i = self.index(value_reference);
        self.slots[i] = Slot::Integer(value);
    }

    pub fn set_boolean(&mut self, value_reference: u32, value: bool) {
        let i = self.index(value_reference);
        self.slots[i] = Slot::Boolean(value);
    }

    pub fn set_string(&mut self, value_reference: u32, value: &str) {
        let i = self.index(value_reference);
        self.slots[i] = Slot::String(value.to_string());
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

    pub fn clear(&mut self) {
        self.entries.clear();
    }
}
