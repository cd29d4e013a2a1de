//! The value reference of a variable: the number `modelDescription/<id>.xml` gives it,
//! unique across types within one description.

/// A value reference of one model description. The generated `vr::` constants are of this
/// type; the C API converts the raw `fmi2ValueReference` of an importer at the boundary
/// (`fmi::value_references`: `repr(transparent)`, so an importer's array is viewed in place).
/// `Display` shows the number, as the FMI messages and the model description do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(transparent)]
pub struct ValueReference(u32);

impl ValueReference {
    pub const fn new(value_reference: u32) -> ValueReference {
        ValueReference(value_reference)
    }

    /// The number, as in the model description and the C API.
    pub const fn get(self) -> u32 {
        self.0
    }
}

impl std::fmt::Display for ValueReference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(&self.0, f)
    }
}

#[cfg(test)]
mod tests {
    use super::ValueReference;

    #[test]
    fn shows_the_number_and_orders_by_it() {
        assert_eq!(ValueReference::new(u32::MAX).get(), u32::MAX);
        assert_eq!(ValueReference::new(42).to_string(), "42");
        assert!(ValueReference::new(1) < ValueReference::new(2));
    }
}
