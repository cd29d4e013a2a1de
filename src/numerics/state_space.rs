//! Continuous-time state-space model  ẋ = A x + B u,  y = y₀ + C x + D u.

use nalgebra::{DMatrix, DVector};

/// A named signal of a state-space model (SI unit string as in the modelDescription).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Signal {
    pub name: String,
    pub unit: String,
    pub description: String,
}

/// ẋ = A x + B u,  y = y₀ + C x + D u; `output_offset` y₀ carries the static (preload) part.
#[derive(Debug, Clone)]
pub struct StateSpace {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    pub output_offset: DVector<f64>,
    pub states: Vec<Signal>,
    pub inputs: Vec<Signal>,
    pub outputs: Vec<Signal>,
}
