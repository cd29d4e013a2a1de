//! The FMU variables of each model: one module per model that reads the parameters from
//! the variable values (tables generated from `modelDescription/<Id>.xml`), builds the
//! model of [`crate::models`], and implements [`super::CoSimulation`] (most through the
//! one linear adapter, [`super::linear_fmu`]). [`super::registry`] lists their factories.

pub mod sagittal_spine;
pub mod seat_vehicle;
pub mod seated_human;
pub mod semi_supine;
pub mod standing;
pub mod suspended_driver;
