//! Vehicle coupling scenarios and sweeps, in one process, on the co-simulation models the
//! FMUs serve ([`crate::cosim::bindings`]) and the assessment of [`crate::assessment`]:
//! - [`coupled`]: SeatedHuman in SeatVehicle under the fixed-step Jacobi master of
//!   [`crate::cosim::master`], and the monolithic reference;
//! - [`sweep`]: seat stiffness × damping × road × speed × subject, on worker threads;
//! - [`driver_sweep`]: SuspendedDriver on SeatVehicle, Gągorowski's stiffness sweep.
//!
//! No files and no command-line types: `crate::cli` writes the tables and plots.

pub mod coupled;
#[cfg(feature = "cli")]
pub mod driver_sweep;
#[cfg(feature = "cli")]
pub mod sweep;

/// Why a study failed: a model could not be built, or the co-simulation master stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum StudyError {
    Model(crate::cosim::ModelError),
    Master(crate::cosim::master::MasterError),
}

impl std::fmt::Display for StudyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StudyError::Model(e) => e.fmt(f),
            StudyError::Master(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for StudyError {}

impl From<crate::cosim::ModelError> for StudyError {
    fn from(e: crate::cosim::ModelError) -> Self {
        StudyError::Model(e)
    }
}

impl From<crate::cosim::master::MasterError> for StudyError {
    fn from(e: crate::cosim::master::MasterError) -> Self {
        StudyError::Master(e)
    }
}
