//! ISO 2631-1:1997 frequency weightings (Annex A; ISO 8041 form) as analogue transfer
//! functions and as time-domain filters (cascaded biquads by the bilinear transform).
//!
//! H(s) = H_h(s)·H_l(s)·H_t(s)·H_s(s) with
//! - band limiting, high pass  H_h = s² / (s² + ω₁ s/Q₁ + ω₁²), Q₁ = 1/√2;
//! - band limiting, low pass   H_l = ω₂² / (s² + ω₂ s/Q₂ + ω₂²), Q₂ = 1/√2;
//! - acceleration–velocity transition  H_t = (1 + s/ω₃) / (1 + s/(Q₄ω₄) + s²/ω₄²);
//! - upward step  H_s = (s² + ω₅ s/Q₅ + ω₅²) / (s² + ω₆ s/Q₆ + ω₆²) (gain ω₅²/ω₆² below, 1 above);
//! - overall gain K: 1, except Wb with K = 1.024 (ISO 8041-1 Table 3; its NOTE 1 names only the
//!   rounding of Q₁ as differing from ISO 2631-4 Table A.1).
//!
//! ωᵢ = 2π fᵢ. Parameters of ISO 2631-1:1997 Table A.2 (Wk, Wd, Wf, Wc, We, Wj) and
//! ISO 2631-4:2001 (Wb). A missing f₃ means H_t has no numerator term; a missing f₄ (Wj)
//! means no H_t; missing f₅, f₆ no H_s.
//!
//! Digital form: each section is mapped by the bilinear transform with its pole frequency
//! pre-warped (so each corner sits at the right frequency). A low-pass corner at or above
//! 0.45·fs cannot be represented and is left out (the signal holds nothing above the
//! Nyquist frequency anyway); [`WeightingFilter::omitted_low_pass`] says so.

type Complex64 = nalgebra::Complex<f64>;
use std::f64::consts::{FRAC_1_SQRT_2, PI};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Vertical (z) seated, health/comfort.
    Wk,
    /// Horizontal (x, y), health/comfort.
    Wd,
    /// Motion sickness (z).
    Wf,
    /// Seat back, x.
    Wc,
    /// Rotational.
    We,
    /// Vertical, head of a recumbent person.
    Wj,
    /// Vertical, railway passengers (ISO 2631-4).
    Wb,
}

/// Filter parameters [Hz] and quality factors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParameters {
    pub f1: f64,
    pub f2: f64,
    pub f3: Option<f64>,
    pub f4: Option<f64>,
    pub q4: f64,
    pub step: Option<(f64, f64, f64, f64)>,
    /// Overall gain K (ISO 8041-1 Table 3): 1.024 for Wb, 1 otherwise.
    pub gain: f64,
}

impl Weighting {
    pub const ALL: [Weighting; 7] = [Weighting::Wk, Weighting::Wd, Weighting::Wf, Weighting::Wc, Weighting::We, Weighting::Wj, Weighting::Wb];

    pub fn name(self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wf => "Wf",
            Weighting::Wc => "Wc",
            Weighting::We => "We",
            Weighting::Wj => "Wj",
            Weighting::Wb => "Wb",
        }
    }

    /// The weighting of a name as the standard writes it ("Wk", …; case-insensitive).
    pub fn from_name(name: &str) -> Option<Weighting> {
        Weighting::ALL.into_iter().find(|w| w.name().eq_ignore_ascii_case(name.trim()))
    }

    pub fn parameters(self) -> WeightingParameters {
        let p = |f1, f2, f3, f4, q4, step| WeightingParameters { f1, f2, f3, f4, q4, step, gain: 1.0 };
        match self {
            Weighting::Wk => p(0.4, 100.0, Some(12.5), Some(12.5), 0.63, Some((2.37, 0.91, 3.35, 0.91))),
            Weighting::Wd => p(0.4, 100.0, Some(2.0), Some(2.0), 0.63, None),
            Weighting::Wf => p(0.08, 0.63, None, Some(0.25), 0.86, Some((0.0625, 0.80, 0.1, 0.80))),
            Weighting::Wc => p(0.4, 100.0, Some(8.0), Some(8.0), 0.63, None),
            Weighting::We => p(0.4, 100.0, Some(1.0), Some(1.0), 0.63, None),
            Weighting::Wj => p(0.4, 100.0, None, None, 0.63, Some((3.75, 0.91, 5.32, 0.91))),
            Weighting::Wb => WeightingParameters { gain: 1.024, ..p(0.4, 100.0, Some(16.0), Some(16.0), 0.55, Some((2.5, 0.9, 4.0, 0.95))) },
        }
    }

    /// Analogue second-order sections (numerator b₂,b₁,b₀; denominator a₂,a₁,a₀ in s;
    /// pole frequency for pre-warping [rad/s]; is it the low-pass band limit).
    fn sections(self) -> Vec<AnalogueSection> {
        let w = |f: f64| 2.0 * PI * f;
        let p = self.parameters();
        let (w1, w2) = (w(p.f1), w(p.f2));
        let q = FRAC_1_SQRT_2;
        let mut s = vec![
            AnalogueSection { b: [1.0, 0.0, 0.0], a: [1.0, w1 / q, w1 * w1], warp: w1, low_pass: false },
            AnalogueSection { b: [0.0, 0.0, w2 * w2], a: [1.0, w2 / q, w2 * w2], warp: w2, low_pass: true },
        ];
        if let Some(f4) = p.f4 {
            let w4 = w(f4);
            let b1 = p.f3.map_or(0.0, |f3| 1.0 / w(f3));
            s.push(AnalogueSection { b: [0.0, b1, 1.0], a: [1.0 / (w4 * w4), 1.0 / (p.q4 * w4), 1.0], warp: w4, low_pass: false });
        }
        if p.gain != 1.0 {
            // the gain K rides on the first section (the high-pass band limit)
            s[0].b = s[0].b.map(|b| b * p.gain);
        }
        if let Some((f5, q5, f6, q6)) = p.step {
            let (w5, w6) = (w(f5), w(f6));
            s.push(AnalogueSection {
                b: [1.0, w5 / q5, w5 * w5],
                a: [1.0, w6 / q6, w6 * w6],
                warp: w6,
                low_pass: false,
            });
        }
        s
    }

    /// The analogue frequency response H(j2πf).
    pub fn response(self, frequency_hz: f64) -> Complex64 {
        let s = Complex64::new(0.0, 2.0 * PI * frequency_hz);
        self.sections().iter().map(|x| x.eval(s)).product()
    }

    /// The time-domain filter at sample rate `fs` [Hz].
    pub fn filter(self, fs: f64) -> WeightingFilter {
        let mut biquads = Vec::new();
        let mut omitted_low_pass = false;
        for section in self.sections() {
            if section.low_pass && section.warp >= 0.45 * 2.0 * PI * fs {
                omitted_low_pass = true;
                continue;
            }
            biquads.push(Biquad::bilinear(&section, fs));
        }
        WeightingFilter { biquads, omitted_low_pass }
    }
}

/// b(s)/a(s), coefficients highest power first.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AnalogueSection {
    pub b: [f64; 3],
    pub a: [f64; 3],
    pub warp: f64,
    pub low_pass: bool,
}

impl AnalogueSection {
    pub fn eval(&self, s: Complex64) -> Complex64 {
        (self.b[0] * s * s + self.b[1] * s + self.b[2]) / (self.a[0] * s * s + self.a[1] * s + self.a[2])
    }
}

/// y = (b₀ + b₁z⁻¹ + b₂z⁻²)/(1 + a₁z⁻¹ + a₂z⁻²) x, transposed direct form II.
#[derive(Debug, Clone, Copy)]
pub struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    z: [f64; 2],
}

impl Biquad {
    pub(crate) fn bilinear(section: &AnalogueSection, fs: f64) -> Biquad {
        let t = 1.0 / fs;
        let k = section.warp / (section.warp * t / 2.0).tan();
        let k2 = k * k;
        let map = |c: &[f64; 3]| [c[0] * k2 + c[1] * k + c[2], 2.0 * (c[2] - c[0] * k2), c[0] * k2 - c[1] * k + c[2]];
        let nb = map(&section.b);
        let na = map(&section.a);
        Biquad { b: [nb[0] / na[0], nb[1] / na[0], nb[2] / na[0]], a: [na[1] / na[0], na[2] / na[0]], z: [0.0; 2] }
    }

    pub fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.z[0];
        self.z[0] = self.b[1] * x - self.a[0] * y + self.z[1];
        self.z[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// Response at frequency f for sample rate fs.
    pub fn response(&self, f: f64, fs: f64) -> Complex64 {
        let z1 = Complex64::from_polar(1.0, -2.0 * PI * f / fs);
        (self.b[0] + self.b[1] * z1 + self.b[2] * z1 * z1) / (1.0 + self.a[0] * z1 + self.a[1] * z1 * z1)
    }
}

/// A cascade of biquads.
#[derive(Debug, Clone)]
pub struct WeightingFilter {
    pub biquads: Vec<Biquad>,
    pub omitted_low_pass: bool,
}

impl WeightingFilter {
    pub fn process(&mut self, x: f64) -> f64 {
        self.biquads.iter_mut().fold(x, |v, b| b.process(v))
    }

    /// Filters a whole signal (from rest).
    pub fn apply(&mut self, signal: &[f64]) -> Vec<f64> {
        signal.iter().map(|&x| self.process(x)).collect()
    }

    pub fn response(&self, f: f64, fs: f64) -> Complex64 {
        self.biquads.iter().map(|b| b.response(f, fs)).product()
    }
}

/// Weighted signal of `signal` sampled at `fs`.
pub fn weight(weighting: Weighting, signal: &[f64], fs: f64) -> Vec<f64> {
    weighting.filter(fs).apply(signal)
}
