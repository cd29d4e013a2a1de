//! Frequency response functions of a state-space model.
//!
//! An FRF here is a named complex ratio, sampled on a frequency grid, of the sum of one or
//! more outputs to one input, optionally multiplied by jω. That covers what vibration
//! standards ask of a seated-body model:
//! - apparent mass M(jω) = F/a: support force over the acceleration driving it [kg]; the
//!   force is the sum of all supports that move with the input (seat + feet on the rig);
//! - driving-point mechanical impedance Z(jω) = F/v = M(jω)·jω [N·s/m] (v = a/jω);
//! - transmissibility, e.g. seat-to-head a_head/a_seat [1];
//! - force transfer, e.g. seat acceleration to L5/S1 compression [N/(m/s²)].
//!
//! The output offset (static preload) does not enter: FRFs describe the dynamic part.

use crate::numerics::state_space::{StateSpace, StateSpaceError};
use nalgebra::Complex;
use std::f64::consts::PI;

/// Why an FRF could not be computed.
#[derive(Debug, Clone, PartialEq)]
pub enum FrfError {
    InvalidGrid(String),
    Model(StateSpaceError),
}

impl std::fmt::Display for FrfError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FrfError::InvalidGrid(message) => write!(f, "frequency grid: {message}"),
            FrfError::Model(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for FrfError {}

impl From<StateSpaceError> for FrfError {
    fn from(e: StateSpaceError) -> Self {
        FrfError::Model(e)
    }
}

fn check_range(f_min_hz: f64, f_max_hz: f64, points: usize, positive: bool) -> Result<(), FrfError> {
    if !f_min_hz.is_finite() || !f_max_hz.is_finite() || f_min_hz < 0.0 || (positive && f_min_hz <= 0.0) {
        return Err(FrfError::InvalidGrid(format!(
            "bounds {f_min_hz} … {f_max_hz} Hz must be finite and {}",
            if positive { "positive" } else { "non-negative" }
        )));
    }
    if f_max_hz <= f_min_hz {
        return Err(FrfError::InvalidGrid(format!("upper bound {f_max_hz} Hz must exceed lower bound {f_min_hz} Hz")));
    }
    if points < 2 {
        return Err(FrfError::InvalidGrid(format!("{points} points, need at least 2")));
    }
    Ok(())
}

/// `points` frequencies spaced evenly on a log scale from `f_min_hz` to `f_max_hz` (both
/// included).
pub fn log_grid(f_min_hz: f64, f_max_hz: f64, points: usize) -> Result<Vec<f64>, FrfError> {
    check_range(f_min_hz, f_max_hz, points, true)?;
    let (l0, l1) = (f_min_hz.ln(), f_max_hz.ln());
    let last = (points - 1) as f64;
    let mut grid: Vec<f64> = (0..points).map(|i| (l0 + (l1 - l0) * i as f64 / last).exp()).collect();
    grid[0] = f_min_hz;
    grid[points - 1] = f_max_hz;
    Ok(grid)
}

/// `points` frequencies spaced evenly from `f_min_hz` to `f_max_hz` (both included).
pub fn linear_grid(f_min_hz: f64, f_max_hz: f64, points: usize) -> Result<Vec<f64>, FrfError> {
    check_range(f_min_hz, f_max_hz, points, false)?;
    let last = (points - 1) as f64;
    Ok((0..points).map(|i| f_min_hz + (f_max_hz - f_min_hz) * i as f64 / last).collect())
}

/// What an FRF is: Σ outputs / input, times jω if `times_j_omega`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrfSpec {
    /// Identifier, e.g. `apparent_mass` (used as CSV column prefix and JSON key).
    pub name: String,
    /// Unit of the ratio, e.g. `kg`.
    pub unit: String,
    pub description: String,
    /// Outputs whose sum is the numerator.
    pub outputs: Vec<String>,
    pub input: String,
    /// Multiply by jω (acceleration → velocity denominator: apparent mass → impedance).
    pub times_j_omega: bool,
}

impl FrfSpec {
    pub fn new(name: &str, unit: &str, description: &str, outputs: &[&str], input: &str) -> Self {
        FrfSpec {
            name: name.to_string(),
            unit: unit.to_string(),
            description: description.to_string(),
            outputs: outputs.iter().map(|s| s.to_string()).collect(),
            input: input.to_string(),
            times_j_omega: false,
        }
    }

    pub fn times_j_omega(mut self) -> Self {
        self.times_j_omega = true;
        self
    }
}

/// The standard FRFs of a seated-body model with inputs `seat_az` and outputs `seat_Fz`,
/// `feet_Fz`, `head_az`, `head_ax`, `L5S1_Fc`. With `feet_on_seat` the footrest moves with
/// the seat, so the apparent mass counts both support forces (→ total body mass at low
/// frequency); otherwise only the seat force (the feet rest on a still floor).
pub fn seated_body_frf_specs(feet_on_seat: bool) -> Vec<FrfSpec> {
    let forces: &[&str] = if feet_on_seat { &["seat_Fz", "feet_Fz"] } else { &["seat_Fz"] };
    let support = if feet_on_seat { "seat and feet" } else { "seat" };
    vec![
        FrfSpec::new("apparent_mass", "kg", &format!("vertical apparent mass, {support} force / seat_az"), forces, "seat_az"),
        FrfSpec::new(
            "impedance",
            "N.s/m",
            &format!("vertical driving-point mechanical impedance, {support} force / seat vertical velocity"),
            forces,
            "seat_az",
        )
        .times_j_omega(),
        FrfSpec::new("head_z_transmissibility", "1", "seat-to-head transmissibility, head_az / seat_az", &["head_az"], "seat_az"),
        FrfSpec::new("head_x_transmissibility", "1", "seat-to-head transmissibility, head_ax / seat_az", &["head_ax"], "seat_az"),
        FrfSpec::new("L5S1_Fc_transfer", "N/(m/s2)", "L5/S1 compression force / seat_az", &["L5S1_Fc"], "seat_az"),
    ]
}

/// Frequency of and modulus at the maximum of |H|.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Peak {
    pub frequency_hz: f64,
    pub modulus: f64,
}

/// A sampled FRF.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    pub spec: FrfSpec,
    pub frequencies_hz: Vec<f64>,
    pub values: Vec<Complex<f64>>,
}

impl FrequencyResponse {
    pub fn modulus(&self) -> Vec<f64> {
        self.values.iter().map(|h| h.norm()).collect()
    }

    /// Phase in degrees, unwrapped along the grid (jumps over ±180° removed), starting in
    /// (−180°, 180°].
    pub fn phase_deg(&self) -> Vec<f64> {
        unwrap_phase_deg(&self.values.iter().map(|h| h.im.atan2(h.re).to_degrees()).collect::<Vec<_>>())
    }

    /// Largest |H| on the grid, refined by a parabola through it and its neighbours (in
    /// ln f, so log and linear grids both work). A maximum at either end is not refined.
    pub fn peak(&self) -> Option<Peak> {
        peak_of_samples(&self.frequencies_hz, &self.modulus())
    }
}

/// Remove jumps of more than 180° between neighbours.
pub fn unwrap_phase_deg(wrapped_deg: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(wrapped_deg.len());
    let mut offset = 0.0_f64;
    for (i, &p) in wrapped_deg.iter().enumerate() {
        if i > 0 {
            let step: f64 = p + offset - out[i - 1];
            offset -= 360.0 * (step / 360.0).round();
        }
        out.push(p + offset);
    }
    out
}

/// Maximum of sampled `modulus` over `frequencies_hz`, refined by parabolic interpolation
/// in ln f.
pub fn peak_of_samples(frequencies_hz: &[f64], modulus: &[f64]) -> Option<Peak> {
    let n = frequencies_hz.len().min(modulus.len());
    let i = (0..n).filter(|&i| modulus[i].is_finite()).max_by(|&a, &b| modulus[a].total_cmp(&modulus[b]))?;
    if i == 0 || i + 1 == n || frequencies_hz[i - 1] <= 0.0 {
        return Some(Peak { frequency_hz: frequencies_hz[i], modulus: modulus[i] });
    }
    let x = [frequencies_hz[i - 1].ln(), frequencies_hz[i].ln(), frequencies_hz[i + 1].ln()];
    let y = [modulus[i - 1], modulus[i], modulus[i + 1]];
    // Parabola through three points (any spacing): divided differences.
    let d01 = (y[1] - y[0]) / (x[1] - x[0]);
    let d12 = (y[2] - y[1]) / (x[2] - x[1]);
    let curvature = (d12 - d01) / (x[2] - x[0]);
    if curvature.is_nan() || curvature >= 0.0 {
        return Some(Peak { frequency_hz: frequencies_hz[i], modulus: modulus[i] });
    }
    // Newton form y = y0 + d01 (x − x0) + curvature (x − x0)(x − x1), so
    // y'(x) = d01 + curvature·(2x − x0 − x1) = 0 at the vertex.
    let x_peak = ((x[0] + x[1]) - d01 / curvature) / 2.0;
    let x_peak = x_peak.clamp(x[0], x[2]);
    let y_peak = y[0] + d01 * (x_peak - x[0]) + curvature * (x_peak - x[0]) * (x_peak - x[1]);
    Some(Peak { frequency_hz: x_peak.exp(), modulus: y_peak.max(modulus[i]) })
}

/// The complex FRF value of `spec` from a full frequency response matrix H (outputs ×
/// inputs) at `frequency_hz`.
fn value_of(spec_indices: &(Vec<usize>, usize, bool), h: &nalgebra::DMatrix<Complex<f64>>, frequency_hz: f64) -> Complex<f64> {
    let (outputs, input, times_j_omega) = spec_indices;
    let sum: Complex<f64> = outputs.iter().map(|&o| h[(o, *input)]).sum();
    if *times_j_omega {
        sum * Complex::new(0.0, 2.0 * PI * frequency_hz)
    } else {
        sum
    }
}

fn resolve(model: &StateSpace, spec: &FrfSpec) -> Result<(Vec<usize>, usize, bool), FrfError> {
    let outputs = spec.outputs.iter().map(|o| model.output_index(o)).collect::<Result<Vec<_>, _>>()?;
    let input = model.input_index(&spec.input)?;
    Ok((outputs, input, spec.times_j_omega))
}

/// Evaluate several FRFs on one grid with one factorisation per frequency.
pub fn frequency_responses(model: &StateSpace, specs: &[FrfSpec], frequencies_hz: &[f64]) -> Result<Vec<FrequencyResponse>, FrfError> {
    if let Some(f) = frequencies_hz.iter().find(|f| !f.is_finite() || **f < 0.0) {
        return Err(FrfError::InvalidGrid(format!("frequency {f} Hz must be finite and non-negative")));
    }
    let indices = specs.iter().map(|s| resolve(model, s)).collect::<Result<Vec<_>, _>>()?;
    let mut responses: Vec<FrequencyResponse> = specs
        .iter()
        .map(|s| FrequencyResponse { spec: s.clone(), frequencies_hz: frequencies_hz.to_vec(), values: Vec::with_capacity(frequencies_hz.len()) })
        .collect();
    for &f in frequencies_hz {
        let h = model.frequency_response(f)?;
        for (response, index) in responses.iter_mut().zip(&indices) {
            response.values.push(value_of(index, &h, f));
        }
    }
    Ok(responses)
}

/// Evaluate one FRF.
pub fn frequency_response(model: &StateSpace, spec: &FrfSpec, frequencies_hz: &[f64]) -> Result<FrequencyResponse, FrfError> {
    Ok(frequency_responses(model, std::slice::from_ref(spec), frequencies_hz)?.remove(0))
}

/// Peak of |H| of `spec` within `f_min_hz … f_max_hz`: located on a log grid of
/// `coarse_points`, then re-sampled finely (101 points) between the neighbours of the
/// coarse maximum and refined by a parabola.
pub fn find_peak(model: &StateSpace, spec: &FrfSpec, f_min_hz: f64, f_max_hz: f64, coarse_points: usize) -> Result<Peak, FrfError> {
    let coarse = log_grid(f_min_hz, f_max_hz, coarse_points)?;
    let response = frequency_response(model, spec, &coarse)?;
    let modulus = response.modulus();
    let i = (0..modulus.len()).max_by(|&a, &b| modulus[a].total_cmp(&modulus[b])).unwrap_or(0);
    let lo = coarse[i.saturating_sub(1)];
    let hi = coarse[(i + 1).min(coarse.len() - 1)];
    let fine = log_grid(lo, hi, 101)?;
    let fine_response = frequency_response(model, spec, &fine)?;
    fine_response.peak().ok_or_else(|| FrfError::InvalidGrid("no finite value near the peak".to_string()))
}
