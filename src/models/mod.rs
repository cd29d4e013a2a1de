//! The models, one folder per paper: parameters, geometry, assembly on
//! [`crate::mechanics`], and the checks against the paper. Physics only: no FMI variables,
//! no co-simulation (their bindings are in [`crate::cosim::bindings`]), no files or
//! command-line types. Failures are [`PhysicsError`]s (SeatedHuman, SemiSupineHuman) or
//! the model's own error enum (StandingHuman, SuspendedDriver, SagittalSpine, SeatVehicle).

pub mod sagittal_spine;
pub mod seat_vehicle;
pub mod seated_human;
pub mod semi_supine;
pub mod standing;
pub mod suspended_driver;

/// Why a model cannot be built from its parameters or stepped.
#[derive(Debug, Clone, PartialEq)]
pub enum PhysicsError {
    /// A parameter value is outside what the model can represent; `variable` is the
    /// parameter's name (the FMU variable of the same name, where there is one).
    InvalidValue { variable: String, message: String },
    /// The model cannot be built or stepped with these values.
    Failed(String),
}

impl std::fmt::Display for PhysicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PhysicsError::InvalidValue { variable, message } => write!(f, "{variable}: {message}"),
            PhysicsError::Failed(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for PhysicsError {}

/// A model whose assembly cannot be reduced or driven fails with the mechanics' message.
impl From<crate::mechanics::MechanicsError> for PhysicsError {
    fn from(error: crate::mechanics::MechanicsError) -> Self {
        PhysicsError::Failed(error.to_string())
    }
}
