//! The SagittalSpine FMU through its C API (the exported fmi2 functions of this library):
//! the same results as the pure-Rust model, static outputs, input interpolation, state
//! snapshots.

mod common;

use common::{callbacks, Log};
use seated_human::cosim::ValueReference;
use seated_human::cosim::generated::sagittal_spine::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use seated_human::models::sagittal_spine::parameters::*;
use seated_human::models::sagittal_spine::*;
use seated_human::numerics::dormand_prince::{DormandPrince, Tolerances};
use std::ffi::CString;

/// The XML's default integration settings.
const TOLERANCES: Tolerances = Tolerances { relative: 1e-8, absolute: 1e-10, max_step_s: 1e-3 };
const STEP_S: f64 = 1e-3;

fn initialized(log: &Log, l3_velocity: f64) -> fmi2Component {
    common::initialized_fmu(log, GUID, &[(vr::L3_INITIAL_ANTERIOR_VELOCITY, l3_velocity)])
}

fn get(c: fmi2Component, r: ValueReference) -> f64 {
    common::get_real(c, r)
}

const OUT: [ValueReference; 18] = [
    vr::L3L4_AXIAL_DISPLACEMENT, vr::L3L4_SHEAR_DISPLACEMENT, vr::L3L4_ROTATION, vr::L3L4_AXIAL_FORCE, vr::L3L4_SHEAR_FORCE,
    vr::L3L4_MOMENT, vr::L4L5_AXIAL_FORCE, vr::L4L5_SHEAR_FORCE, vr::L5S1_AXIAL_FORCE, vr::L5S1_SHEAR_FORCE, vr::SEAT_FZ,
    vr::HEAD_X, vr::HEAD_Z, vr::HEAD_PITCH, vr::HEAD_AX, vr::HEAD_AZ, vr::THORAX_PITCH, vr::PELVIS_Z,
];

fn outputs(c: fmi2Component) -> Vec<f64> {
    common::get_reals(c, &OUT)
}

#[test]
fn the_l3_impulse_through_the_c_api_equals_the_pure_rust_model() {
    let log = Log::default();
    let c = initialized(&log, 1.8414);
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let start = model.with_anterior_velocity(L3, 1.8414);
    let (states, _) = simulate(&model, &start, 0.3, STEP_S, TOLERANCES, |_| VehicleMotion::default()).unwrap();
    let q = JOINT_Q + 3 * L3L4;
    let mut t = 0.0;
    let mut worst = [0.0f64; 3];
    for (k, s) in states.iter().enumerate() {
        if k > 0 {
            assert_eq!(fmi2DoStep(c, t, STEP_S, fmi2True), fmi2Status::fmi2OK);
            t += STEP_S;
        }
        let fmu = [get(c, vr::L3L4_AXIAL_DISPLACEMENT), get(c, vr::L3L4_SHEAR_DISPLACEMENT), get(c, vr::L3L4_ROTATION)];
        for i in 0..3 {
            let rust = s[q + i] - model.equilibrium[q + i];
            worst[i] = worst[i].max((fmu[i] - rust).abs());
        }
    }
    eprintln!("largest FMU − Rust difference: axial {:e} m, shear {:e} m, rotation {:e} rad", worst[0], worst[1], worst[2]);
    // Same integrator, same step boundaries up to round-off of the master's time.
    assert!(worst[0] < 1e-12 && worst[1] < 1e-12 && worst[2] < 1e-10, "{worst:?}");
    // And the FMU's forces are the model's eqs. 18–20 at its state.
    let l = model.joint_load(states.last().unwrap(), &VehicleMotion::default(), L3L4);
    assert!((get(c, vr::L3L4_AXIAL_FORCE) - l.axial_force_n).abs() < 1e-6 * l.axial_force_n.abs());
    fmi2FreeInstance(c);
}

#[test]
fn at_rest_the_outputs_are_the_static_equilibrium_and_stay() {
    let log = Log::default();
    let c = initialized(&log, 0.0);
    let weight = get(c, vr::TOTAL_MASS) * seated_human::mechanics::multibody::GRAVITY_M_PER_S2;
    assert!((get(c, vr::SEAT_FZ_STATIC) / weight - 1.0).abs() < 1e-12);
    let start = outputs(c);
    assert_eq!(start[10], get(c, vr::SEAT_FZ_STATIC));
    assert_eq!(start[3], get(c, vr::L3L4_AXIAL_FORCE_STATIC));
    assert_eq!(start[8], get(c, vr::L5S1_AXIAL_FORCE_STATIC));
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(fmi2DoStep(c, t, STEP_S, fmi2True), fmi2Status::fmi2OK);
        t += STEP_S;
    }
    for (a, b) in start.iter().zip(outputs(c)) {
        assert!((a - b).abs() <= 1e-9 * (1.0 + a.abs()), "{a} → {b}");
    }
    fmi2FreeInstance(c);
}

/// Seat heave W(t) = A sin(2π f t) [m/s] and its derivative.
fn heave(t: f64) -> (f64, f64) {
    let (a, w) = (0.05, 2.0 * std::f64::consts::PI * 4.0);
    (a * (w * t).sin(), a * w * (w * t).cos())
}

#[test]
fn heave_with_input_derivatives_equals_the_pure_rust_model_with_the_same_first_order_hold() {
    let log = Log::default();
    let c = initialized(&log, 0.0);
    let model = SagittalSpine::new(SagittalSpineParameters::default()).unwrap();
    let mut integrator = DormandPrince::new(STATE_SIZE, TOLERANCES);
    let mut y = model.equilibrium;
    let mut worst = 0.0f64;
    let mut largest = 0.0f64;
    for k in 0..500 {
        let t0 = k as f64 * STEP_S;
        let (w0, dw) = heave(t0);
        assert_eq!(fmi2SetReal(c, &vr::VEHICLE_UPWARD_VELOCITY.get(), 1, &w0), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetRealInputDerivatives(c, &vr::VEHICLE_UPWARD_VELOCITY.get(), 1, &1, &dw), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t0, STEP_S, fmi2True), fmi2Status::fmi2OK);
        let input = |t: f64| VehicleMotion { upward_m_per_s: w0 + dw * (t - t0), ..Default::default() };
        integrator.integrate(|t, y, dy| model.derivatives(y, &input(t), dy), t0, t0 + STEP_S, &mut y).unwrap();
        let rust = y[PELVIS_Z] - model.rest_z_m[PELVIS] - y[VEHICLE_Z];
        worst = worst.max((get(c, vr::PELVIS_Z) - rust).abs());
        largest = largest.max(rust.abs());
    }
    eprintln!("pelvis relative displacement up to {largest:e} m, FMU − Rust {worst:e} m");
    assert!(largest > 1e-4, "the heave should move the pelvis on the cushion");
    assert!(worst < 1e-15, "{worst:e} m");
    fmi2FreeInstance(c);
}

#[test]
fn state_snapshots_and_serialization_round_trip_bit_exactly() {
    let log = Log::default();
    let c = initialized(&log, 1.8414);
    let step = |c, t: &mut f64, n: usize| {
        for _ in 0..n {
            let (w, _) = heave(*t);
            assert_eq!(fmi2SetReal(c, &vr::VEHICLE_UPWARD_VELOCITY.get(), 1, &w), fmi2Status::fmi2OK);
            assert_eq!(fmi2DoStep(c, *t, STEP_S, fmi2True), fmi2Status::fmi2OK);
            *t += STEP_S;
        }
    };
    let mut t = 0.0;
    step(c, &mut t, 50);
    let mut snapshot: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut snapshot), fmi2Status::fmi2OK);
    let mut size = 0usize;
    assert_eq!(fmi2SerializedFMUstateSize(c, snapshot, &mut size), fmi2Status::fmi2OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(fmi2SerializeFMUstate(c, snapshot, bytes.as_mut_ptr() as *mut _, size), fmi2Status::fmi2OK);
    let t_snap = t;
    step(c, &mut t, 50);
    let reference: Vec<u64> = outputs(c).iter().map(|v| v.to_bits()).collect();
    assert_eq!(fmi2SetFMUstate(c, snapshot), fmi2Status::fmi2OK);
    let mut t2 = t_snap;
    step(c, &mut t2, 50);
    assert_eq!(outputs(c).iter().map(|v| v.to_bits()).collect::<Vec<_>>(), reference);
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const _, size, &mut restored), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetFMUstate(c, restored), fmi2Status::fmi2OK);
    let mut t3 = t_snap;
    step(c, &mut t3, 50);
    assert_eq!(outputs(c).iter().map(|v| v.to_bits()).collect::<Vec<_>>(), reference);
    let (mut s1, mut s2) = (snapshot, restored);
    fmi2FreeFMUstate(c, &mut s1);
    fmi2FreeFMUstate(c, &mut s2);
    fmi2FreeInstance(c);
}

#[test]
fn a_stiffness_below_the_declared_minimum_is_refused_with_a_message() {
    let log = Log::default();
    let cb = callbacks(&log);
    let name = CString::new("spine").unwrap();
    let guid = CString::new(GUID).unwrap();
    let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, fmi2False, fmi2False);
    assert!(!c.is_null());
    assert_eq!(fmi2SetReal(c, &vr::LUMBAR_AXIAL_STIFFNESS.get(), 1, &0.0), fmi2Status::fmi2Error);
    assert!(log.has(fmi2Status::fmi2Error, "lumbar_axial_stiffness"));
    fmi2FreeInstance(c);
}
