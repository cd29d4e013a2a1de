//! The FMUs this library serves, found by the GUID the importer passes to `fmi2Instantiate`.

use super::{ModelDescription, ModelFactory};

/// One FMU served by this library.
pub struct RegisteredModel {
    pub description: &'static ModelDescription,
    pub factory: ModelFactory,
}

/// Every model of this library. One shared library serves them all: the packaged
/// `<modelIdentifier>.so` of each FMU is this same binary.
pub fn models() -> &'static [RegisteredModel] {
    &[]
}

pub fn find_by_guid(guid: &str) -> Option<&'static RegisteredModel> {
    models().iter().find(|m| m.description.guid == guid)
}
