//! SeatedHuman: the seated human body under whole-body vibration (the 2-D dynamic FE model
//! of sitting man of Pankoke, Buck & Wölfel, J. Sound Vib. 1998), as a pure-Rust core and
//! an FMI 2.0 co-simulation FMU. The papers behind every model: `docs/references.md`.
//!
//! Floors, from the physics out; a module imports only from floors below its own
//! (`ARCHITECTURE.md`, checked by `tests/architecture.rs`):
//! - [`numerics`]: state-space form, exact discretisation, modes and modal damping,
//!   integrators, feedback;
//! - [`mechanics`]: planar multibody assembly (rigid bodies, linear springs, rigid joints
//!   eliminated as constraints) and the support-driven state space;
//! - [`analysis`]: frequency response functions; [`assessment`]: ISO 2631-1/-5 whole-body
//!   vibration assessment, crossing and rainflow counts (neither knows a model);
//! - [`models`]: one folder per paper (SeatedHuman, SeatVehicle, SemiSupineHuman,
//!   SagittalSpine, StandingHuman, SuspendedDriver), physics only;
//! - [`calibration`]: fitting the model to measured data, effect library, model selection;
//! - [`cosim`]: what a co-simulation model offers (pure Rust), the variable bindings of
//!   each model and the registry of FMUs;
//! - [`fmi`]: the FMI 2.0 C API adapter; [`studies`]: vehicle coupling scenarios and sweeps;
//! - `pictures`: drawings of the models; [`cli`]: the `seated-human` command-line tool
//!   (modes, FRFs, simulation, export, calibrate, synth, sweep).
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
pub mod mechanics;
pub mod models;
pub mod numerics;
/// The one CSV reader (BOM, quoting, `,`/`;`/tab), knowing nothing of the rest of the crate.
pub mod tabular;
/// Drawings of the models from their assemblies, mode shapes and the FMUs' icons (a front
/// end of the model: SVG and PNG, no clap): `cargo xtask fmu` and `seated-human modes --plot`.
#[cfg(feature = "pictures")]
pub mod pictures;
pub mod studies;
