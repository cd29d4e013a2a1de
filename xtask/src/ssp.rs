//! The coupled system as an SSP 1.0 archive, `<target>/fmu/SeatedHumanInVehicle.ssp`:
//! `SystemStructure.ssd` plus `resources/SeatedHuman.fmu` and `resources/SeatVehicle.fmu`.
//!
//! Both components are `type="application/x-fmu-sharedlibrary"` and connected by name
//! (vehicle seat/floor accelerations → human inputs, human seat/feet forces → vehicle
//! inputs), which is what OMSimulator and `fmpy.ssp` read. The connectors and connections
//! are those of `connections/seated_human_in_vehicle.csv`, the table the library's master
//! (`seated_human::cosim::master`) and the fmpy masters run. Inline parameter bindings (names
//! relative to the component) put the occupant's feet on the cab floor and level the
//! seat for the occupant's static seat and feet forces; those two numbers are read from
//! the packaged SeatedHuman FMU itself (through fmi-rs) so they always match the model.
//! The same bindings start the vehicle's force inputs at those static forces, so the
//! vehicle is at equilibrium in initialization mode whatever a master does with the
//! connections before the first step (SSP 1.0 connectors carry no start value).
//!
//! The system ends with OMSimulator's vendor annotation (`org.openmodelica`: the system
//! is a weakly coupled co-simulation, fixed step 1 ms), without which OMSimulator cannot
//! create the system, and the default experiment carries its simulation information
//! (record every communication point), without which it warns of deprecated content; SSP
//! 1.0 allows vendor annotations and other tools skip them. The SSD is valid against the
//! SSP 1.0 schemas (`fmu-tests/schema/ssp1/`, test_omsimulator.py). docs/coupling.md
//! compares OMSimulator, fmpy.ssp and the Rust master on it.

use crate::package::Fmu;
use crate::workspace;
use seated_human::cosim::master::ConnectionTable;
use fmi_rs::fmi2::log::DefaultLogger;
use fmi_rs::fmi2::types::fmi2Status;
use fmi_rs::fmi2::{CS, FMU2};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub const SSP_NAME: &str = "SeatedHumanInVehicle.ssp";

/// The communication step of the vendor annotation (the step the couplings are measured at).
const STEP_SIZE_S: f64 = 1e-3;
/// Further outputs exposed as connectors so SSP tools record them.
const HUMAN_RESULTS: [&str; 5] = ["L5S1_Fc", "L5S1_Fs", "L4L5_Fc", "L3L4_Fc", "head_az"];
const VEHICLE_RESULTS: [&str; 2] = ["seat_deflection", "road_front_z"];

/// Static seat_Fz and feet_Fz of the SeatedHuman FMU with its feet on the floor.
fn static_loads(human: &Fmu) -> crate::Result<(f64, f64)> {
    let dir = workspace::target_dir().join("fmu").join("ssp-static-loads");
    if dir.exists() {
        std::fs::remove_dir_all(&dir).map_err(|e| format!("cannot clear {}: {e}", dir.display()))?;
    }
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    fmi_rs::zip::extract_zip_archive(&human.path, &dir).map_err(|e| format!("cannot unzip {}: {e:?}", human.path.display()))?;
    let info = &human.info;
    let fmu = FMU2::<CS>::new(&dir, &info.model_identifier, "ssp", &info.guid, false, false, false, Arc::new(DefaultLogger::default()), true)
        .map_err(|e| format!("cannot instantiate {}: {e:?}", human.path.display()))?;
    let ok = |s: fmi2Status, what: &str| if s == fmi2Status::Ok { Ok(()) } else { Err(format!("{what}: {s:?}")) };
    ok(fmu.setBoolean(&[info.value_reference("feet_on_seat")?], &[0]), "fmi2SetBoolean feet_on_seat")?;
    ok(fmu.setupExperiment(None, 0.0, None), "fmi2SetupExperiment")?;
    ok(fmu.enterInitializationMode(), "fmi2EnterInitializationMode")?;
    ok(fmu.exitInitializationMode(), "fmi2ExitInitializationMode")?;
    let mut v = [0.0; 2];
    ok(fmu.getReal(&[info.value_reference("seat_Fz")?, info.value_reference("feet_Fz")?], &mut v), "fmi2GetReal")?;
    ok(fmu.terminate(), "fmi2Terminate")?;
    drop(fmu);
    let _ = std::fs::remove_dir_all(&dir);
    Ok((v[0], v[1]))
}

fn connector(name: &str, kind: &str) -> String {
    format!("          <ssd:Connector name=\"{name}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>\n")
}

/// A parameter value of an SSP parameter set.
enum Parameter {
    Real(f64),
    Boolean(bool),
}

/// One `ssd:Component` of an FMU in `resources/`: its connectors (inputs, then outputs) and
/// its parameter bindings.
fn component(name: &str, fmu_file: &str, inputs: &[&str], outputs: &[&str], parameters: &[(&str, Parameter)]) -> String {
    let mut connectors = String::new();
    for n in inputs {
        connectors += &connector(n, "input");
    }
    for n in outputs {
        connectors += &connector(n, "output");
    }
    let mut values = String::new();
    for (parameter, value) in parameters {
        let typed = match value {
            Parameter::Real(v) => format!("<ssv:Real value=\"{v:?}\"/>"),
            Parameter::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        };
        values += &format!("                  <ssv:Parameter name=\"{parameter}\">{typed}</ssv:Parameter>\n");
    }
    format!(
        r#"      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="resources/{fmu_file}">
        <ssd:Connectors>
{connectors}        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="{name}">
                <ssv:Parameters>
{values}                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
"#
    )
}

/// The SSD text for the given static loads.
pub fn system_structure(seat_static_load: f64, feet_static_load: f64) -> String {
    let table = ConnectionTable::seated_human_in_vehicle();
    let inputs = |instance: &str| -> Vec<&str> {
        table.connections.iter().filter(|c| c.to_instance == instance).map(|c| c.to_variable.as_str()).collect()
    };
    let outputs = |instance: &str, results: &[&'static str]| -> Vec<&str> {
        let connected = table.connections.iter().filter(|c| c.from_instance == instance).map(|c| c.from_variable.as_str());
        connected.chain(results.iter().copied()).collect()
    };
    let vehicle = component(
        "vehicle",
        "SeatVehicle.fmu",
        &inputs("vehicle"),
        &outputs("vehicle", &VEHICLE_RESULTS),
        &[
            ("seat_static_load", Parameter::Real(seat_static_load)),
            ("feet_static_load", Parameter::Real(feet_static_load)),
            ("feet_on_seat", Parameter::Boolean(false)),
            // start values of the force inputs: the occupant at rest
            ("seat_Fz", Parameter::Real(seat_static_load)),
            ("feet_Fz", Parameter::Real(feet_static_load)),
        ],
    );
    let human = component("human", "SeatedHuman.fmu", &inputs("human"), &outputs("human", &HUMAN_RESULTS), &[("feet_on_seat", Parameter::Boolean(false))]);
    let mut connections = String::new();
    for c in &table.connections {
        connections += &format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
            c.from_instance, c.from_variable, c.to_instance, c.to_variable
        );
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by `cargo xtask fmu` (xtask/src/ssp.rs): the SeatedHuman occupant on the
     suspension seat of the SeatVehicle, two-way coupled by name. -->
<ssd:SystemStructureDescription
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
    version="1.0" name="SeatedHumanInVehicle">
  <ssd:System name="SeatedHumanInVehicle">
    <ssd:Elements>
{vehicle}{human}    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation>
            <oms:FixedStepMaster description="oms-ma" stepSize="{STEP_SIZE_S:?}" relativeTolerance="0.0001"/>
          </oms:SimulationInformation>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="10">
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation loggingInterval="{STEP_SIZE_S:?}"/>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    )
}

/// Writes the SSP next to the FMUs; returns its path.
pub fn write(fmus: &[Fmu]) -> crate::Result<PathBuf> {
    let find = |id: &str| fmus.iter().find(|f| f.info.model_identifier == id).ok_or_else(|| format!("no {id} FMU was packaged"));
    let (human, vehicle) = (find("SeatedHuman")?, find("SeatVehicle")?);
    let (seat, feet) = static_loads(human)?;
    let ssd = system_structure(seat, feet);
    let path = human.path.parent().unwrap_or(Path::new(".")).join(SSP_NAME);
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()));
    let files: [(&str, Vec<u8>); 3] = [
        ("SystemStructure.ssd", ssd.into_bytes()),
        ("resources/SeatedHuman.fmu", read(&human.path)?),
        ("resources/SeatVehicle.fmu", read(&vehicle.path)?),
    ];
    let err = |e: &dyn std::fmt::Display| format!("writing {}: {e}", path.display());
    let file = std::fs::File::create(&path).map_err(|e| err(&e))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    zip.add_directory("resources/", options.unix_permissions(0o755)).map_err(|e| err(&e))?;
    for (name, bytes) in &files {
        zip.start_file(*name, options).map_err(|e| err(&e))?;
        zip.write_all(bytes).map_err(|e| err(&e))?;
    }
    zip.finish().map_err(|e| err(&e))?;
    eprintln!("xtask: wrote {} (seat_static_load {seat:.3} N, feet_static_load {feet:.3} N)", path.display());
    Ok(path)
}
