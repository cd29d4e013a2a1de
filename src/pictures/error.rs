//! What can stop a drawing, a mode figure or an icon.

use crate::mechanics::MechanicsError;
use crate::models::sagittal_spine::SagittalSpineError;
use crate::models::PhysicsError;
use crate::numerics::modal::ModalError;
use std::fmt;
use std::path::PathBuf;

/// The error of the pictures' entry points. Its text is the message the command line and
/// `cargo xtask` print.
#[derive(Debug, Clone)]
pub enum PictureError {
    /// The model rejects its parameters (the model's error).
    Model(PhysicsError),
    /// SagittalSpine cannot be built (the model's error).
    Spine(SagittalSpineError),
    /// An assembly cannot be reduced (the mechanics' error).
    Mechanics(MechanicsError),
    /// The undamped modes cannot be computed (the numerics' error).
    Modes(ModalError),
    /// A recomputed mode shape is not at the model's frequency.
    ModeFrequency { index: usize, shape_hz: f64, model_hz: f64 },
    /// A body the drawing centres on is not in the assembly.
    MissingBody(&'static str),
    /// No drawing is made for this model identifier.
    NoDrawing(String),
    /// No icon is made for this model identifier.
    NoIcon(String),
    /// The icon of a model cannot be rasterised (the renderer's message).
    Icon { model: String, message: String },
    /// The icon's pixmap cannot be allocated.
    NoPixmap,
    /// A figure file or its folder cannot be written.
    Io { path: PathBuf, message: String },
}

impl fmt::Display for PictureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PictureError::Model(e) => e.fmt(f),
            PictureError::Spine(e) => e.fmt(f),
            PictureError::Mechanics(e) => e.fmt(f),
            PictureError::Modes(e) => e.fmt(f),
            PictureError::ModeFrequency { index, shape_hz, model_hz } => write!(f, "mode {index}: shape at {shape_hz} Hz, model at {model_hz} Hz"),
            PictureError::MissingBody(name) => write!(f, "no {name} in the assembly"),
            PictureError::NoDrawing(model) => write!(f, "no drawing for model {model}"),
            PictureError::NoIcon(model) => write!(f, "no icon for model {model}"),
            PictureError::Icon { model, message } => write!(f, "icon of {model}: {message}"),
            PictureError::NoPixmap => f.write_str("icon: no pixmap"),
            PictureError::Io { path, message } => write!(f, "{}: {message}", path.display()),
        }
    }
}

impl std::error::Error for PictureError {}

impl From<PhysicsError> for PictureError {
    fn from(error: PhysicsError) -> Self {
        PictureError::Model(error)
    }
}

impl From<SagittalSpineError> for PictureError {
    fn from(error: SagittalSpineError) -> Self {
        PictureError::Spine(error)
    }
}

impl From<MechanicsError> for PictureError {
    fn from(error: MechanicsError) -> Self {
        PictureError::Mechanics(error)
    }
}

impl From<ModalError> for PictureError {
    fn from(error: ModalError) -> Self {
        PictureError::Modes(error)
    }
}
