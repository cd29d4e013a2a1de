//! What can stop a calibration or a synthetic dataset, each naming what and where.

use std::fmt;
use std::path::PathBuf;

/// The error of the calibration library's entry points ([`super::calibrate`],
/// [`super::data::load`], [`super::synth::write_dataset`], [`super::welch::h1`]). Its text is the message the
/// command line prints.
#[derive(Debug)]
pub enum CalibrationError {
    /// Too few samples for one Welch segment.
    TooFewSamples { samples: usize, segment: usize },
    /// A record cannot be used: its source file (or name) and why.
    Record { source: String, problem: String },
    /// A CSV table cannot be read (the reader's error, naming file, line and column).
    Table(crate::tabular::TabularError),
    /// A cell or header field of a CSV table is wrong: file, line, column (1-based), the
    /// column's name where it is known, and why.
    Cell { source: String, line: usize, column: usize, name: Option<String>, problem: String },
    /// `dataset.json` is not valid JSON for a dataset (serde's message, line, column).
    Json { path: PathBuf, line: usize, column: usize, message: String },
    /// The dataset's subject names no posture of the model.
    UnknownPosture(String),
    /// The dataset's subject is outside the model's range (the model's message).
    Subject(String),
    /// The model could not be built or evaluated where it had to be (what was being done).
    Model(String),
    /// The values given for the injected effects do not match their parameters.
    EffectValues { expected: usize, given: usize },
    /// A file or folder could not be written.
    Io { path: PathBuf, message: String },
}

impl fmt::Display for CalibrationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooFewSamples { samples, segment } => write!(f, "{samples} samples are too few for segments of {segment}"),
            Self::Record { source, problem } => write!(f, "{source}: {problem}"),
            Self::Table(e) => e.fmt(f),
            Self::Cell { source, line, column, name: Some(name), problem } => write!(f, "{source}: line {line}, column {column} ('{name}'): {problem}"),
            Self::Cell { source, line, column, name: None, problem } => write!(f, "{source}: line {line}, column {column}: {problem}"),
            Self::Json { path, line, column, message } => write!(f, "{}: line {line}, column {column}: {message}", path.display()),
            Self::UnknownPosture(p) => write!(f, "unknown posture '{p}' (standard, bent-forward, relaxed)"),
            Self::Subject(m) => write!(f, "subject: {m}"),
            Self::Model(m) => f.write_str(m),
            Self::EffectValues { expected, given } => write!(f, "the injected effects take {expected} values, {given} given"),
            Self::Io { path, message } => write!(f, "{}: {message}", path.display()),
        }
    }
}

impl std::error::Error for CalibrationError {}

impl CalibrationError {
    /// A record's problem, prefixed by its source.
    pub fn record(source: impl Into<String>, problem: impl Into<String>) -> Self {
        Self::Record { source: source.into(), problem: problem.into() }
    }

    /// A header field's problem: file, line and column, no column name.
    pub fn header(source: &str, line: usize, column: usize, problem: impl Into<String>) -> Self {
        Self::Cell { source: source.to_string(), line, column, name: None, problem: problem.into() }
    }

    /// An I/O error on `path`.
    pub fn io(path: &std::path::Path, error: impl fmt::Display) -> Self {
        Self::Io { path: path.to_path_buf(), message: error.to_string() }
    }
}
