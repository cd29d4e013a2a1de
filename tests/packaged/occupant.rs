//! Occupant set-up shared by the memory and thread tests (included with `#[path]` next to
//! `common` and `packaged`).

use crate::common::{callbacks, Log};
use crate::packaged::Api;
use seated_human::cosim::ValueReference;
use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::fmi::types::*;
use std::ffi::CString;

use fmi2Status::*;

pub const OUTPUT_VRS: [ValueReference; 14] = [
    vr::L3L4_FC, vr::L3L4_FS, vr::L4L5_FC, vr::L4L5_FS, vr::L5S1_FC, vr::L5S1_FS, vr::SEAT_FX, vr::SEAT_FZ, vr::FEET_FX,
    vr::FEET_FZ, vr::HEAD_AX, vr::HEAD_AZ, vr::PELVIS_AZ, vr::TORSO_AZ,
];
pub const INPUT_VRS: [ValueReference; 2] = [vr::SEAT_AX, vr::SEAT_AZ];
pub const STEP: f64 = 1e-3;

/// An initialized instance; `mass` makes instances differ.
pub fn initialized(api: &Api, log: &Log, mass: f64) -> fmi2Component {
    let cb = callbacks(log);
    let name = CString::new("occupant").unwrap();
    let guid = CString::new(GUID).unwrap();
    let c = (api.fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, fmi2False, fmi2False);
    assert!(!c.is_null(), "{:?}", log.take());
    assert_eq!((api.fmi2SetReal)(c, &vr::BODY_MASS.get(), 1, &mass), fmi2OK);
    assert_eq!((api.fmi2SetupExperiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    assert_eq!((api.fmi2EnterInitializationMode)(c), fmi2OK);
    assert_eq!((api.fmi2ExitInitializationMode)(c), fmi2OK);
    c
}

/// Deterministic excitation number `k` of ride `seed`.
pub fn input(seed: u64, k: usize) -> [f64; 2] {
    let t = k as f64 * STEP;
    let f = 1.0 + (seed % 7) as f64;
    [0.4 * (2.0 * std::f64::consts::PI * 0.7 * f * t).sin(), (2.0 * std::f64::consts::PI * f * t + seed as f64).sin()]
}

