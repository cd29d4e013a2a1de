"""The packaged FMUs and the SSP in OMSimulator (OpenModelica's FMI/SSP simulator), compared
with fmpy / fmpy.ssp and with the Rust master (tests/coupling_fmi_rs.rs, through fmi-rs).

OMSimulator is found through the environment variable OMSIMULATOR (its command-line
executable); without it the OMSimulator tests skip with a message. The schema test of the
SSD runs always, against the SSP 1.0 schemas in fmu-tests/schema/ssp1/ (and, when
OMSIMULATOR is set, also against the schemas OMSimulator ships beside its executable).

How the three masters differ and why the tolerances below are what they are:
docs/coupling.md, "OMSimulator, fmpy.ssp and the Rust master".
"""

import os
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT
from test_coupling import FROM_VEHICLE, SSP_NAME, rust_csv, sibling, ssp_master

SCHEMAS = ROOT / "fmu-tests" / "schema" / "ssp1"
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
STEP = 1e-3
RIDE = 5.0
# The comparison window of the acceptance: after the road's fade-in (5 m at 15 m/s) and the
# start, to the end of the ride.
WINDOW = (1.0, 5.0)
FMUS = ["SeatedHuman", "SeatVehicle", "SagittalSpine", "SemiSupineHuman", "StandingHuman", "SuspendedDriver"]


@pytest.fixture(scope="module")
def omsimulator():
    exe = os.environ.get("OMSIMULATOR")
    if not exe:
        pytest.skip("OMSIMULATOR is not set (the path of OMSimulator's command-line executable): OMSimulator tests skipped")
    if not Path(exe).is_file():
        pytest.fail(f"OMSIMULATOR={exe} is not a file")
    if os.environ.get("SEATED_HUMAN_UNDER_VALGRIND"):
        # scripts/memcheck.py: OMSimulator runs in a child process valgrind does not trace,
        # and the 5 s fmpy.ssp ride ran in the plain pytest run already
        pytest.skip("OMSimulator comparisons are not repeated under valgrind")
    return exe


def run_omsimulator(exe, model, work, stop, step=STEP):
    """Run `model` (an .fmu or .ssp) in OMSimulator with a fixed communication step, one
    result row per step; returns (log text, {signal: column}) with the columns keyed by the
    signal name without the model/system prefix (component.variable for an SSP)."""
    work.mkdir(parents=True, exist_ok=True)
    result = work / "result.csv"
    args = [exe, str(model), f"--stopTime={stop}", f"--stepSize={step}", f"--intervals={int(round(stop / step))}",
            f"--resultFile={result}", f"--tempDir={work / 'tmp'}"]
    done = subprocess.run(args, capture_output=True, text=True, timeout=300, cwd=work)
    log = done.stdout + done.stderr
    if done.returncode != 0 or not result.is_file():
        pytest.fail(f"OMSimulator failed ({done.returncode}) on {model}:\n{log}")
    data = np.genfromtxt(result, delimiter=",", names=True, deletechars="", dtype=float)
    return log, data


def last_row_per_time(data, step):
    """OMSimulator writes two rows at each communication point (outputs after doStep, then
    again after the inputs were updated from the connections): keep the last one of each
    time, indexed by the step number."""
    time = data["time"]
    k = np.rint(time / step).astype(int)
    keep = np.append(k[1:] != k[:-1], True)
    return k[keep], data[keep]


def column(data, name):
    """The OMSimulator column whose signal name ends with `name` (model and system prefix off)."""
    matches = [n for n in data.dtype.names if n == name or n.endswith("." + name)]
    assert len(matches) == 1, f"{name}: columns {matches} of {data.dtype.names}"
    return data[matches[0]]


def rel_rms_window(a, reference, time, window=WINDOW):
    """r.m.s. of the difference over the window, relative to the dynamic r.m.s. of the
    reference there (its mean removed)."""
    m = (time >= window[0] - 1e-9) & (time <= window[1] + 1e-9)
    a, reference = np.asarray(a)[m], np.asarray(reference)[m]
    return float(np.sqrt(np.mean((a - reference) ** 2)) / np.std(reference))


def test_ssd_is_valid_against_the_ssp_1_0_schemas(fmu_path):
    """The SSD and its inline parameter sets validate against the SSP 1.0 schemas; the only
    vendor content is OMSimulator's annotation, as the last child of the system."""
    from lxml import etree

    with zipfile.ZipFile(sibling(fmu_path, SSP_NAME)) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    ssd = etree.XMLSchema(etree.parse(str(SCHEMAS / "SystemStructureDescription.xsd")))
    assert ssd.validate(root), str(ssd.error_log)
    ssv = etree.XMLSchema(etree.parse(str(SCHEMAS / "SystemStructureParameterValues.xsd")))
    sets = root.findall(f".//{{{SSV_NS}}}ParameterSet")
    assert len(sets) == 2
    for s in sets:
        assert ssv.validate(etree.ElementTree(s)), str(ssv.error_log)
    system = root.find(f"{{{SSD_NS}}}System")
    assert system[-1].tag == f"{{{SSD_NS}}}Annotations"
    assert [a.get("type") for a in system[-1]] == ["org.openmodelica"]


def test_ssd_is_valid_against_the_schemas_omsimulator_ships(fmu_path, omsimulator):
    from lxml import etree

    schemas = Path(omsimulator).resolve().parent / "schema" / "ssp"
    if not (schemas / "SystemStructureDescription.xsd").is_file():
        pytest.skip(f"no schema/ssp/ beside {omsimulator}")
    with zipfile.ZipFile(sibling(fmu_path, SSP_NAME)) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    schema = etree.XMLSchema(etree.parse(str(schemas / "SystemStructureDescription.xsd")))
    assert schema.validate(root), str(schema.error_log)


def assert_clean_log(log, what):
    """OMSimulator's log of a clean run: no error, no warning (it prints "info: N warnings"
    / "N errors" summaries only when there were some), no algebraic loop."""
    for marker in ("error:", "warning:", "Alg. loop", "deprecated"):
        assert marker not in log, f"{what}: OMSimulator printed {marker!r}:\n{log}"


@pytest.mark.parametrize("model_identifier", FMUS)
def test_each_fmu_in_omsimulator_matches_fmpy(fmu_path, omsimulator, model_identifier, tmp_path):
    """Each FMU alone, inputs at their start values, 0.5 s at 1 ms: OMSimulator's rows equal
    fmpy's simulate_fmu at every communication point to round-off (1e-9 of the output's
    largest magnitude, at least 1): both call fmi2DoStep with the same inputs, so any
    difference would be the FMU behaving differently under another importer."""
    from fmpy import read_model_description, simulate_fmu

    path = sibling(fmu_path, f"{model_identifier}.fmu")
    stop = 0.5
    log, data = run_omsimulator(omsimulator, path, tmp_path, stop)
    assert_clean_log(log, model_identifier)
    k, rows = last_row_per_time(data, STEP)
    assert k[-1] == int(round(stop / STEP))
    outputs = [v.name for v in read_model_description(path).modelVariables if v.causality == "output"]
    reference = simulate_fmu(path, stop_time=stop, step_size=STEP, output_interval=STEP, output=outputs)
    kr = np.rint(reference["time"] / STEP).astype(int)
    common, ia, ib = np.intersect1d(k, kr, return_indices=True)
    assert len(common) >= len(kr) - 1
    worst = 0.0
    for name in outputs:
        ours, theirs = column(rows, name)[ia], reference[name][ib]
        scale = max(1.0, float(np.max(np.abs(theirs))))
        worst = max(worst, float(np.max(np.abs(ours - theirs))) / scale)
        assert np.max(np.abs(ours - theirs)) <= 1e-9 * scale, f"{model_identifier}.{name}"
    print(f"{model_identifier}: {len(outputs)} outputs, OMSimulator vs fmpy largest difference {worst:.1e} of the magnitude")


RIDE_RECORDED = ["L5S1_Fc", "seat_Fz", "feet_Fz", "seat_az", "floor_az", "road_front_z"]


@pytest.fixture(scope="module")
def omsimulator_ride(fmu_path, omsimulator, tmp_path_factory):
    log, data = run_omsimulator(omsimulator, sibling(fmu_path, SSP_NAME), tmp_path_factory.mktemp("oms-ssp"), RIDE)
    return log, data


def test_ssp_runs_in_omsimulator_unmodified(omsimulator_ride):
    log, data = omsimulator_ride
    assert_clean_log(log, SSP_NAME)
    k, _ = last_row_per_time(data, STEP)
    assert k[-1] == int(round(RIDE / STEP)) and len(k) == int(round(RIDE / STEP)) + 1


def omsimulator_signals(data, names):
    """Per communication point: the first row (outputs right after fmi2DoStep, what the
    Rust and fmpy masters record) of each signal, keyed by step number. The stop time has
    one row only, written after the inputs were updated (feet_F* then differ by their
    direct feedthrough): it is left out."""
    time = data["time"]
    k = np.rint(time / STEP).astype(int)
    first = np.insert(k[1:] != k[:-1], 0, True)
    first[-1] = first[-1] and k[-1] == 0
    rows = data[first]
    return k[first], {n: rows[f"SeatedHumanInVehicle.SeatedHumanInVehicle.{'vehicle' if n in FROM_VEHICLE else 'human'}.{n}"] for n in names}


def test_omsimulator_equals_fmpy_ssp_with_its_exchange_order(fmu_path, omsimulator_ride):
    """fmpy.ssp stepping the archive with OMSimulator's exchange order (connections
    updated in dependency order, see test_coupling.ssp_master) reproduces OMSimulator's ride: 1e-8 of the
    dynamic r.m.s. over 1–5 s and over 0–1 s (measured ≤ 1e-10: the same calls in the same
    order, round-off of the CSV's 12 digits; no start transient, both start from
    equilibrium)."""
    k, oms = omsimulator_signals(omsimulator_ride[1], RIDE_RECORDED)
    ssp = ssp_master(sibling(fmu_path, SSP_NAME), stop=RIDE, recorded=RIDE_RECORDED, sorted_exchange=True)
    time = k * STEP
    for name in RIDE_RECORDED:
        late = rel_rms_window(oms[name], ssp[name][k], time)
        start = rel_rms_window(oms[name], ssp[name][k], time, (0.0, 1.0))
        print(f"{name}: OMSimulator vs fmpy.ssp (OMSimulator's order) {late:.1e} over 1-5 s, {start:.1e} over 0-1 s")
        assert late < 1e-8 and start < 1e-8, name


def test_omsimulator_agrees_with_the_rust_master(omsimulator_ride):
    """The Rust master (tests/coupling_fmi_rs.rs, 5 s) reads the occupant's forces right
    after fmi2DoStep, before the new accelerations are set; OMSimulator re-reads them after
    (feet_F* depend directly on floor_az). That changes the coupling by a fraction of its
    O(h) error (1.3 % on L5S1_Fc at 1 ms against the monolithic reference): measured 3e-4
    of the dynamic r.m.s. over 1–5 s on L5S1_Fc, seat_Fz, feet_Fz. Tolerance 1e-3 (0.1 %),
    and 1e-3 of the static force in the first second (no start transient)."""
    k, oms = omsimulator_signals(omsimulator_ride[1], RIDE_RECORDED)
    rust = rust_csv("fmi_rs_master.csv")
    kr = np.rint(rust["time"] / STEP).astype(int)
    assert kr[-1] >= int(round(RIDE / STEP)), "the Rust master's ride is shorter than 5 s"
    time = k * STEP
    for name in ["L5S1_Fc", "seat_Fz", "feet_Fz", "seat_az", "floor_az"]:
        reference = rust[name][k]
        late = rel_rms_window(oms[name], reference, time)
        early = float(np.max(np.abs(oms[name] - reference)[time <= 1.0]))
        print(f"{name}: OMSimulator vs Rust master {late:.1e} of the dynamic r.m.s. over 1-5 s; largest difference in 0-1 s {early:.2e}")
        assert late < 1e-3, name
        if name in ("L5S1_Fc", "seat_Fz", "feet_Fz"):
            assert early < 1e-3 * abs(reference[0]), name
