"""Calibrated parameters that travel, through fmpy:

1. `seated-human bake calibrated.json --fmu SeatedHuman.fmu --out Subject17.fmu` writes an
   FMU that fmpy's validate_fmu and fmutool -check accept, whose modelDescription start
   values are the calibrated parameters, whose documentation page says where they came
   from, and which, simulated without any start value set, gives exactly what the original
   FMU gives with the calibrated values set by the importer;
2. `seated-human calibrate` writes `calibrated.ssv`; an SSP binding it to the SeatedHuman
   component is read by fmpy.ssp (which validates the .ssv against the SSP 1.0 schema), its
   parameter names are the modelDescription's, and the SSP run with those parameters
   equals the FMU run with the calibrated values.
"""

import json
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np

from conftest import ROOT, run_cli

CALIBRATED = {
    "format": "seated-human-calibration/1",
    "effect_class": "tissue_viscoelasticity",
    "parameters": {
        "body_mass_kg": 88.0,
        "body_height_m": 1.81,
        "posture": "relaxed",
        "stiffness": {"pelvis_seat_axial_n_per_m": 71000.0},
        "extensions": {"disc_damping_ns_per_m": 150.0},
    },
    "measurement_model": None,
    "seat_cushion": None,
}
# The same values under the FMU's variable names.
AS_VARIABLES = {"body_mass": 88.0, "body_height": 1.81, "posture": 3, "pelvis_seat_axial_stiffness": 71000.0,
                "disc_damping": 150.0}
OUTPUTS = ["L5S1_Fc", "seat_Fz", "head_az"]
STEP = 1e-3
STOP = 0.5


def seat_signal():
    t = np.arange(0.0, STOP + STEP / 2, STEP)
    rows = [(x, 1.5 * np.sin(2 * np.pi * 5.0 * x)) for x in t]
    return np.array(rows, dtype=[("time", np.float64), ("seat_az", np.float64)])


def simulate(path, start_values=None):
    from fmpy import simulate_fmu

    return simulate_fmu(str(path), start_time=0.0, stop_time=STOP, step_size=STEP, output_interval=STEP,
                        input=seat_signal(), start_values=start_values or {}, output=OUTPUTS + ["total_mass"])


def test_a_baked_fmu_validates_and_starts_from_the_calibrated_values(cli, fmu_path, tmp_path):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    calibrated = tmp_path / "calibrated.json"
    calibrated.write_text(json.dumps(CALIBRATED))
    (tmp_path / "summary.json").write_text(json.dumps({"records": ["subject17_sweep.csv"], "error_after": 0.021,
                                                       "decision": "tissue_viscoelasticity lowers BIC"}))
    baked = tmp_path / "Subject17.fmu"
    run_cli(cli, "bake", str(calibrated), "--fmu", fmu_path, "--out", str(baked))

    problems = validate_fmu(str(baked))
    assert problems == [], "fmpy.validate_fmu:\n" + "\n".join(problems)
    fmutool = Path(sys.executable).parent / "fmutool"
    result = subprocess.run([str(fmutool), "-input", str(baked), "-check"], capture_output=True, text=True, timeout=120)
    log = result.stdout + result.stderr
    assert result.returncode == 0 and "No semantic error" in log, log
    assert not [line for line in log.splitlines() if line.startswith(("ERROR", "CRITICAL"))], log

    original = read_model_description(fmu_path)
    md = read_model_description(str(baked))
    assert md.guid == original.guid, "same variables, same GUID"
    starts = {v.name: v.start for v in md.modelVariables}
    for name, value in AS_VARIABLES.items():
        assert float(starts[name]) == value, f"{name}: start {starts[name]}"
    assert float(starts["lumbar_disc_axial_stiffness"]) == 800000.0, "values the file leaves out keep the default"

    with zipfile.ZipFile(baked) as z:
        page = z.read("documentation/calibration.html").decode()
        names = set(z.namelist())
        assert set(zipfile.ZipFile(fmu_path).namelist()) <= names
    assert str(calibrated.resolve()) in page and "tissue_viscoelasticity" in page and "subject17_sweep.csv" in page

    # No start value set by the importer: the baked FMU runs the calibrated subject.
    run = simulate(baked)
    reference = simulate(fmu_path, AS_VARIABLES)
    default = simulate(fmu_path)
    assert abs(run["total_mass"][0] - 88.0) < 1e-9
    for name in OUTPUTS:
        assert np.array_equal(run[name], reference[name]), name
    assert abs(run["L5S1_Fc"][0] - default["L5S1_Fc"][0]) > 10.0, "the calibrated subject differs from the default"


SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    version="1.0" name="CalibratedOccupant">
  <ssd:System name="rig">
    <ssd:Elements>
      <ssd:Component name="occupant" type="application/x-fmu-sharedlibrary" source="resources/SeatedHuman.fmu">
        <ssd:Connectors>
          <ssd:Connector name="seat_az" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="L5S1_Fc" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/calibrated.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
"""


def test_calibrate_writes_an_ssv_that_an_ssp_binds(cli, fmu_path, tmp_path):
    # the small FRF dataset of the repository (frequency domain only), with one body effect
    # of the library tried: what is checked here is the SSV of a calibration result with an
    # extension in it, not the search over the whole library (tests/calibration_iso2631_5.rs)
    out = tmp_path / "out"
    run_cli(cli, "calibrate", str(ROOT / "docs" / "data" / "iso2631-5"), "--out", str(out), "--quiet",
            "--effects", "support_contact")
    check_ssv_binds(out, fmu_path, tmp_path)


def check_ssv_binds(out, fmu_path, tmp_path):
    """The calibrated.ssv in `out` bound in an SSP: read by fmpy.ssp, names as in the
    modelDescription, values those of calibrated.json, and the SSP run equals the FMU run."""
    from fmpy import extract, read_model_description
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd
    from fmpy.ssp.simulation import add_path, do_step, free_fmu, get_value, instantiate_fmu

    ssv = out / "calibrated.ssv"
    assert ssv.is_file()
    parameters = json.loads((out / "calibrated.json").read_text())["parameters"]

    ssp = tmp_path / "CalibratedOccupant.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.writestr("SystemStructure.ssd", SSD)
        z.write(fmu_path, "resources/SeatedHuman.fmu")
        z.write(ssv, "resources/calibrated.ssv")
    ssd = read_ssd(str(ssp))  # validates the SSD, and the .ssv against SSP 1.0
    component = ssd.system.elements[0]
    values = {p.name: p for p in component.parameterBindings[0].parameterValues[0].parameters}
    md = read_model_description(fmu_path)
    declared = {v.name for v in md.modelVariables if v.causality == "parameter" and v.name != "parameter_file"}
    assert set(values) == declared
    assert float(values["body_mass"].value) == parameters["body_mass_kg"]
    assert float(values["pelvis_seat_axial_stiffness"].value) == parameters["stiffness"]["pelvis_seat_axial_n_per_m"]

    # fmpy.ssp applies a parameter set with component-prefixed names; its set_value reads a
    # Boolean's text as True, so Booleans go in as 0/1.
    prefixed = ParameterSet(name="calibrated")
    start_values = {}
    for p in values.values():
        value = (1.0 if p.value == "true" else 0.0) if p.type == "Boolean" else p.value
        q = Parameter(name=f"occupant.{p.name}")
        q.type, q.value = p.type, value
        prefixed.parameters.append(q)
        start_values[p.name] = {"Real": float, "Integer": int}.get(p.type, lambda v: v == "true")(p.value)
    add_path(ssd.system)
    unzipdir = extract(str(ssp))
    occupant = find_components(ssd.system)[0]
    instantiate_fmu(occupant, unzipdir, 0.0, STOP, prefixed)
    signal = seat_signal()
    seat = next(c for c in occupant.connectors if c.name == "seat_az")
    force = next(c for c in occupant.connectors if c.name == "L5S1_Fc")
    ssp_force = []
    for k in range(len(signal) - 1):
        seat.value = signal["seat_az"][k]
        do_step(occupant, k * STEP, STEP)
        ssp_force.append(force.value)
    assert get_value(occupant, "body_mass") == parameters["body_mass_kg"]
    free_fmu(occupant)
    reference = simulate(fmu_path, start_values)
    assert np.allclose(ssp_force, reference["L5S1_Fc"][1:], rtol=1e-9, atol=1e-6)
