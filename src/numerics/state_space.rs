//! Continuous-time state-space model  ẋ = A x + B u,  y = y₀ + C x + D u.

use nalgebra::{Complex, DMatrix, DVector};

/// A named signal of a state-space model (SI unit string as in the modelDescription).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Signal {
    pub name: String,
    pub unit: String,
    pub description: String,
}

impl Signal {
    pub fn new(name: impl Into<String>, unit: impl Into<String>, description: impl Into<String>) -> Self {
        Signal { name: name.into(), unit: unit.into(), description: description.into() }
    }
}

/// ẋ = A x + B u,  y = y₀ + C x + D u; `output_offset` y₀ carries the static (preload) part.
/// The default is the empty model (no states, inputs or outputs).
#[derive(Debug, Clone, Default)]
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

/// Why a state-space operation failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StateSpaceError {
    /// Matrix sizes or signal lists do not fit together.
    Dimensions(String),
    /// No input or output of this name.
    UnknownSignal { kind: &'static str, name: String, known: Vec<String> },
    /// jωI − A is singular: the frequency is (numerically) a pole of the model.
    SingularAtFrequency { frequency_hz: f64 },
}

impl std::fmt::Display for StateSpaceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StateSpaceError::Dimensions(message) => write!(f, "state-space dimensions: {message}"),
            StateSpaceError::UnknownSignal { kind, name, known } => {
                write!(f, "unknown {kind} '{name}' (known: {})", known.join(", "))
            }
            StateSpaceError::SingularAtFrequency { frequency_hz } => {
                write!(f, "jωI − A is singular at {frequency_hz} Hz (a pole of the model)")
            }
        }
    }
}

impl std::error::Error for StateSpaceError {}

/// Whether every entry is finite: v − v is 0 for a finite v and NaN otherwise, summed in
/// four lanes without an early exit (one pass that vectorises). Inlined: the modal step
/// checks its new state with it.
#[inline]
pub fn all_finite(values: &[f64]) -> bool {
    let mut lanes = [0.0f64; 4];
    let chunks = values.chunks_exact(4);
    let tail: f64 = chunks.remainder().iter().map(|&v| v - v).sum();
    for chunk in chunks {
        for (lane, &v) in lanes.iter_mut().zip(chunk) {
            *lane += v - v;
        }
    }
    (lanes[0] + lanes[1] + lanes[2] + lanes[3] + tail) == 0.0
}

impl StateSpace {
    /// A model with unnamed signals (`x1…`, `u1…`, `y1…`, unit "1") and zero output offset.
    pub fn unnamed(a: DMatrix<f64>, b: DMatrix<f64>, c: DMatrix<f64>, d: DMatrix<f64>) -> Self {
        let named = |prefix: &str, n: usize| (1..=n).map(|i| Signal::new(format!("{prefix}{i}"), "1", "")).collect::<Vec<_>>();
        StateSpace {
            states: named("x", a.nrows()),
            inputs: named("u", b.ncols()),
            outputs: named("y", c.nrows()),
            output_offset: DVector::zeros(c.nrows()),
            a,
            b,
            c,
            d,
        }
    }

    pub fn state_count(&self) -> usize {
        self.a.nrows()
    }

    pub fn input_count(&self) -> usize {
        self.b.ncols()
    }

    pub fn output_count(&self) -> usize {
        self.c.nrows()
    }

    /// Check that A, B, C, D, y₀ and the signal lists agree in size and are finite.
    pub fn validate(&self) -> Result<(), StateSpaceError> {
        let (n, m, p) = (self.a.nrows(), self.b.ncols(), self.c.nrows());
        let mut problems = Vec::new();
        if !self.a.is_square() {
            problems.push(format!("A is {}×{}", self.a.nrows(), self.a.ncols()));
        }
        if self.b.nrows() != n {
            problems.push(format!("B has {} rows, A has {n}", self.b.nrows()));
        }
        if self.c.ncols() != n {
            problems.push(format!("C has {} columns, A has {n} rows", self.c.ncols()));
        }
        if self.d.shape() != (p, m) {
            problems.push(format!("D is {}×{}, expected {p}×{m}", self.d.nrows(), self.d.ncols()));
        }
        if self.output_offset.len() != p {
            problems.push(format!("output offset has {} entries, expected {p}", self.output_offset.len()));
        }
        if self.states.len() != n || self.inputs.len() != m || self.outputs.len() != p {
            problems.push(format!(
                "{} state, {} input, {} output names for {n} states, {m} inputs, {p} outputs",
                self.states.len(),
                self.inputs.len(),
                self.outputs.len()
            ));
        }
        let finite = [&self.a, &self.b, &self.c, &self.d].iter().all(|x| all_finite(x.as_slice())) && all_finite(self.output_offset.as_slice());
        if !finite {
            problems.push("a matrix contains NaN or Inf".to_string());
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(StateSpaceError::Dimensions(problems.join("; ")))
        }
    }

    /// Index of the input called `name`.
    pub fn input_index(&self, name: &str) -> Result<usize, StateSpaceError> {
        find_signal(&self.inputs, "input", name)
    }

    /// Index of the output called `name`.
    pub fn output_index(&self, name: &str) -> Result<usize, StateSpaceError> {
        find_signal(&self.outputs, "output", name)
    }

    /// y = y₀ + C x + D u.
    pub fn output(&self, x: &DVector<f64>, u: &DVector<f64>) -> DVector<f64> {
        let mut y = DVector::zeros(self.output_count());
        self.output_into(x, u, &mut y);
        y
    }

    /// y = y₀ + C x + D u into a caller-owned buffer (no allocation).
    pub fn output_into(&self, x: &DVector<f64>, u: &DVector<f64>, y: &mut DVector<f64>) {
        y.copy_from(&self.output_offset);
        y.gemv(1.0, &self.c, x, 1.0);
        y.gemv(1.0, &self.d, u, 1.0);
    }

    /// Frequency response H(jω) = C (jωI − A)⁻¹ B + D at `frequency_hz` (outputs × inputs),
    /// from one LU factorisation of jωI − A.
    pub fn frequency_response(&self, frequency_hz: f64) -> Result<DMatrix<Complex<f64>>, StateSpaceError> {
        let omega = 2.0 * std::f64::consts::PI * frequency_hz;
        let n = self.state_count();
        let mut resolvent = DMatrix::from_fn(n, n, |i, j| Complex::new(-self.a[(i, j)], 0.0));
        for i in 0..n {
            resolvent[(i, i)].im += omega;
        }
        let b = self.b.map(|v| Complex::new(v, 0.0));
        let lu = resolvent.lu();
        let x = lu.solve(&b).ok_or(StateSpaceError::SingularAtFrequency { frequency_hz })?;
        if x.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
            return Err(StateSpaceError::SingularAtFrequency { frequency_hz });
        }
        let c = self.c.map(|v| Complex::new(v, 0.0));
        let mut h = c * x;
        for (hij, dij) in h.iter_mut().zip(self.d.iter()) {
            hij.re += dij;
        }
        Ok(h)
    }

    /// Static gain H(0) = D − C A⁻¹ B (the response to constant inputs after transients).
    pub fn static_gain(&self) -> Result<DMatrix<f64>, StateSpaceError> {
        let x = self.a.clone().lu().solve(&self.b).ok_or(StateSpaceError::SingularAtFrequency { frequency_hz: 0.0 })?;
        Ok(&self.d - &self.c * x)
    }
}

fn find_signal(signals: &[Signal], kind: &'static str, name: &str) -> Result<usize, StateSpaceError> {
    signals.iter().position(|s| s.name == name).ok_or_else(|| StateSpaceError::UnknownSignal {
        kind,
        name: name.to_string(),
        known: signals.iter().map(|s| s.name.clone()).collect(),
    })
}
