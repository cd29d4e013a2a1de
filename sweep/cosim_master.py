"""The fmpy side of the library's co-simulation master (src/cosim/master.rs): FMUs wired by
a connection table of the repository (connections/*.csv, the files the Rust master and the
SSP archive of `cargo xtask fmu` read), stepped with the same fixed-step Jacobi scheme:

1. every connected input is set to its connection value (all values are those at t_n);
2. doStep(t_n, h) on every instance, in the order given;
3. the connected outputs are read; they are the connection values at t_{n+1}.

The initial connection values are the outputs after initialization (the instances as
handed over, out of initialization mode). Used by the Dask sweep (seated_human_sweep.py)
and the fmpy master of fmu-tests/test_coupling.py.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
HEADER = ["from_instance", "from_variable", "to_instance", "to_variable"]
#: SeatedHuman ("human") on the seat of SeatVehicle ("vehicle").
SEATED_HUMAN_IN_VEHICLE = ROOT / "connections" / "seated_human_in_vehicle.csv"


def read_connections(path=SEATED_HUMAN_IN_VEHICLE):
    """The table as (from_instance, from_variable, to_instance, to_variable) tuples; `#`
    lines are comments."""
    lines = [(i + 1, line.strip()) for i, line in enumerate(Path(path).read_text().splitlines())]
    lines = [(i, line) for i, line in lines if line and not line.startswith("#")]
    if not lines or [f.strip() for f in lines[0][1].split(",")] != HEADER:
        raise ValueError(f"{path}: expected the header {','.join(HEADER)}")
    connections = []
    for number, line in lines[1:]:
        fields = tuple(f.strip() for f in line.split(","))
        if len(fields) != 4 or not all(fields):
            raise ValueError(f"{path}, line {number}: expected four names, found {line}")
        connections.append(fields)
    return connections


class Slave:
    """One FMU instance through fmpy, its variables by name."""

    def __init__(self, path, name, unzip_directory=None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip_directory or extract(path),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.fmu.setReal([self.vr[n] for n in names], list(values))

    def set_parameter(self, name, value):
        kind, vr = self.types[name], [self.vr[name]]
        if kind == "Real":
            self.fmu.setReal(vr, [float(value)])
        elif kind in ("Integer", "Enumeration"):
            self.fmu.setInteger(vr, [int(value)])
        elif kind == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        else:
            raise ValueError(f"{name}: parameters of type {kind} are not swept")


def initialize_levelled(human, vehicle, stop):
    """Takes SeatedHuman (`human`) and SeatVehicle (`vehicle`), their parameters set, through
    initialization up to `stop` [s], the vehicle's seat levelled for the occupant's static
    seat and feet forces (read in initialization mode)."""
    for s in (human, vehicle):
        s.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        s.fmu.enterInitializationMode()
    vehicle.set(["seat_static_load", "feet_static_load"], human.get(["seat_Fz", "feet_Fz"]))
    for s in (human, vehicle):
        s.fmu.exitInitializationMode()


def _value_reference(instances, instance, variable):
    if instance not in instances:
        raise ValueError(f"no instance named {instance}")
    if variable not in instances[instance].vr:
        raise ValueError(f"instance {instance} has no variable {variable}")
    return instances[instance].vr[variable]


def _ports(instances, pairs):
    """{instance: ([value references], [indices])} of (instance, variable) pairs."""
    ports = {name: ([], []) for name in instances}
    for index, (instance, variable) in enumerate(pairs):
        ports[instance][0].append(_value_reference(instances, instance, variable))
        ports[instance][1].append(index)
    return {name: p for name, p in ports.items() if p[0]}


def run(instances, connections, step, stop, recorded):
    """Steps `instances` ({name: Slave}, initialized) wired by `connections` from t = 0 to
    `stop`; returns one array per (instance, variable) of `recorded`, sampled at every
    communication point (t = 0 included)."""
    inputs = _ports(instances, [(c[2], c[3]) for c in connections])
    outputs = _ports(instances, [(c[0], c[1]) for c in connections])
    reads = _ports(instances, recorded)
    values = [0.0] * len(connections)
    n = int(round(stop / step))
    columns = [np.empty(n + 1) for _ in recorded]

    def read_outputs():
        for name, (vrs, indices) in outputs.items():
            for k, v in zip(indices, instances[name].fmu.getReal(vrs)):
                values[k] = v

    def sample(i):
        for name, (vrs, indices) in reads.items():
            for c, v in zip(indices, instances[name].fmu.getReal(vrs)):
                columns[c][i] = v

    read_outputs()
    sample(0)
    for k in range(n):
        for name, (vrs, indices) in inputs.items():
            instances[name].fmu.setReal(vrs, [values[j] for j in indices])
        for s in instances.values():
            s.fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
        read_outputs()
        sample(k + 1)
    return columns
