//! Long rides: no drift of the static forces, and the energy balance of the passive body.
//!
//! `cargo test` (debug) rides 10 minutes at 1 kHz; the 1-hour ride is
//! `cargo test --release --test long_run_physics` (or `RIDE_S=3600` with any profile).
//!
//! Energy. In the dynamic coordinates y (motion relative to the quasi-static position the
//! supports impose, see `src/models/seated_human/linear.rs`) the model is
//!   M ÿ + C ẏ + K y = −L ü,
//! with the input matrix L = −M B_ẏ (B_ẏ: rows n..2n of the state-space B). Multiplying by
//! ẏᵀ gives the balance dE/dt = P_in − P_diss with the stored energy E = ½ẏᵀMẏ + ½yᵀKy, the
//! input power P_in = −ẏᵀ L u and the dissipated power P_diss = ẏᵀ C ẏ. Over one step with
//! the input held (what the FMU does without input derivatives) the input work is exactly
//! −(y₁ − y₀)ᵀ L u, and the dissipated energy is the quadratic form z₀ᵀ W z₀ of the step's
//! start z₀ = [x₀; u], W = ∫₀ʰ e^{Fᵀτ} Q e^{Fτ} dτ, F = [[A, B], [0, 0]], computed exactly
//! by Van Loan's block exponential. So the balance must close to roundoff.

mod common;
mod packaged;

use common::{callbacks, Log};
use nalgebra::{DMatrix, DVector};
use seated_human::cosim::ValueReference;
use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::models::seated_human::{SeatedHuman, SeatedHumanParameters, OUTPUTS};
use seated_human::numerics::discretisation::Simulator;
use std::ffi::CString;

use fmi2Status::*;

fn api() -> packaged::Api {
    static API: std::sync::OnceLock<packaged::Api> = std::sync::OnceLock::new();
    *API.get_or_init(|| packaged::Api::get("long_run_physics"))
}

const STEP: f64 = 1e-3;
const DISC_VRS: [ValueReference; 6] = [vr::L3L4_FC, vr::L3L4_FS, vr::L4L5_FC, vr::L4L5_FS, vr::L5S1_FC, vr::L5S1_FS];

fn ride_seconds(full: f64, reduced: f64) -> f64 {
    std::env::var("RIDE_S").ok().and_then(|s| s.parse().ok()).unwrap_or(api().size(full, reduced))
}

/// Band-limited random seat acceleration (x and z): white noise through two first-order
/// low-passes at 20 Hz, a first-order high-pass at 0.5 Hz, scaled to about 1 m/s² rms.
struct Excitation {
    rng: u64,
    state: [[f64; 3]; 2],
}

impl Excitation {
    fn new(seed: u64) -> Self {
        Excitation { rng: seed | 1, state: [[0.0; 3]; 2] }
    }
    fn uniform(&mut self) -> f64 {
        self.rng ^= self.rng >> 12;
        self.rng ^= self.rng << 25;
        self.rng ^= self.rng >> 27;
        ((self.rng.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gaussian(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
    }
    fn next(&mut self) -> [f64; 2] {
        let lp = 1.0 - (-std::f64::consts::TAU * 20.0 * STEP).exp();
        let hp = (-std::f64::consts::TAU * 0.5 * STEP).exp();
        let mut out = [0.0; 2];
        for axis in 0..2 {
            let w = self.gaussian() * 9.0;
            let s = &mut self.state[axis];
            s[0] += lp * (w - s[0]);
            s[1] += lp * (s[0] - s[1]);
            // high-pass: y = x − low-passed x
            s[2] = hp * s[2] + (1.0 - hp) * s[1];
            out[axis] = (s[1] - s[2]) * if axis == 0 { 0.6 } else { 1.0 };
        }
        out
    }
}

#[test]
fn after_a_long_random_ride_the_disc_forces_return_exactly_to_the_static_values() {
    let ride_s = ride_seconds(3600.0, 60.0);
    let rest_s = 120.0; // slowest mode: 0.62 Hz, ζ = 0.10 → decay time 2.6 s; 120 s ≈ 47 of them
    let ride_steps = (ride_s / STEP).round() as usize;
    let rest_steps = (rest_s / STEP).round() as usize;

    let log = Log::default();
    let cb = callbacks(&log);
    let (name, guid) = (CString::new("rider").unwrap(), CString::new(GUID).unwrap());
    let c = (api().fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, fmi2False, fmi2False);
    assert!(!c.is_null());
    assert_eq!((api().fmi2SetupExperiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_eq!((api().fmi2EnterInitializationMode)(c), fmi2OK);
    assert_eq!((api().fmi2ExitInitializationMode)(c), fmi2OK);
    let read = |c| {
        let mut y = [0.0; 6];
        assert_eq!((api().fmi2GetReal)(c, DISC_VRS.as_ptr().cast(), 6, y.as_mut_ptr()), fmi2OK);
        y
    };
    let static_forces = read(c);
    let mut excitation = Excitation::new(0x1d1e);
    let inputs = [vr::SEAT_AX, vr::SEAT_AZ];
    let mut t = 0.0;
    let mut peak = [0.0f64; 6];
    let mut sum_sq = [0.0f64; 2];
    let started = std::time::Instant::now();
    for k in 0..ride_steps + rest_steps {
        let u = if k < ride_steps { excitation.next() } else { [0.0; 2] };
        sum_sq[0] += u[0] * u[0];
        sum_sq[1] += u[1] * u[1];
        assert_eq!((api().fmi2SetReal)(c, inputs.as_ptr().cast(), 2, u.as_ptr()), fmi2OK);
        assert_eq!((api().fmi2DoStep)(c, t, STEP, fmi2True), fmi2OK);
        t += STEP; // the master's accumulated time, as importers do
        if k % 16 == 0 || k + 1 == ride_steps {
            let y = read(c);
            for i in 0..6 {
                peak[i] = peak[i].max((y[i] - static_forces[i]).abs());
            }
        }
    }
    let elapsed = started.elapsed().as_secs_f64();
    let end = read(c);
    (api().fmi2FreeInstance)(c);

    let rms = [(sum_sq[0] / ride_steps as f64).sqrt(), (sum_sq[1] / ride_steps as f64).sqrt()];
    eprintln!(
        "ride {ride_s} s + rest {rest_s} s at 1 kHz ({} steps, {elapsed:.1} s wall, {:.2} µs/step); seat rms x {:.3}, z {:.3} m/s²",
        ride_steps + rest_steps,
        elapsed * 1e6 / (ride_steps + rest_steps) as f64,
        rms[0],
        rms[1]
    );
    let mut worst = 0.0f64;
    for i in 0..6 {
        let drift = end[i] - static_forces[i];
        let relative = drift.abs() / static_forces[i].abs();
        worst = worst.max(relative);
        eprintln!(
            "{:8}: static {:12.6} N, peak dynamic {:9.3} N, after the rest {:+.3e} N ({:.1e} relative)",
            OUTPUTS[[0, 1, 2, 3, 4, 5][i]],
            static_forces[i],
            peak[i],
            drift,
            relative
        );
        assert!(peak[i] > 1.0, "the ride did not excite {}", OUTPUTS[i]);
        assert!(relative < 1e-6, "{} did not return to its static value: drift {drift} N", OUTPUTS[i]);
    }
    eprintln!("largest relative drift of a disc force: {worst:.2e} (bound 1e-6)");
}

/// Van Loan: ∫₀ʰ e^{Fᵀτ} Q e^{Fτ} dτ = E₂₂ᵀ E₁₂ with exp([[−Fᵀ, Q], [0, F]] h) = [[E₁₁, E₁₂], [0, E₂₂]].
fn van_loan(f: &DMatrix<f64>, q: &DMatrix<f64>, h: f64) -> DMatrix<f64> {
    let m = f.nrows();
    let mut g = DMatrix::zeros(2 * m, 2 * m);
    g.view_mut((0, 0), (m, m)).copy_from(&(-f.transpose() * h));
    g.view_mut((0, m), (m, m)).copy_from(&(q * h));
    g.view_mut((m, m), (m, m)).copy_from(&(f * h));
    let e = g.exp();
    let w = e.view((m, m), (m, m)).transpose() * e.view((0, m), (m, m));
    (&w + w.transpose()) * 0.5
}

/// xᵀ S x for a row-major square `s` (plain loops: fast enough in debug builds).
fn quadratic(s: &[f64], x: &[f64]) -> f64 {
    let n = x.len();
    let mut total = 0.0;
    for i in 0..n {
        let row = &s[i * n..(i + 1) * n];
        let mut acc = 0.0;
        for j in 0..n {
            acc += row[j] * x[j];
        }
        total += x[i] * acc;
    }
    total
}

fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    m.transpose().as_slice().to_vec()
}

#[test]
fn energy_balance_of_the_passive_body_closes() {
    // In-crate simulator (debug under `cargo test`): 20 s, or 360 s in release.
    let ride_s = if cfg!(debug_assertions) { 20.0 } else { 360.0 };
    let rest_s = 30.0;
    let model = SeatedHuman::new(&SeatedHumanParameters::default()).unwrap();
    let ss = &model.linear.state_space;
    let n = model.linear.mass.nrows();
    let nu = ss.b.ncols();
    assert_eq!(ss.a.nrows(), 2 * n, "feet on the seat: the state is [y; ẏ]");
    let (mass, stiffness, damping) = (&model.linear.mass, &model.linear.stiffness, &model.linear.damping);
    // The state space is the mechanical model: A = [[0, I], [−M⁻¹K, −M⁻¹C]].
    let a_y = ss.a.view((n, 0), (n, n)).into_owned();
    let a_v = ss.a.view((n, n), (n, n)).into_owned();
    let scale_k = stiffness.amax();
    let scale_c = damping.amax();
    assert!((mass * &a_y + stiffness).amax() < 1e-9 * scale_k, "A is not −M⁻¹K in the y rows");
    assert!((mass * &a_v + damping).amax() < 1e-9 * scale_c, "A is not −M⁻¹C in the ẏ rows");
    let l = -(mass * ss.b.view((n, 0), (n, nu)));

    // F = [[A, B], [0, 0]] on z = [x; u]; Q puts C on the ẏ block.
    let nz = 2 * n + nu;
    let mut f = DMatrix::zeros(nz, nz);
    f.view_mut((0, 0), (2 * n, 2 * n)).copy_from(&ss.a);
    f.view_mut((0, 2 * n), (2 * n, nu)).copy_from(&ss.b);
    let mut q = DMatrix::zeros(nz, nz);
    q.view_mut((n, n), (n, n)).copy_from(damping);
    let w = row_major(&van_loan(&f, &q, STEP));
    let mut energy_matrix = DMatrix::zeros(2 * n, 2 * n);
    energy_matrix.view_mut((0, 0), (n, n)).copy_from(stiffness);
    energy_matrix.view_mut((n, n), (n, n)).copy_from(mass);
    let energy_matrix = row_major(&energy_matrix);
    let l_rows = row_major(&l); // n × nu
    let stored = |x: &[f64]| 0.5 * quadratic(&energy_matrix, x);

    let mut simulator = Simulator::new(ss.clone()).unwrap();
    let mut excitation = Excitation::new(0xe4e7);
    let (ride_steps, rest_steps) = ((ride_s / STEP).round() as usize, (rest_s / STEP).round() as usize);
    let (mut work_in, mut gross_in, mut dissipated, mut peak_stored) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let e0 = stored(simulator.state().as_slice());
    let mut z = vec![0.0; nz];
    for k in 0..ride_steps + rest_steps {
        let s = if k < ride_steps { excitation.next() } else { [0.0; 2] };
        let u = [s[0], s[1], 0.0, 0.0];
        let x0 = simulator.state().clone();
        z[..2 * n].copy_from_slice(x0.as_slice());
        z[2 * n..].copy_from_slice(&u[..nu]);
        dissipated += quadratic(&w, &z);
        simulator.step_zero_order_hold(&u[..nu], STEP).unwrap();
        let x1 = simulator.state();
        // −(y₁ − y₀)ᵀ L u
        let mut step_work = 0.0;
        for i in 0..n {
            let lu: f64 = (0..nu).map(|j| l_rows[i * nu + j] * u[j]).sum();
            step_work -= (x1[i] - x0[i]) * lu;
        }
        work_in += step_work;
        gross_in += step_work.abs();
        peak_stored = peak_stored.max(stored(x1.as_slice()));
    }
    let e1 = stored(simulator.state().as_slice());
    let balance = (e1 - e0) - (work_in - dissipated);
    let relative = balance.abs() / dissipated;
    eprintln!(
        "energy over {ride_s} s ride + {rest_s} s rest: input work {work_in:.6e} J (gross {gross_in:.6e} J), \
         dissipated {dissipated:.6e} J, stored {e0:.3e} → {e1:.3e} J (peak {peak_stored:.3e} J); \
         balance error {balance:.3e} J = {relative:.2e} of the dissipated energy (bound 1e-9)"
    );
    let dissipated_fraction = dissipated / work_in;
    assert!((dissipated_fraction - 1.0).abs() < 1e-6, "after the rest all input work is dissipated: {dissipated_fraction}");
    assert!(relative < 1e-9, "energy balance does not close: {balance} J of {dissipated} J");
    // The stored energy is back to (almost) zero: the body is at rest again.
    assert!(e1 < 1e-9 * peak_stored, "stored energy left after the rest: {e1} J of a peak {peak_stored} J");
    let _ = DVector::<f64>::zeros(0);
}
