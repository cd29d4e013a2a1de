//! Welch-averaged H1 estimator: Hann window, 50 % overlap, Ĥ = S_xy / S_xx with coherence
//! γ² = |S_xy|² / (S_xx S_yy). The static preload of force channels is removed by
//! subtracting each segment's mean (which also removes any offset of the accelerometers).

use nalgebra::Complex;
use rustfft::FftPlanner;

/// Per-bin spectral estimate between one input x and one output y.
#[derive(Debug, Clone)]
pub struct H1Estimate {
    pub frequencies_hz: Vec<f64>,
    pub h: Vec<Complex<f64>>,
    pub coherence: Vec<f64>,
    /// Number of averaged segments.
    pub segments: usize,
}

/// Welch H1 of y over x, segment length `nperseg` (power of two not required).
pub fn h1(x: &[f64], y: &[f64], sample_rate_hz: f64, nperseg: usize) -> Result<H1Estimate, super::CalibrationError> {
    let n = x.len().min(y.len());
    if nperseg < 16 || n < nperseg {
        return Err(super::CalibrationError::TooFewSamples { samples: n, segment: nperseg });
    }
    let step = nperseg / 2;
    let window: Vec<f64> = (0..nperseg).map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / nperseg as f64).cos()).collect();
    let mut planner = FftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(nperseg);
    let bins = nperseg / 2 + 1;
    let mut sxx = vec![0.0; bins];
    let mut syy = vec![0.0; bins];
    let mut sxy = vec![Complex::new(0.0, 0.0); bins];
    let mut segments = 0;
    let mut start = 0;
    let mut bx = vec![Complex::new(0.0, 0.0); nperseg];
    let mut by = vec![Complex::new(0.0, 0.0); nperseg];
    while start + nperseg <= n {
        let mx = x[start..start + nperseg].iter().sum::<f64>() / nperseg as f64;
        let my = y[start..start + nperseg].iter().sum::<f64>() / nperseg as f64;
        for i in 0..nperseg {
            bx[i] = Complex::new((x[start + i] - mx) * window[i], 0.0);
            by[i] = Complex::new((y[start + i] - my) * window[i], 0.0);
        }
        fft.process(&mut bx);
        fft.process(&mut by);
        for k in 0..bins {
            sxx[k] += bx[k].norm_sqr();
            syy[k] += by[k].norm_sqr();
            sxy[k] += bx[k].conj() * by[k];
        }
        segments += 1;
        start += step;
    }
    let df = sample_rate_hz / nperseg as f64;
    let mut h = Vec::with_capacity(bins);
    let mut coherence = Vec::with_capacity(bins);
    for k in 0..bins {
        if sxx[k] > 0.0 && syy[k] > 0.0 {
            h.push(sxy[k] / sxx[k]);
            coherence.push((sxy[k].norm_sqr() / (sxx[k] * syy[k])).min(1.0));
        } else {
            h.push(Complex::new(0.0, 0.0));
            coherence.push(0.0);
        }
    }
    Ok(H1Estimate { frequencies_hz: (0..bins).map(|k| k as f64 * df).collect(), h, coherence, segments })
}

/// Normalised random error variance of |Ĥ1| for one bin (Bendat & Piersol):
/// ε² = (1 − γ²) / (2 n_d γ²), as a fraction of |H|².
pub fn relative_variance(coherence: f64, segments: usize) -> f64 {
    let g = coherence.clamp(1e-6, 1.0);
    (1.0 - g) / (2.0 * segments.max(1) as f64 * g)
}
