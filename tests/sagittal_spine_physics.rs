//! SagittalSpine (the bond-graph sagittal-spine paper) physics: the static equilibrium start of the paper's section 2.6,
//! the response to the paper's 1.8414 m/s posteroanterior velocity at L3 (section 3, figs.
//! 10–12), energy conservation without damping, integrator convergence, and the
//! large-rotation kinematics under vehicle motion.

use seated_human::models::sagittal_spine::parameters::*;
use seated_human::models::sagittal_spine::*;
use seated_human::numerics::dormand_prince::Tolerances;

const TOLERANCES: Tolerances = Tolerances { relative: 1e-8, absolute: 1e-10, max_step_s: 1e-3 };
/// Seed section 3: the velocity given to L3 along its normal [m/s].
const L3_VELOCITY_M_PER_S: f64 = 1.8414;
/// Seed section 3: peak-to-peak L3/L4 axial [m], shear [m] and rotation [deg].
const SEED_AXIAL_PP_M: f64 = 0.7e-3;
const SEED_SHEAR_PP_M: f64 = 3.5e-3;
const SEED_ROTATION_PP_DEG: f64 = 1.8;

fn peak_to_peak(v: impl Iterator<Item = f64>) -> f64 {
    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)));
    hi - lo
}

/// Peak-to-peak L3/L4 axial [m], shear [m], rotation [deg] over `duration_s` after the impulse.
fn l3_impulse_response(model: &SagittalSpine, duration_s: f64, tolerances: Tolerances) -> [f64; 3] {
    let start = model.with_anterior_velocity(L3, L3_VELOCITY_M_PER_S);
    let (states, _) = simulate(model, &start, duration_s, 1e-4, tolerances, |_| VehicleMotion::default()).unwrap();
    let q = JOINT_Q + 3 * L3L4;
    [
        peak_to_peak(states.iter().map(|s| s[q])),
        peak_to_peak(states.iter().map(|s| s[q + 1])),
        peak_to_peak(states.iter().map(|s| s[q + 2])).to_degrees(),
    ]
}

fn max_deviation(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn the_start_is_the_static_equilibrium_under_gravity_and_stays_still_without_input() {
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let residual = model.equilibrium_residual();
    assert!(residual < 1e-12, "largest acceleration at the start: {residual:e} g");
    // The cushion carries the weight of all bodies.
    let weight = model.p.total_mass_kg() * model.p.gravity_m_per_s2;
    let cushion = model.cushion_force_n(&model.equilibrium, &VehicleMotion::default());
    assert!((cushion / weight - 1.0).abs() < 1e-12, "cushion {cushion} N vs weight {weight} N");
    // Every lumbar disc is compressed (positive axial force) by at most the weight above it.
    for j in 0..JOINTS {
        let above: f64 = model.p.bodies[j + 1..].iter().map(|b| b.mass_kg).sum::<f64>() * model.p.gravity_m_per_s2;
        let l = model.joint_load(&model.equilibrium, &VehicleMotion::default(), j);
        assert!(l.axial_force_n > 0.5 * above && l.axial_force_n <= above * (1.0 + 1e-12), "{}: {} N of {above} N", JOINT_NAMES[j], l.axial_force_n);
        // Resultant of axial and shear force balances the weight above (no other load path).
        let resultant = l.axial_force_n.hypot(l.shear_force_n);
        assert!((resultant / above - 1.0).abs() < 1e-9, "{}: |F| = {resultant} N, weight above {above} N", JOINT_NAMES[j]);
    }
    let (states, _) = simulate(&model, &model.equilibrium, 2.0, 0.01, TOLERANCES, |_| VehicleMotion::default()).unwrap();
    let drift = states.iter().map(|s| max_deviation(s, &model.equilibrium)).fold(0.0, f64::max);
    assert!(drift < 1e-12, "state drifted by {drift:e} in 2 s at rest");
}

#[test]
fn l3_posteroanterior_impulse_gives_the_seeds_l3l4_peak_to_peak_displacements_in_order_of_magnitude() {
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let [axial, shear, rotation] = l3_impulse_response(&model, 0.5, TOLERANCES);
    eprintln!(
        "L3/L4 peak-to-peak: axial {:.3} mm (seed 0.7), shear {:.3} mm (seed 3.5), rotation {:.3} deg (seed 1.8)",
        axial * 1e3, shear * 1e3, rotation
    );
    // With the literature parameters (parameters.rs; the paper prints its own set nowhere) the
    // shear, the direct response to the push, agrees within 10 %. The rotation (through the
    // interface offsets D) is within a factor of 3, the axial compression (a second-order
    // geometric coupling: it differs by 25 % between a forward and a backward push) within a
    // factor of 4. docs/models/sagittal_spine.md gives the range over the literature's
    // parameter ranges; neither reaches the paper's value.
    assert!((shear / SEED_SHEAR_PP_M - 1.0).abs() < 0.10, "shear {shear:e} m");
    for (name, value, seed, factor) in [("axial", axial, SEED_AXIAL_PP_M, 4.0), ("rotation", rotation, SEED_ROTATION_PP_DEG, 3.0)] {
        let ratio = value / seed;
        assert!((1.0 / factor..factor).contains(&ratio), "{name}: {value:e} is {ratio:.2} × the paper's {seed:e}");
    }
    // The response is over within the window: the last 0.1 s moves less than 2 % of the peak.
    let start = model.with_anterior_velocity(L3, L3_VELOCITY_M_PER_S);
    let (states, _) = simulate(&model, &start, 0.5, 1e-4, TOLERANCES, |_| VehicleMotion::default()).unwrap();
    let q = JOINT_Q + 3 * L3L4 + 1;
    let tail = peak_to_peak(states[4000..].iter().map(|s| s[q]));
    assert!(tail < 0.02 * shear, "shear still moves {tail:e} m after 0.4 s");
}

#[test]
fn without_damping_the_integrator_conserves_energy() {
    // The L3 impulse plus a spin of L4 (1 rad/s), so that rotations and the interface
    // offsets D (eqs. 6–7 and their moments) take part in the energy exchange.
    let model = SagittalSpine::new(SagittalSpineParameters::default().without_damping()).unwrap();
    let mut start = model.with_anterior_velocity(L3, L3_VELOCITY_M_PER_S);
    let l4 = body_offset(L3 - 1);
    start[l4 + 2] = 1.0;
    let kinetic = 0.5 * model.p.bodies[L3].mass_kg * L3_VELOCITY_M_PER_S.powi(2) + 0.5 * model.p.bodies[L3 - 1].inertia_kg_m2;
    let e0 = model.energy_j(&start);
    assert!((e0 - model.energy_j(&model.equilibrium) - kinetic).abs() < 1e-9 * e0);
    let (states, stats) = simulate(&model, &start, 1.0, 1e-3, TOLERANCES, |_| VehicleMotion::default()).unwrap();
    let drift = states.iter().map(|s| (model.energy_j(s) - e0).abs()).fold(0.0, f64::max);
    eprintln!("energy drift {drift:e} J of {kinetic} J injected, {stats:?}");
    assert!(drift < 1e-5 * kinetic, "energy drifted by {drift:e} J of {kinetic} J");
    // The damped model dissipates: energy never rises (beyond round-off) and most is gone.
    let damped = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let start = damped.with_anterior_velocity(L3, L3_VELOCITY_M_PER_S);
    let (states, _) = simulate(&damped, &start, 0.5, 1e-3, TOLERANCES, |_| VehicleMotion::default()).unwrap();
    let energies: Vec<f64> = states.iter().map(|s| damped.energy_j(s)).collect();
    for w in energies.windows(2) {
        assert!(w[1] <= w[0] + 1e-7 * kinetic, "energy rose {} → {}", w[0], w[1]);
    }
    let e_rest = damped.energy_j(&damped.equilibrium);
    assert!(energies.last().unwrap() - e_rest < 0.05 * kinetic);
}

#[test]
fn halving_the_tolerance_changes_the_peak_to_peak_values_below_1e_minus_8() {
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let coarse = l3_impulse_response(&model, 0.3, Tolerances { relative: 1e-7, absolute: 1e-9, max_step_s: 1e-3 });
    let fine = l3_impulse_response(&model, 0.3, Tolerances { relative: 5e-8, absolute: 5e-10, max_step_s: 1e-3 });
    for k in 0..3 {
        let change = (fine[k] / coarse[k] - 1.0).abs();
        eprintln!("component {k}: {:e} → {:e}, relative change {change:e}", coarse[k], fine[k]);
        assert!(change < 1e-8, "component {k}: {} → {} (relative change {change:e})", coarse[k], fine[k]);
    }
    // And the time histories agree: largest state difference at 0.1 ms sampling.
    let start = model.with_anterior_velocity(L3, L3_VELOCITY_M_PER_S);
    let run = |rtol: f64| simulate(&model, &start, 0.1, 1e-3, Tolerances { relative: rtol, absolute: rtol * 1e-2, max_step_s: 1e-3 }, |_| VehicleMotion::default()).unwrap().0;
    let (a, b) = (run(1e-7), run(5e-8));
    let q = JOINT_Q + 3 * L3L4 + 1;
    let diff = a.iter().zip(&b).map(|(x, y)| (x[q] - y[q]).abs()).fold(0.0, f64::max);
    eprintln!("L3/L4 shear histories differ by at most {diff:e} m");
    assert!(diff < 1e-10, "L3/L4 shear histories differ by {diff:e} m");
}

#[test]
fn moving_rigidly_with_a_constant_velocity_seat_leaves_the_spine_undeformed() {
    // Galilean invariance: constant U and W (no pitch) must not load the spine.
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let u = VehicleMotion { forward_m_per_s: 25.0, upward_m_per_s: 0.4, pitch_rate_rad_per_s: 0.0 };
    let start = model.with_rigid_motion(&u);
    let (states, _) = simulate(&model, &start, 1.0, 0.01, TOLERANCES, |_| u).unwrap();
    let end = states.last().unwrap();
    let q = JOINT_Q..CUSHION_Q + 1;
    let deformation = max_deviation(&end[q.clone()], &model.equilibrium[q]);
    assert!(deformation < 1e-9, "compliance displacements changed by {deformation:e}");
    let head = body_offset(HEAD);
    assert!((end[head + 3] - model.rest_x_m[HEAD] - 25.0).abs() < 1e-8);
    assert!((end[head + 4] - model.rest_z_m[HEAD] - 0.4).abs() < 1e-8);
}

#[test]
fn after_a_large_pitch_of_the_seat_every_disc_carries_the_weight_above_it_vertically() {
    // Large-rotation kinematics: pitch the seat 30° nose up (smooth, 1 s) and hold. Once
    // settled, each joint's force on the body above (F_a e_a + F_s e_s, eqs. 3–5, 18–19)
    // must be vertical and equal to the weight above it, with e_a now tilted 30° further back.
    let pitch = 30f64.to_radians();
    let rate = move |t: f64| if t < 1.0 { pitch * (1.0 - (2.0 * std::f64::consts::PI * t).cos()) } else { 0.0 };
    // The trunk's rocking mode on the soft tissue (about 1.6 Hz) is lightly damped with the
    // default soft-tissue damping; this static check damps it more so that it settles in 6 s.
    let mut p = SagittalSpineParameters::default();
    p.bodies[THORAX].soft_tissue_damping_nms_per_rad = 100.0;
    let model = SagittalSpine::new(p).unwrap();
    let (states, _) = simulate(&model, &model.equilibrium, 6.0, 0.01, TOLERANCES, |t| VehicleMotion {
        pitch_rate_rad_per_s: rate(t),
        ..Default::default()
    })
    .unwrap();
    let end = states.last().unwrap();
    assert!((end[VEHICLE_PITCH] - pitch).abs() < 1e-9, "pitch {}", end[VEHICLE_PITCH]);
    let g = model.p.gravity_m_per_s2;
    for j in 0..JOINTS {
        let above: f64 = model.p.bodies[j + 1..].iter().map(|b| b.mass_kg).sum::<f64>() * g;
        let before = model.joint_load(&model.equilibrium, &VehicleMotion::default(), j);
        let l = model.joint_load(end, &VehicleMotion::default(), j);
        let (s, c) = l.phi_rad.sin_cos();
        let fx = l.axial_force_n * c - l.shear_force_n * s;
        let fz = l.axial_force_n * s + l.shear_force_n * c;
        assert!(fx.abs() < 1e-3 * above && (fz / above - 1.0).abs() < 1e-3, "{}: F = ({fx:.3}, {fz:.3}) N, weight above {above:.3} N", JOINT_NAMES[j]);
        let turned = (l.phi_rad - before.phi_rad).to_degrees();
        // The lumbar column follows the pelvis within a few degrees; the soft neck lets the
        // head flex further under its weight.
        let allowed = if j == JOINTS - 1 { 10.0 } else { 3.0 };
        eprintln!("{}: axial direction turned by {turned:.2}°", JOINT_NAMES[j]);
        assert!((turned - 30.0).abs() < allowed, "{}: axial direction turned by {turned:.2}°", JOINT_NAMES[j]);
    }
    // Turned by 30°, the lumbar discs carry the weight above them more in shear.
    let before = model.joint_load(&model.equilibrium, &VehicleMotion::default(), L3L4);
    let after = model.joint_load(end, &VehicleMotion::default(), L3L4);
    assert!(after.axial_force_n < 0.9 * before.axial_force_n && after.shear_force_n.abs() > 5.0 * before.shear_force_n.abs());
}
