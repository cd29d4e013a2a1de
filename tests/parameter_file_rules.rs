//! The rules of `parameter_file` and of baked start values, through the C API:
//! - with a parameter file, fmi2GetReal/GetInteger of every parameter returns the value in
//!   force (the file's), from the model build at initialization on;
//! - an importer value that is neither the file's nor the start value is refused with a
//!   logged message naming both (at fmi2ExitInitializationMode, or at once for a tunable
//!   parameter after initialization; the old value stays);
//! - unknown keys and out-of-range values in the file are errors naming key and file;
//! - `resources/start_values.json` (written by `seated-human bake`) sets the start values.

mod common;

use common::{callbacks, Log};
use seated_human::cosim::ValueReference;
use seated_human::cosim::generated::seated_human::{vr, GUID};
use seated_human::fmi::types::*;
use seated_human::fmi::*;
use std::ffi::CString;
use std::path::{Path, PathBuf};

fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("parameter-file-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn instantiate_at(log: &Log, resources: &Path) -> fmi2Component {
    let cb = callbacks(log);
    let name = CString::new("occupant").unwrap();
    let guid = CString::new(GUID).unwrap();
    let location = CString::new(format!("file://{}", resources.display())).unwrap();
    fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), location.as_ptr(), &cb, fmi2False, fmi2False)
}

fn set_file(c: fmi2Component, name: &str) -> fmi2Status {
    let file = CString::new(name).unwrap();
    let files = [file.as_ptr()];
    fmi2SetString(c, &vr::PARAMETER_FILE.get(), 1, files.as_ptr())
}

fn get_integer(c: fmi2Component, r: ValueReference) -> i32 {
    let mut v = 0;
    assert_eq!(fmi2GetInteger(c, &r.get(), 1, &mut v), fmi2Status::fmi2OK);
    v
}

fn initialize(c: fmi2Component) -> fmi2Status {
    assert_eq!(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    fmi2ExitInitializationMode(c)
}

const FILE: &str = r#"{"parameters": {"body_mass_kg": 90.0, "body_height_m": 1.80, "posture": "relaxed",
  "stiffness": {"pelvis_seat_axial_n_per_m": 80000.0}}}"#;

#[test]
fn parameters_read_back_the_values_in_force_and_conflicts_are_refused_naming_both() {
    let dir = folder("rules");
    std::fs::write(dir.join("subject.json"), FILE).unwrap();
    let log = Log::default();

    // Read back: every parameter the file sets, including those it leaves at the default.
    let c = instantiate_at(&log, &dir);
    assert_eq!(set_file(c, "subject.json"), fmi2Status::fmi2OK);
    assert_eq!(initialize(c), fmi2Status::fmi2OK, "{:?}", log.take());
    assert_eq!(common::get_real(c, vr::BODY_MASS), 90.0);
    assert_eq!(common::get_real(c, vr::BODY_HEIGHT), 1.80);
    assert_eq!(common::get_real(c, vr::PELVIS_SEAT_AXIAL_STIFFNESS), 80_000.0);
    assert_eq!(common::get_real(c, vr::LUMBAR_DISC_AXIAL_STIFFNESS), 800_000.0);
    assert_eq!(get_integer(c, vr::POSTURE), 3);
    // The file's own value, or the start value (what importers pass when nothing was chosen), is accepted.
    assert_eq!(common::set_real(c, vr::PELVIS_SEAT_AXIAL_STIFFNESS, 80_000.0), fmi2Status::fmi2OK, "{:?}", log.take());
    assert_eq!(common::set_real(c, vr::PELVIS_SEAT_AXIAL_STIFFNESS, 64_000.0), fmi2Status::fmi2OK, "{:?}", log.take());
    assert_eq!(common::get_real(c, vr::PELVIS_SEAT_AXIAL_STIFFNESS), 80_000.0, "the file's value stays in force");
    // A tunable parameter set to another value after initialization: refused, value kept.
    assert_eq!(common::set_real(c, vr::PELVIS_SEAT_AXIAL_STIFFNESS, 70_000.0), fmi2Status::fmi2Error);
    let messages = log.take();
    assert!(
        messages.iter().any(|m| m.text.contains("pelvis_seat_axial_stiffness = 70000") && m.text.contains("= 80000") && m.text.contains("subject.json")),
        "{messages:?}"
    );
    assert_eq!(common::get_real(c, vr::PELVIS_SEAT_AXIAL_STIFFNESS), 80_000.0);
    fmi2FreeInstance(c);

    // A fixed parameter set before initialization that contradicts the file.
    let c = instantiate_at(&log, &dir);
    assert_eq!(common::set_real(c, vr::BODY_MASS, 82.0), fmi2Status::fmi2OK);
    assert_eq!(set_file(c, "subject.json"), fmi2Status::fmi2OK);
    assert_eq!(initialize(c), fmi2Status::fmi2Error);
    let messages = log.take();
    assert!(
        messages.iter().any(|m| m.text.contains("body_mass = 82 kg") && m.text.contains("body_mass = 90 kg") && m.text.contains("subject.json")),
        "{messages:?}"
    );
    fmi2FreeInstance(c);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn unknown_keys_and_out_of_range_values_name_key_and_file() {
    let dir = folder("bad");
    std::fs::write(dir.join("typo.json"), r#"{"parameters": {"body_mass_kgs": 90.0}}"#).unwrap();
    std::fs::write(dir.join("nested.json"), r#"{"stiffness": {"pelvis_seat_axial": 1.0}}"#).unwrap();
    std::fs::write(dir.join("range.json"), r#"{"body_mass_kg": 400.0}"#).unwrap();
    let log = Log::default();
    for (file, key) in [("typo.json", "body_mass_kgs"), ("nested.json", "pelvis_seat_axial"), ("range.json", "body_mass_kg")] {
        let c = instantiate_at(&log, &dir);
        assert_eq!(set_file(c, file), fmi2Status::fmi2OK);
        assert_eq!(initialize(c), fmi2Status::fmi2Error, "{file}");
        let messages = log.take();
        assert!(messages.iter().any(|m| m.text.contains(file) && m.text.contains(key)), "{file}: {messages:?}");
        fmi2FreeInstance(c);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn start_values_in_the_resources_are_the_start_values() {
    let dir = folder("start");
    std::fs::write(dir.join("start_values.json"), r#"{"body_mass": 88.5, "posture": 2}"#).unwrap();
    let log = Log::default();
    let c = instantiate_at(&log, &dir);
    assert!(!c.is_null(), "{:?}", log.take());
    assert_eq!(initialize(c), fmi2Status::fmi2OK);
    assert_eq!(common::get_real(c, vr::BODY_MASS), 88.5);
    assert_eq!(get_integer(c, vr::POSTURE), 2);
    assert!((common::get_real(c, vr::TOTAL_MASS) - 88.5).abs() < 1e-9);
    // fmi2Reset returns to these start values, not the description's.
    assert_eq!(fmi2Reset(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    assert_eq!(common::get_real(c, vr::BODY_MASS), 88.5);
    fmi2FreeInstance(c);

    for (text, key) in [(r#"{"body_mas": 80}"#, "body_mas"), (r#"{"body_mass": 1000}"#, "body_mass"), (r#"{"L5S1_Fc": 1}"#, "L5S1_Fc")] {
        std::fs::write(dir.join("start_values.json"), text).unwrap();
        let c = instantiate_at(&log, &dir);
        assert!(c.is_null(), "{text}");
        let messages = log.take();
        assert!(messages.iter().any(|m| m.text.contains("start_values.json") && m.text.contains(key)), "{messages:?}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
