//! The FMUs this library serves, found by the GUID the importer passes to `fmi2Instantiate`.
//!
//! To add a model: write `modelDescription/<Id>.xml` (build.rs generates
//! `generated::<id>::DESCRIPTION`), bind its variables in [`super::bindings`] (an
//! implementation of [`super::CoSimulation`]), and add one [`RegisteredModel`] to
//! [`MODELS`]. Tests serve their own models without touching this list through the FMI
//! layer's `instantiate_registered`.

use super::{ModelDescription, ModelFactory};

/// One FMU served by this library: its description and how to build an instance.
pub struct RegisteredModel {
    pub description: &'static ModelDescription,
    /// Called with the current values when the FMI layer needs a model: at
    /// `fmi2ExitInitializationMode`, when a calculated parameter or output is read in
    /// initialization mode, and when an FMU state is restored.
    pub factory: ModelFactory,
}

/// Every model of this library. One shared library serves them all: the packaged
/// `<modelIdentifier>.so` of each FMU is this same binary.
pub static MODELS: &[RegisteredModel] = &[
    RegisteredModel {
        description: &super::generated::seated_human::DESCRIPTION,
        factory: crate::cosim::bindings::seated_human::create,
    },
    RegisteredModel {
        description: &super::generated::seat_vehicle::DESCRIPTION,
        factory: crate::cosim::bindings::seat_vehicle::create,
    },
    RegisteredModel { description: &super::generated::semi_supine_human::DESCRIPTION, factory: crate::cosim::bindings::semi_supine::create },
    RegisteredModel { description: &super::generated::sagittal_spine::DESCRIPTION, factory: crate::cosim::bindings::sagittal_spine::create },
    RegisteredModel { description: &super::generated::standing_human::DESCRIPTION, factory: crate::cosim::bindings::standing::create },
    RegisteredModel { description: &super::generated::suspended_driver::DESCRIPTION, factory: crate::cosim::bindings::suspended_driver::create },
];

pub fn models() -> &'static [RegisteredModel] {
    MODELS
}

pub fn find_by_guid(guid: &str) -> Option<&'static RegisteredModel> {
    models().iter().find(|m| m.description.guid == guid)
}

/// The model whose modelIdentifier is `identifier` (for messages on a GUID mismatch).
pub fn find_by_identifier(identifier: &str) -> Option<&'static RegisteredModel> {
    models().iter().find(|m| m.description.model_identifier == identifier)
}
