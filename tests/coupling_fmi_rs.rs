//! The library's co-simulation master (`seated_human::cosim::master`) on the packaged
//! SeatedHuman and SeatVehicle FMUs through the independent importer crate `fmi-rs`: both
//! shared libraries loaded, connected by `connections/seated_human_in_vehicle.csv`,
//! outputs exchanged at the end of each step (as `seated_human::studies::coupled` runs it). Checks that it reproduces the in-process
//! co-simulation and writes its trajectory (a 5 s ride: fmu-tests/test_omsimulator.py
//! compares OMSimulator with it over 1–5 s) and the monolithic reference (3 s) to
//! `$CARGO_TARGET_TMPDIR/coupling/` for the fmpy, SSP and OMSimulator masters in `fmu-tests/`.
//!
//! FMUs: next to `$SEATED_HUMAN_FMU` when set (`cargo xtask test` sets it), otherwise laid
//! out from `modelDescription/` and the cdylib cargo built for this test run.

mod packaged;

use fmi_rs::fmi2::log::DefaultLogger;
use fmi_rs::fmi2::types::fmi2Status;
use fmi_rs::fmi2::{CS, FMU2};
use fmi_rs::model_description::fmi2::ModelDescription;
use seated_human::cosim::master::{ConnectionTable, Master, Participant, Scheme};
use seated_human::cosim::{ModelError, ValueReference};
use seated_human::studies::coupled::{cosimulate, monolithic, recorded_signals, relative_rms_error, Trajectory, RECORDED};
use seated_human::models::seat_vehicle::SeatVehicleParameters;
use seated_human::models::seated_human::SeatedHumanParameters;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

const STEP: f64 = 1e-3;
/// Length of the checks against the in-process coupling and the monolithic reference.
const STOP: f64 = 3.0;
/// Length of the recorded fmi-rs ride (the first `STOP` seconds are the ones checked here).
const RIDE: f64 = 5.0;
const FORCES: [&str; 4] = ["seat_Fx", "seat_Fz", "feet_Fx", "feet_Fz"];

fn unzipped(id: &str) -> PathBuf {
    packaged::unzipped_fmu(id, &format!("coupling_fmi_rs-{id}"))
}

struct Slave {
    fmu: Arc<FMU2<CS>>,
    md: ModelDescription,
}

impl Slave {
    fn new(id: &str) -> Slave {
        let dir = unzipped(id);
        let md = ModelDescription::from_path(&dir.join("modelDescription.xml")).unwrap();
        let fmu = FMU2::<CS>::new(&dir, id, id, &md.guid, false, false, false, Arc::new(DefaultLogger::default()), true)
            .unwrap_or_else(|e| panic!("fmi-rs cannot instantiate {id}: {e:?}"));
        Slave { fmu, md }
    }
    fn vrs(&self, names: &[&str]) -> Vec<u32> {
        names.iter().map(|n| self.md.variable_by_name(n).unwrap_or_else(|_| panic!("no {n}")).valueReference).collect()
    }
    fn get(&self, names: &[&str]) -> Vec<f64> {
        let mut v = vec![0.0; names.len()];
        assert_eq!(self.fmu.getReal(&self.vrs(names), &mut v), fmi2Status::Ok);
        v
    }
    fn set(&self, names: &[&str], values: &[f64]) {
        assert_eq!(self.fmu.setReal(&self.vrs(names), values), fmi2Status::Ok);
    }
}

fn status(status: fmi2Status, call: &str) -> Result<(), ModelError> {
    match status {
        fmi2Status::Ok => Ok(()),
        other => Err(ModelError::Failed(format!("{call} returned {other:?}"))),
    }
}

impl Participant for Slave {
    fn value_reference(&self, variable: &str) -> Option<ValueReference> {
        self.md.variable_by_name(variable).ok().map(|v| ValueReference::new(v.valueReference))
    }
    fn set_reals(&mut self, value_references: &[ValueReference], values: &[f64]) -> Result<(), ModelError> {
        status(self.fmu.setReal(seated_human::fmi::value_references::as_raw(value_references), values), "fmi2SetReal")
    }
    fn get_reals(&mut self, value_references: &[ValueReference], values: &mut [f64]) -> Result<(), ModelError> {
        status(self.fmu.getReal(seated_human::fmi::value_references::as_raw(value_references), values), "fmi2GetReal")
    }
    fn do_step(&mut self, current_time_s: f64, step_size_s: f64) -> Result<(), ModelError> {
        status(self.fmu.doStep(current_time_s, step_size_s, 1), "fmi2DoStep")
    }
}

fn human_parameters() -> SeatedHumanParameters {
    SeatedHumanParameters { feet_on_seat: false, ..Default::default() }
}

/// The master: the library's (`cosim::master`), as `coupled::cosimulate` runs it.
fn fmi_rs_master(stop: f64) -> Trajectory {
    let mut human = Slave::new("SeatedHuman");
    let mut vehicle = Slave::new("SeatVehicle");
    assert_eq!(human.fmu.setBoolean(&human.vrs(&["feet_on_seat"]), &[0]), fmi2Status::Ok);
    assert_eq!(vehicle.fmu.setBoolean(&vehicle.vrs(&["feet_on_seat"]), &[0]), fmi2Status::Ok);
    for s in [&human, &vehicle] {
        assert_eq!(s.fmu.setupExperiment(None, 0.0, Some(stop)), fmi2Status::Ok);
        assert_eq!(s.fmu.enterInitializationMode(), fmi2Status::Ok);
    }
    // level the seat for this occupant: its static forces, read in initialization mode
    let statics = human.get(&["seat_Fz", "feet_Fz"]);
    vehicle.set(&["seat_static_load", "feet_static_load"], &statics);
    vehicle.set(&FORCES, &human.get(&FORCES));
    for s in [&human, &vehicle] {
        assert_eq!(s.fmu.exitInitializationMode(), fmi2Status::Ok);
    }
    let recording = {
        let instances: Vec<(&str, &mut dyn Participant)> = vec![("human", &mut human), ("vehicle", &mut vehicle)];
        let mut master = Master::new(instances, &ConnectionTable::seated_human_in_vehicle(), Scheme::default()).unwrap();
        master.run(STEP, stop, &recorded_signals()).unwrap()
    };
    assert_eq!(human.fmu.terminate(), fmi2Status::Ok);
    assert_eq!(vehicle.fmu.terminate(), fmi2Status::Ok);
    Trajectory { time: recording.time_s, columns: recording.columns }
}

fn write_csv(path: &Path, t: &Trajectory) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    writeln!(f, "time,{}", RECORDED.join(",")).unwrap();
    for (k, time) in t.time.iter().enumerate() {
        let row: Vec<String> = t.columns.iter().map(|c| format!("{:.17e}", c[k])).collect();
        writeln!(f, "{time:.17e},{}", row.join(",")).unwrap();
    }
}

#[test]
fn fmi_rs_master_reproduces_the_in_process_coupling_and_the_reference() {
    let rust = fmi_rs_master(RIDE);
    let in_process = cosimulate(&human_parameters(), &SeatVehicleParameters::default(), STEP, STOP).unwrap();
    let reference = monolithic(&human_parameters(), &SeatVehicleParameters::default(), STEP, STOP, 1e-4).unwrap();
    for name in RECORDED {
        let same = relative_rms_error(rust.column(name), in_process.column(name));
        let coupling = relative_rms_error(rust.column(name), reference.column(name));
        println!("{name}: fmi-rs master vs in-process {same:.1e}, vs monolithic reference {coupling:.2e}");
        assert!(same < 1e-9, "{name}: the FMUs through fmi-rs differ from the in-process models by {same}");
        assert!(coupling < 0.03, "{name}: coupling error {coupling} at 1 ms");
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("coupling");
    std::fs::create_dir_all(&dir).unwrap();
    write_csv(&dir.join("fmi_rs_master.csv"), &rust);
    write_csv(&dir.join("monolithic_reference.csv"), &reference);
}
