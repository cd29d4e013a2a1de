//! SeatedHuman: the seated human body under whole-body vibration (the 2-D dynamic FE model
//! of sitting man of Pankoke, Buck & Wölfel, J. Sound Vib. 1998), as a pure-Rust core and
//! an FMI 2.0 co-simulation FMU. The papers behind every model: `docs/references.md`.
//!
//! Layers, from the physics out:
//! - [`model`]: planar multibody assembly (rigid bodies, linear springs, rigid joints
//!   eliminated as constraints) and the model definitions built on it (SeatedHuman,
//!   SeatVehicle);
//! - [`numerics`]: state-space form, exact discretisation, modes and modal damping;
//! - [`analysis`]: frequency response functions;
//! - [`assessment`]: ISO 2631-1/-5 whole-body vibration assessment, crossing and rainflow counts;
//! - [`calibration`]: fitting the model to measured data, effect library, model selection;
//! - [`cli`]: the `seated-human` command-line tool (modes, FRFs, simulation, export,
//!   calibrate, synth, sweep);
//! - [`cosim`]: what a co-simulation model offers (pure Rust), and the registry of FMUs;
//! - [`fmi`]: the FMI 2.0 C API adapter.
//!
//! The cargo feature `cli` (on by default) adds the command-line tool, calibration, the
//! sweeps and their reports with the crates only they need (clap, plotters, rustfft,
//! indicatif); the FMU binaries are built without it.

pub mod analysis;
pub mod assessment;
#[cfg(feature = "cli")]
pub mod calibration;
#[cfg(feature = "cli")]
pub mod cli;
pub mod cosim;
pub mod fmi;
pub mod model;
pub mod numerics;
/// The one CSV reader (BOM, quoting, `,`/`;`/tab), knowing nothing of the rest of the crate.
#[cfg(feature = "cli")]
pub mod tabular;
/// Drawings of the models from their assemblies, mode shapes and the FMUs' icons (a front
/// end of the model: SVG and PNG, no clap): `cargo xtask fmu` and `seated-human modes --plot`.
#[cfg(feature = "pictures")]
pub mod pictures;
