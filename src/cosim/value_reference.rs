//! The value reference of a variable: the number `modelDescription/<id>.xml` gives it,
//! unique across types within one description.

/// A value reference of one model description. The generated `vr::` constants are of this
/// type; the C API converts the raw `fmi2ValueReference` of an importer at the boundary.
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

    /// The raw value references an importer passes (`const fmi2ValueReference vr[]`) as
    /// value references, without copying.
    pub fn from_raw_slice(raw: &[u32]) -> &[ValueReference] {
        // SAFETY: `ValueReference` is `repr(transparent)` over `u32`: same size, alignment
        // and validity, so the slice reinterpreted has the same length and lifetime.
        unsafe { std::slice::from_raw_parts(raw.as_ptr().cast::<ValueReference>(), raw.len()) }
    }

    /// Value references as the raw numbers an FMI importer takes, without copying (the
    /// inverse of [`ValueReference::from_raw_slice`]).
    pub fn as_raw_slice(references: &[ValueReference]) -> &[u32] {
        // SAFETY: as in `from_raw_slice`, the other way round.
        unsafe { std::slice::from_raw_parts(references.as_ptr().cast::<u32>(), references.len()) }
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
    fn shows_the_number_and_views_raw_references_in_place() {
        let raw = [7_u32, 0, u32::MAX];
        let references = ValueReference::from_raw_slice(&raw);
        assert_eq!(references, &[ValueReference::new(7), ValueReference::new(0), ValueReference::new(u32::MAX)]);
        assert_eq!(references[2].get(), u32::MAX);
        assert_eq!(ValueReference::as_raw_slice(references), &raw);
        assert_eq!(ValueReference::new(42).to_string(), "42");
        assert!(ValueReference::new(1) < ValueReference::new(2));
    }
}
