//! Value references between the C API and the library: an importer's `fmi2ValueReference`
//! array viewed as [`ValueReference`]s in place, and back (for importers written in Rust that
//! take plain numbers). `ValueReference` is `repr(transparent)` over `u32`.

use crate::cosim::ValueReference;

/// The raw value references an importer passes (`const fmi2ValueReference vr[]`) as value
/// references, without copying.
pub fn from_raw(raw: &[u32]) -> &[ValueReference] {
    // SAFETY: `ValueReference` is `repr(transparent)` over `u32`: same size, alignment and
    // validity, so the slice reinterpreted has the same length and lifetime.
    unsafe { std::slice::from_raw_parts(raw.as_ptr().cast::<ValueReference>(), raw.len()) }
}

/// Value references as the raw numbers an FMI importer takes, without copying (the inverse
/// of [`from_raw`]).
pub fn as_raw(references: &[ValueReference]) -> &[u32] {
    // SAFETY: as in `from_raw`, the other way round.
    unsafe { std::slice::from_raw_parts(references.as_ptr().cast::<u32>(), references.len()) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn views_raw_references_in_place_both_ways() {
        let raw = [7_u32, 0, u32::MAX];
        let references = from_raw(&raw);
        assert_eq!(references, &[ValueReference::new(7), ValueReference::new(0), ValueReference::new(u32::MAX)]);
        assert_eq!(as_raw(references), &raw);
        assert_eq!(as_raw(references).as_ptr(), raw.as_ptr());
    }
}
