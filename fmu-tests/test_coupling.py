"""Two-way coupled co-simulation of SeatedHuman (occupant) and SeatVehicle (seat, cab,
half-car on an ISO 8608 road), run three ways with the same master scheme — outputs at the
end of each step, exchanged by name (Jacobi), initial connection values = the outputs
after initialization:

1. the fmpy master of sweep/cosim_master.py over two FMU2Slave instances, wired by the
   connection table connections/seated_human_in_vehicle.csv (the Rust master's);
2. the SSP archive SeatedHumanInVehicle.ssp (written by `cargo xtask fmu`) read and
   stepped with fmpy.ssp (its SSD reader validates against the SSP 1.0 schema; its
   do_step helper sets inputs, steps and reads outputs of each component);
3. the Rust master through fmi-rs (tests/coupling_fmi_rs.rs), whose trajectory and the
   monolithic reference it writes to $CARGO_TARGET_DIR/tmp/coupling/.

fmpy 0.3.32's own simulate_ssp is also run on the archive; see test_simulate_ssp_as_is for
what it does differently.
"""

import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path

import sys

import numpy as np
import pytest

from conftest import ROOT, target_dirs

sys.path.insert(0, str(ROOT / "sweep"))
import cosim_master  # noqa: E402
from cosim_master import Slave, read_connections  # noqa: E402

RECORDED = ["seat_az", "floor_az", "seat_ax", "seat_Fz", "feet_Fz", "L5S1_Fc", "L5S1_Fs", "head_az"]
FROM_VEHICLE = {"seat_az", "floor_az", "seat_ax", "road_front_z", "seat_deflection"}
STEP = 1e-3
STOP = 3.0
SSP_NAME = "SeatedHumanInVehicle.ssp"


def sibling(fmu_path, name):
    path = Path(fmu_path).with_name(name)
    if not path.is_file():
        pytest.fail(f"{path} does not exist: build it with `cargo xtask fmu`")
    return str(path)


def rust_csv(name):
    for d in target_dirs():
        p = d / "tmp" / "coupling" / name
        if p.is_file():
            return np.genfromtxt(p, delimiter=",", names=True)
    pytest.fail(f"tmp/coupling/{name} not found: run `cargo test --test coupling_fmi_rs` first (`cargo xtask test` does)")


def rel_rms(a, reference):
    a, reference = np.asarray(a), np.asarray(reference)
    n = min(len(a), len(reference))
    a, reference = a[:n], reference[:n]
    return float(np.sqrt(np.sum((a - reference) ** 2) / np.sum((reference - reference.mean()) ** 2)))


def fmpy_master(human_path, vehicle_path, step=STEP, stop=STOP):
    """The two FMUs through fmpy under sweep/cosim_master.py, wired by the repository's
    connection table."""
    human, vehicle = Slave(human_path, "human"), Slave(vehicle_path, "vehicle")
    human.fmu.setBoolean([human.vr["feet_on_seat"]], [False])
    vehicle.fmu.setBoolean([vehicle.vr["feet_on_seat"]], [False])
    cosim_master.initialize_levelled(human, vehicle, stop)
    recorded = [("vehicle" if n in FROM_VEHICLE else "human", n) for n in RECORDED]
    columns = cosim_master.run({"human": human, "vehicle": vehicle}, read_connections(), step, stop, recorded)
    for s in (human, vehicle):
        s.fmu.terminate()
        s.fmu.freeInstance()
    return dict(zip(RECORDED, columns))


def component_parameter_set(ssd):
    """The SSD's inline parameter bindings as one fmpy ParameterSet with component-prefixed
    names (what fmpy.ssp.simulation.set_parameters expects). fmpy 0.3.32's set_value turns
    any Boolean given as text into True ("false" != 0.0), so Booleans go in as 0.0 / 1.0."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    out = ParameterSet(name="bindings")
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    value = p.value
                    if p.type == "Boolean":
                        value = 1.0 if str(value).lower() in ("true", "1") else 0.0
                    q = Parameter(name=f"{component.name}.{p.name}")
                    q.type, q.value = p.type, value
                    out.parameters.append(q)
    return out


def ssp_master(ssp_path, step=STEP, stop=STOP, recorded=RECORDED, sorted_exchange=False):
    """The archive stepped with fmpy.ssp: initial connection values = the outputs after
    initialization, one row at the end of each step with the outputs read right after
    doStep. With `sorted_exchange`, the connections are updated in dependency order as
    OMSimulator's master does (docs/coupling.md): the vehicle's accelerations (no direct
    feedthrough) are set on the occupant first, then the occupant's forces, re-read with
    those inputs (feet_F* depend directly on floor_az), go to the vehicle; otherwise all
    at once (Jacobi, the scheme of the other masters here)."""
    from fmpy import extract
    from fmpy.ssp.ssd import read_ssd, find_components, get_connections
    from fmpy.ssp.simulation import add_path, instantiate_fmu, do_step, get_value, set_value, free_fmu

    ssd = read_ssd(ssp_path)  # validates against the SSP 1.0 schema
    add_path(ssd.system)
    components = {c.name: c for c in find_components(ssd.system)}
    connections = get_connections(ssd.system)
    unzipdir = extract(ssp_path)
    parameters = component_parameter_set(ssd)
    for c in components.values():
        instantiate_fmu(c, unzipdir, 0.0, stop, parameters)
    # initial connection values: the outputs after initialization
    for c in components.values():
        for connector in c.connectors:
            connector.value = get_value(c, connector.name)
    for start, end in connections:
        end.value = start.value

    def value(name):
        component = components["vehicle" if name in FROM_VEHICLE else "human"]
        return next(x.value for x in component.connectors if x.name == name and x.kind == "output")

    def exchange(source):
        for start, end in connections:
            if start.parent.name == source:
                end.value = start.value

    human = components["human"]
    rows = [[value(n) for n in recorded]]
    n = int(round(stop / step))
    for k in range(n):
        for c in components.values():
            do_step(c, k * step, step)
        rows.append([value(n) for n in recorded])
        exchange("vehicle")
        if sorted_exchange:
            for connector in human.connectors:
                if connector.kind == "input":
                    set_value(human, connector.name, connector.value)
                else:
                    connector.value = get_value(human, connector.name)
        exchange("human")
    for c in components.values():
        free_fmu(c)
    return {name: np.array([r[i] for r in rows]) for i, name in enumerate(recorded)}


@pytest.fixture(scope="module")
def fmpy_run(fmu_path):
    return fmpy_master(fmu_path, sibling(fmu_path, "SeatVehicle.fmu"))


@pytest.fixture(scope="module")
def ssp_run(fmu_path):
    return ssp_master(sibling(fmu_path, SSP_NAME))


ACCELERATIONS = ["seat_ax", "seat_az", "floor_ax", "floor_az"]
FORCES = ["seat_Fx", "seat_Fz", "feet_Fx", "feet_Fz"]


def test_ssp_archive_layout(fmu_path):
    path = sibling(fmu_path, SSP_NAME)
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    components = root.findall("ssd:System/ssd:Elements/ssd:Component", ns)
    assert {c.get("name") for c in components} == {"human", "vehicle"}
    for c in components:
        assert c.get("type") == "application/x-fmu-sharedlibrary"
        assert c.get("source") in names
    connections = root.findall("ssd:System/ssd:Connections/ssd:Connection", ns)
    assert len(connections) == 8
    for c in connections:
        assert c.get("startConnector") == c.get("endConnector"), "connected by name"
    ends = {(c.get("endElement"), c.get("endConnector")) for c in connections}
    assert ends == {("human", n) for n in ACCELERATIONS} | {("vehicle", n) for n in FORCES}
    # the SSD's connections are the repository's connection table, in its order
    table = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector")) for c in connections]
    assert table == read_connections()


def test_fmpy_master_matches_the_rust_master(fmpy_run):
    rust = rust_csv("fmi_rs_master.csv")
    for name in RECORDED:
        e = rel_rms(fmpy_run[name], rust[name])
        print(f"{name}: fmpy master vs fmi-rs master {e:.1e}")
        assert e < 1e-9, name


def test_ssp_master_matches_the_fmpy_master(fmpy_run, ssp_run):
    for name in RECORDED:
        e = rel_rms(ssp_run[name], fmpy_run[name])
        print(f"{name}: fmpy.ssp master vs fmpy master {e:.1e}")
        assert e < 1e-9, name


def test_coupling_error_against_the_monolithic_reference(fmpy_run):
    reference = rust_csv("monolithic_reference.csv")
    for name in RECORDED:
        e = rel_rms(fmpy_run[name], reference[name])
        print(f"{name}: fmpy master (1 ms) vs monolithic reference {e:.2e}")
        assert e < 0.03, name


def test_simulate_ssp_as_is(fmu_path, fmpy_run):
    """fmpy 0.3.32 simulate_ssp: starts every connector at 0.0 (so the vehicle feels no
    occupant for the first step and the human no seat motion — a one-step 570 N unloading
    of the seat), ignores the SSD's parameter bindings unless given a parameter_set, and
    stamps each row with the time at the start of the step while the values are those at
    its end; `time += step_size` may run one step past stop_time. With the bindings passed
    in, it runs the archive; the zero start shows as a
    transient that decays with the seat's damping."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    path = sibling(fmu_path, SSP_NAME)
    result = simulate_ssp(path, stop_time=STOP, step_size=STEP,
                          parameter_set=component_parameter_set(read_ssd(path)))
    n = len(fmpy_run["seat_az"]) - 1
    # `while time < stop_time` with time += step_size: roundoff may add one step
    assert len(result) in (n, n + 1)
    result = result[:n]
    for name in ["seat_az", "L5S1_Fc"]:
        component = "vehicle" if name in FROM_VEHICLE else "human"
        ours = fmpy_run[name][1:]  # values at the end of each step
        theirs = result[f"{component}.{name}"]
        assert np.all(np.isfinite(theirs))
        whole = rel_rms(theirs, ours)
        late = rel_rms(theirs[n // 2:], ours[n // 2:])
        print(f"simulate_ssp {name} vs the master with initialised connections: {whole:.2e} overall, {late:.2e} in the second half")
        assert late < 0.5 * whole or late < 1e-3, "the start-up transient should decay"
