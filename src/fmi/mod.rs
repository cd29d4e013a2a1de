//! FMI 2.0 Co-Simulation C API: the thin adapter at the edge. `unsafe` and `extern "C"`
//! live here alone.
//!
//! - [`types`]: the C types of the standard;
//! - [`exports`]: the 34 exported functions, each a null-checked, panic-catching frame
//!   around a method of [`instance::Instance`];
//! - [`state_machine`]: which call is allowed in which state (one table);
//! - [`instance`]: one instance in plain Rust (values, model, time, checks);
//! - [`derivatives`]: `fmi2GetDirectionalDerivative` (∂outputs/∂inputs);
//! - [`snapshot`]: FMU states and their serialized form;
//! - [`logger`]: the importer's logger with the categories of `fmi2SetDebugLogging`;
//! - [`resource_location`]: `fmuResourceLocation` URI → path;
//! - [`start_values`]: start values carried in `resources/start_values.json` (baked FMUs);
//! - [`value_references`]: an importer's value-reference array viewed as `ValueReference`s.
//!
//! Instances share nothing: no mutable globals; the component pointer is a boxed
//! [`instance::Instance`], so instances can live on different threads.

pub mod derivatives;
pub mod exports;
pub mod instance;
pub mod logger;
pub mod resource_location;
pub mod snapshot;
pub mod start_values;
pub mod state_machine;
pub mod types;
pub mod value_references;

pub use exports::*;
pub use resource_location::{parse_resource_location, ResourceLocationError};
