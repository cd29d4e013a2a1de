//! Vehicle coupling scenarios and sweeps, in one process, on the co-simulation models the
//! FMUs serve ([`crate::cosim::bindings`]) and the assessment of [`crate::assessment`]:
//! - [`coupled`]: SeatedHuman in SeatVehicle under a fixed-step Jacobi master, and the
//!   monolithic reference;
//! - [`sweep`]: seat stiffness × damping × road × speed × subject, on worker threads;
//! - [`driver_sweep`]: SuspendedDriver on SeatVehicle, Gągorowski's stiffness sweep.
//!
//! No files and no command-line types: `crate::cli` writes the tables and plots.

pub mod coupled;
#[cfg(feature = "cli")]
pub mod driver_sweep;
#[cfg(feature = "cli")]
pub mod sweep;
