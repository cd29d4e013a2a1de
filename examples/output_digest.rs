//! A digest of every output of SeatedHuman over rides through the C API, one line per
//! configuration, for a change that claims to give the same numbers bit for bit: run it
//! before and after and compare the lines.
//!
//! ```text
//! cargo run --release --example output_digest > before.txt
//! (the change)
//! cargo run --release --example output_digest > after.txt && diff before.txt after.txt
//! ```
//!
//! Each ride is 2 000 steps of 1 ms with all four inputs driven by sines, all 14 outputs
//! read after each step, and `pelvis_seat_axial_stiffness` retuned every 250 steps. The
//! configurations: the three postures, feet on the seat, a cushion with a top mass, disc
//! dampers, another body, and the nonlinear pelvis tissue. The digest (FNV-1a over the
//! outputs' bits) depends on the machine: nalgebra's products pick their kernels by CPU.

use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::cosim::ValueReference;
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::ffi::CString;

const INPUTS: [ValueReference; 4] = [vr::SEAT_AX, vr::SEAT_AZ, vr::FLOOR_AX, vr::FLOOR_AZ];
const OUTPUTS: [ValueReference; 14] = [
    vr::L3L4_FC, vr::L3L4_FS, vr::L4L5_FC, vr::L4L5_FS, vr::L5S1_FC, vr::L5S1_FS, vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX,
    vr::FEET_FZ, vr::HEAD_AX, vr::HEAD_AZ, vr::PELVIS_AZ, vr::TORSO_AZ,
];
const STEPS: u64 = 2000;
const STEP_S: f64 = 1e-3;

/// One configuration: posture (1–3), feet on the seat, and Real parameters to set.
struct Configuration {
    posture: i32,
    feet_on_seat: bool,
    reals: Vec<(ValueReference, f64)>,
}

/// An initialized instance of the configuration.
fn instance(configuration: &Configuration) -> fmi2Component {
    let (name, guid) = (CString::new("output_digest").unwrap(), CString::new(GUID).unwrap());
    let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), std::ptr::null(), fmi2False, fmi2False);
    assert!(!c.is_null(), "fmi2Instantiate failed");
    let feet: fmi2Boolean = if configuration.feet_on_seat { fmi2True } else { fmi2False };
    assert_eq!(fmi2SetInteger(c, &vr::POSTURE.get(), 1, &configuration.posture), fmi2Status::fmi2OK);
    assert_eq!(fmi2SetBoolean(c, &vr::FEET_ON_SEAT.get(), 1, &feet), fmi2Status::fmi2OK);
    for (r, v) in &configuration.reals {
        assert_eq!(fmi2SetReal(c, &r.get(), 1, v), fmi2Status::fmi2OK, "parameter {r}");
    }
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    c
}

/// The ride's digest and the sum of the outputs' magnitudes (a readable check beside it).
fn ride(configuration: &Configuration) -> (u64, f64) {
    let c = instance(configuration);
    let stiffness_vr = vr::PELVIS_SEAT_AXIAL_STIFFNESS.get();
    let mut stiffness = 0.0;
    assert_eq!(fmi2GetReal(c, &stiffness_vr, 1, &mut stiffness), fmi2Status::fmi2OK);
    let (mut digest, mut magnitudes, mut y) = (0xcbf2_9ce4_8422_2325u64, 0.0, [0.0; OUTPUTS.len()]);
    for k in 0..STEPS {
        if k % 250 == 100 {
            let value = stiffness * (1.0 + 0.025 * ((k / 250) as f64 - 3.0));
            assert_eq!(fmi2SetReal(c, &stiffness_vr, 1, &value), fmi2Status::fmi2OK, "retune at step {k}");
        }
        let t = k as f64 * STEP_S;
        let u: Vec<f64> = (0..INPUTS.len()).map(|i| (1.0 + 0.3 * i as f64) * (2.0 * std::f64::consts::PI * 0.7 * (3.0 + i as f64) * t).sin()).collect();
        assert_eq!(fmi2SetReal(c, INPUTS.as_ptr().cast(), INPUTS.len(), u.as_ptr()), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(c, t, STEP_S, fmi2True), fmi2Status::fmi2OK, "step {k}");
        assert_eq!(fmi2GetReal(c, OUTPUTS.as_ptr().cast(), OUTPUTS.len(), y.as_mut_ptr()), fmi2Status::fmi2OK);
        for v in y {
            digest = (digest ^ v.to_bits()).wrapping_mul(0x0100_0000_01b3);
            magnitudes += v.abs();
        }
    }
    fmi2FreeInstance(c);
    (digest, magnitudes)
}

fn main() {
    let plain = |posture, feet_on_seat| Configuration { posture, feet_on_seat, reals: Vec::new() };
    let with = |reals: Vec<(ValueReference, f64)>| Configuration { posture: 1, feet_on_seat: false, reals };
    let configurations = [
        ("standard", plain(1, false)),
        ("bent forward", plain(2, false)),
        ("relaxed", plain(3, false)),
        ("feet on the seat", plain(1, true)),
        ("cushion with a 3 kg top", with(vec![(vr::CUSHION_STIFFNESS, 8e4), (vr::CUSHION_DAMPING, 400.0), (vr::CUSHION_MASS, 3.0)])),
        ("disc dampers", with(vec![(vr::DISC_DAMPING, 500.0)])),
        ("60 kg, 1.60 m", with(vec![(vr::BODY_MASS, 60.0), (vr::BODY_HEIGHT, 1.6)])),
        ("nonlinear pelvis tissue", with(vec![(vr::PELVIS_TISSUE_SOFTENING, 0.5)])),
    ];
    for (name, configuration) in &configurations {
        let (digest, magnitudes) = ride(configuration);
        println!("{name:<24} {digest:016x}  Σ|y| {magnitudes:.9e}");
    }
}
