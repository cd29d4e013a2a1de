//! ISO 8608 random road profile, reproducible from a seed, plus an optional single bump.
//!
//! The displacement PSD of ISO 8608 is Gd(n) = Gd(n0)·(n/n0)^−2 with n0 = 0.1 cycles/m and
//! Gd(n0) = 16·10⁻⁶ · 4^(class−1) m³ for the classes A (1) … E (5) (geometric means of the
//! class ranges). The profile is a sum of cosines
//!
//!   z(x) = w(x) · Σᵢ √(2·Gd(nᵢ)·Δnᵢ) · cos(2π nᵢ x + φᵢ),
//!
//! over [`COMPONENTS`] spatial frequencies spaced logarithmically from [`N_MIN`] to [`N_MAX`]
//! (the band of ISO 8608), each placed at a random point of its band; the phases φᵢ are
//! uniform random. Its variance is Σ Gd(nᵢ)Δnᵢ, the integral of the PSD over the band.
//! w(x) fades the roughness in over the first [`FADE_IN_M`] metres (half cosine), so the
//! vehicle starts from its static equilibrium on a level road.
//!
//! The random numbers come from SplitMix64 seeded with the paper: the same seed gives the
//! same road on every platform.

use std::f64::consts::PI;

/// Reference spatial frequency of ISO 8608 [cycles/m].
pub const N0: f64 = 0.1;
/// Band of the generated profile [cycles/m] (ISO 8608: 0.011 … 2.83).
pub const N_MIN: f64 = 0.011;
pub const N_MAX: f64 = 2.83;
/// Number of cosines.
pub const COMPONENTS: usize = 200;
/// Length over which the roughness fades in [m].
pub const FADE_IN_M: f64 = 5.0;

/// Gd(n0) of an ISO 8608 class [m³]: 0 smooth, 1 A … 5 E.
pub fn gd_n0(class: i32) -> Option<f64> {
    match class {
        0 => Some(0.0),
        1..=5 => Some(16e-6 * 4f64.powi(class - 1)),
        _ => None,
    }
}

/// SplitMix64: a small, well-mixed generator; enough for random phases.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A single cosine-shaped bump (positive height) or pothole (negative).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bump {
    pub height_m: f64,
    pub length_m: f64,
    pub position_m: f64,
}

/// The road: height and slope as functions of the position along the road.
#[derive(Debug, Clone)]
pub struct Road {
    /// (wavenumber 2πn [rad/m], amplitude [m], phase [rad]) per cosine.
    components: Vec<(f64, f64, f64)>,
    bump: Option<Bump>,
    pub gd_n0: f64,
}

impl Road {
    pub fn new(class: i32, seed: u64, bump: Option<Bump>) -> Option<Road> {
        let gd0 = gd_n0(class)?;
        let mut components = Vec::new();
        if gd0 > 0.0 {
            let mut rng = SplitMix64(seed);
            let ratio = (N_MAX / N_MIN).powf(1.0 / COMPONENTS as f64);
            for i in 0..COMPONENTS {
                let lo = N_MIN * ratio.powi(i as i32);
                let hi = lo * ratio;
                let n = lo + (hi - lo) * rng.next_f64();
                let amplitude = (2.0 * gd0 * (n / N0).powi(-2) * (hi - lo)).sqrt();
                let phase = 2.0 * PI * rng.next_f64();
                components.push((2.0 * PI * n, amplitude, phase));
            }
        }
        Some(Road { components, bump: bump.filter(|b| b.height_m != 0.0), gd_n0: gd0 })
    }

    /// Variance of the random part (without fade-in and bump) [m²].
    pub fn variance(&self) -> f64 {
        self.components.iter().map(|(_, a, _)| a * a / 2.0).sum()
    }

    /// Height [m] and slope dz/dx [–] at position `x` [m].
    pub fn height_and_slope(&self, x: f64) -> (f64, f64) {
        let (mut r, mut dr) = (0.0, 0.0);
        for &(k, a, phi) in &self.components {
            let (s, c) = (k * x + phi).sin_cos();
            r += a * c;
            dr -= a * k * s;
        }
        self.shaped(x, r, dr)
    }

    /// Height and slope at `starts[i] + j·dx` for every start i and point j = 0 …
    /// `out.len()` − 1 (`out[j][i]`), for equally spaced evaluations such as the stages of
    /// fixed RK4 sub-steps. Each cosine is evaluated once per start and advanced by the
    /// rotation through k·dx (angle addition) from point to point, one complex product
    /// instead of one sine and cosine; point 0 is [`Road::height_and_slope`] exactly, the
    /// others agree with it to rounding that grows with the number of points (keep them few).
    pub fn sample<const N: usize>(&self, starts: &[f64; N], dx: f64, out: &mut [[(f64, f64); N]]) {
        for point in out.iter_mut() {
            *point = [(0.0, 0.0); N];
        }
        for &(k, a, phi) in &self.components {
            let (sin_step, cos_step) = (k * dx).sin_cos();
            for (i, &x0) in starts.iter().enumerate() {
                let (mut s, mut c) = (k * x0 + phi).sin_cos();
                for point in out.iter_mut() {
                    point[i].0 += a * c;
                    point[i].1 -= a * k * s;
                    (s, c) = (s * cos_step + c * sin_step, c * cos_step - s * sin_step);
                }
            }
        }
        for (j, point) in out.iter_mut().enumerate() {
            for (i, &x0) in starts.iter().enumerate() {
                let (r, dr) = point[i];
                point[i] = self.shaped(x0 + j as f64 * dx, r, dr);
            }
        }
    }

    /// Height and slope at `x` from the sum of cosines `r` and its slope `dr`: the
    /// roughness faded in over the first [`FADE_IN_M`] (none before the start), the bump
    /// added.
    fn shaped(&self, x: f64, r: f64, dr: f64) -> (f64, f64) {
        let (mut z, mut dz) = (0.0, 0.0);
        if !self.components.is_empty() && x > 0.0 {
            if x < FADE_IN_M {
                let (s, c) = (PI * x / FADE_IN_M).sin_cos();
                let w = 0.5 * (1.0 - c);
                let dw = 0.5 * PI / FADE_IN_M * s;
                z += w * r;
                dz += dw * r + w * dr;
            } else {
                z += r;
                dz += dr;
            }
        }
        if let Some(b) = self.bump {
            let u = (x - b.position_m) / b.length_m;
            if (0.0..=1.0).contains(&u) {
                let (s, c) = (2.0 * PI * u).sin_cos();
                z += 0.5 * b.height_m * (1.0 - c);
                dz += b.height_m * PI / b.length_m * s;
            }
        }
        (z, dz)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_road_and_variance_is_the_psd_integral() {
        let a = Road::new(3, 7, None).unwrap();
        let b = Road::new(3, 7, None).unwrap();
        let c = Road::new(3, 8, None).unwrap();
        assert_eq!(a.height_and_slope(123.4), b.height_and_slope(123.4));
        assert_ne!(a.height_and_slope(123.4), c.height_and_slope(123.4));
        // ∫ Gd(n0) (n/n0)^-2 dn from N_MIN to N_MAX = Gd(n0) n0² (1/N_MIN − 1/N_MAX)
        let exact = 256e-6 * N0 * N0 * (1.0 / N_MIN - 1.0 / N_MAX);
        assert!((a.variance() / exact - 1.0).abs() < 0.05, "{} vs {exact}", a.variance());
    }

    /// The sampled profile is the pointwise one: exactly at each start, to rounding at the
    /// rotated points — across the fade-in, into a bump, before the road starts and at a
    /// spacing of 1 cm over 40 cm.
    #[test]
    fn sampling_by_rotation_is_the_pointwise_profile() {
        let road = Road::new(5, 11, Some(Bump { height_m: 0.05, length_m: 0.5, position_m: 30.1 })).unwrap();
        let starts = [-0.2, 4.8, 29.9, 812.3];
        let mut out = [[(0.0, 0.0); 4]; 41];
        road.sample(&starts, 0.01, &mut out);
        let (height_scale, slope_scale) = (road.variance().sqrt(), 0.05 * PI / 0.5);
        for (j, point) in out.iter().enumerate() {
            for (i, &(z, dz)) in point.iter().enumerate() {
                let (z_ref, dz_ref) = road.height_and_slope(starts[i] + j as f64 * 0.01);
                if j == 0 {
                    assert_eq!((z, dz), (z_ref, dz_ref));
                }
                assert!((z - z_ref).abs() < 1e-12 * height_scale, "height at start {i}, point {j}: {z} vs {z_ref}");
                assert!((dz - dz_ref).abs() < 1e-12 * slope_scale, "slope at start {i}, point {j}: {dz} vs {dz_ref}");
            }
        }
        assert_eq!(out[10][0], (0.0, 0.0), "no road before its start");
        let smooth = Road::new(0, 11, Some(Bump { height_m: 0.05, length_m: 0.5, position_m: 30.1 })).unwrap();
        let mut bump = [[(0.0, 0.0); 1]; 41];
        smooth.sample(&[30.0], 0.01, &mut bump);
        assert!((bump[35][0].0 - 0.05).abs() < 1e-12, "the bump's crest, 25 cm into it: {:?}", bump[35]);
    }
}
