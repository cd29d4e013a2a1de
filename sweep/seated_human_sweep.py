"""Parameter sweeps of the occupant in the vehicle on Dask: SeatedHuman.fmu + SeatVehicle.fmu
coupled through fmpy, one case per task, one tidy results table and plots.

    python sweep/seated_human_sweep.py --k 7000:24000:1000 --c 980 --road-class 3 \\
        --speed 15 --duration 30 --out results/sweep.parquet --plots results/

Runs on an embedded dask.distributed LocalCluster by default (one single-threaded worker
process per core), on an existing cluster with --scheduler tcp://HOST:8786, or without Dask
with --serial. Every FMU parameter can be swept: --k/--c/--road-class/--speed/--mass/
--height/--posture are short names; --set NAME=V1,V2,... sweeps any other parameter of
either FMU (looked up in their modelDescription.xml; prefix `human.` or `vehicle.` when
both have it). The grid is the full factorial of all given values.

Each case is the co-simulation master of cosim_master.py (the scheme of the library's
master: fixed step, outputs exchanged by name at the end of each step through the
connection table connections/seated_human_in_vehicle.csv, initial connection values = the
outputs after initialization; the vehicle levelled for the occupant's static seat and feet
forces, feet on the cab floor) over `duration` seconds; the first `settle` seconds (road fade-in) are
dropped and the rest is assessed by the project's Rust implementation, `seated-human
assess` (ISO 2631-1 Wk/Wd weighted r.m.s., VDV, A(8), ISO 2631-5 dose from the seat
acceleration and from the model's L5/S1 force). With the same settings the rows equal
those of the Rust `seated-human sweep` (fmu-tests/test_sweep.py).

On a remote cluster the workers must see the same FMU and CLI paths (shared file system
or the same installation) and have fmpy installed.
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
import cosim_master  # noqa: E402
from cosim_master import Slave, read_connections  # noqa: E402

HUMAN_RECORDED = ["L3L4_Fc", "L4L5_Fc", "L5S1_Fc", "L5S1_Fs", "head_ax", "head_az", "torso_az", "pelvis_az"]
VEHICLE_RECORDED = ["seat_ax", "seat_az"]
DISCS = ["L3L4", "L4L5", "L5S1"]
SHORT_NAMES = {
    "k": "vehicle.seat_stiffness",
    "c": "vehicle.seat_damping",
    "road_class": "vehicle.road_class",
    "speed": "vehicle.speed",
    "mass": "human.body_mass",
    "height": "human.body_height",
    "posture": "human.posture",
}
POSTURES = {"standard": 1, "bent-forward": 2, "relaxed": 3}
#: Result columns shared with the Rust `seated-human sweep` table.
RUST_COLUMNS = ["seat_awz", "seat_awx", "head_awz", "head_awx", "torso_awz", "pelvis_awz", "seat_vdv_z", "a8",
                "l5s1_fc_dynamic_rms", "dz_seat", "dz_l5s1", "r_l5s1"]


# ---------------------------------------------------------------------------------------
# Locating the FMUs and the CLI
# ---------------------------------------------------------------------------------------
def target_dirs():
    dirs = []
    if os.environ.get("CARGO_TARGET_DIR"):
        d = Path(os.environ["CARGO_TARGET_DIR"])
        dirs.append(d if d.is_absolute() else ROOT / d)
    dirs.append(ROOT / "target")
    return dirs


def find_fmu_dir(given=None):
    """The folder holding SeatedHuman.fmu and SeatVehicle.fmu (`cargo xtask fmu`)."""
    candidates = [Path(given)] if given else [d / "fmu" for d in target_dirs()]
    for d in candidates:
        if (d / "SeatedHuman.fmu").is_file() and (d / "SeatVehicle.fmu").is_file():
            return str(d.resolve())
    raise SystemExit(f"SeatedHuman.fmu and SeatVehicle.fmu not found in {', '.join(map(str, candidates))}: run `cargo xtask fmu`")


def find_cli(given=None):
    """The `seated-human` command-line tool (its `assess` subcommand does the assessment)."""
    if given:
        return str(Path(given).resolve())
    if os.environ.get("SEATED_HUMAN_CLI"):
        return os.environ["SEATED_HUMAN_CLI"]
    for d in target_dirs():
        for profile in ("release", "debug"):
            p = d / profile / "seated-human"
            if p.is_file():
                return str(p)
    found = shutil.which("seated-human")
    if found:
        return found
    raise SystemExit("seated-human CLI not found: cargo build --release --bin seated-human, or --cli PATH")


def fmu_parameters(path):
    """Names and types of the FMU's parameters, from its modelDescription.xml."""
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    out = {}
    for v in root.iter("ScalarVariable"):
        if v.get("causality") == "parameter":
            kind = next(iter(v)).tag
            out[v.get("name")] = kind
    return out


def qualify(name, fmu_dir):
    """`human.X` / `vehicle.X` for a parameter name of either FMU."""
    name = SHORT_NAMES.get(name, name)
    human = fmu_parameters(Path(fmu_dir) / "SeatedHuman.fmu")
    vehicle = fmu_parameters(Path(fmu_dir) / "SeatVehicle.fmu")
    if "." in name:
        side, bare = name.split(".", 1)
        known = {"human": human, "vehicle": vehicle}.get(side)
        if known is None or bare not in known:
            raise SystemExit(f"unknown parameter {name}")
        return name
    owners = [side for side, known in (("human", human), ("vehicle", vehicle)) if name in known]
    if len(owners) != 1:
        raise SystemExit(f"parameter {name}: {'in both FMUs, prefix human. or vehicle.' if owners else 'in neither FMU'}")
    return f"{owners[0]}.{name}"


# ---------------------------------------------------------------------------------------
# The grid
# ---------------------------------------------------------------------------------------
def parse_values(text):
    """`7000:24000:1000` (inclusive range), `a,b,c`, or posture names."""
    values = []
    for part in text.split(","):
        part = part.strip()
        if part in POSTURES:
            values.append(POSTURES[part])
        elif part.count(":") == 2:
            start, stop, step = (float(x) for x in part.split(":"))
            values.extend(float(v) for v in np.arange(start, stop + 0.5 * step, step))
        else:
            values.append(float(part) if any(ch in part for ch in ".eE") else int(part))
    return values


def grid(axes):
    """Full factorial of {qualified name: [values]}: a list of {name: value} cases, the
    first axis varying fastest."""
    names = list(axes)
    cases = []
    for combination in itertools.product(*(axes[n] for n in reversed(names))):
        cases.append(dict(zip(reversed(names), combination)))
    return [{n: c[n] for n in names} for c in cases]


# ---------------------------------------------------------------------------------------
# One case
# ---------------------------------------------------------------------------------------
_EXTRACTED = {}


def _extracted(path):
    """Unzip each FMU once per worker process."""
    from fmpy import extract

    if path not in _EXTRACTED:
        _EXTRACTED[path] = extract(path)
    return _EXTRACTED[path]


def cosimulate(case, fmu_dir, step, duration):
    """The coupled run of one case: {signal: samples at t = 0, h, 2h, …} and the occupant's
    static L5/S1 compression (its value after initialization)."""
    fmu_dir = Path(fmu_dir)
    human_path, vehicle_path = str(fmu_dir / "SeatedHuman.fmu"), str(fmu_dir / "SeatVehicle.fmu")
    human = Slave(human_path, "human", _extracted(human_path))
    vehicle = Slave(vehicle_path, "vehicle", _extracted(vehicle_path))
    try:
        for s in (human, vehicle):
            s.fmu.setBoolean([s.vr["feet_on_seat"]], [False])
        for name, value in case.items():
            side, bare = name.split(".", 1)
            (human if side == "human" else vehicle).set_parameter(bare, value)
        cosim_master.initialize_levelled(human, vehicle, duration)
        recorded = [("human", n) for n in HUMAN_RECORDED] + [("vehicle", n) for n in VEHICLE_RECORDED]
        columns = cosim_master.run({"human": human, "vehicle": vehicle}, read_connections(), step, duration, recorded)
        record = dict(zip(HUMAN_RECORDED + VEHICLE_RECORDED, columns))
        for s in (human, vehicle):
            s.fmu.terminate()
    finally:
        for s in (human, vehicle):
            s.fmu.freeInstance()
    return record, float(record["L5S1_Fc"][0])


def assess(cli, signals, step, static_l5s1, workdir):
    """`seated-human assess` on the recorded signals (ISO 2631-1 / ISO 2631-5, JSON)."""
    path = Path(workdir) / "signals.csv"
    names = list(signals)
    n = len(signals[names[0]])
    table = np.column_stack([np.arange(n) * step] + [signals[k] for k in names])
    np.savetxt(path, table, delimiter=",", fmt="%.17g", header="time," + ",".join(names), comments="")
    args = [cli, "assess", "--input", str(path), "--weighting", "Wk,Wd", "--x", "seat_ax", "--z", "seat_az",
            "--spine", "seat_az", "--l5s1", "L5S1_Fc", "--l5s1-static", repr(static_l5s1)]
    result = subprocess.run(args, capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        raise RuntimeError(f"seated-human assess failed: {result.stderr}")
    return json.loads(result.stdout)


def run_case(case, fmu_dir, cli, step=1e-3, duration=30.0, settle=2.0):
    """One sweep point: co-simulate, drop the first `settle` seconds, assess. Returns one
    table row: the case's parameters, then the results (m/s², m/s^1.75, N, MPa)."""
    started = time.perf_counter()
    record, static_l5s1 = cosimulate(case, fmu_dir, step, duration)
    skip = int(round(settle / step))
    tail = {name: values[skip:] for name, values in record.items()}
    with tempfile.TemporaryDirectory(prefix="seated-human-sweep-") as workdir:
        a = assess(cli, tail, step, static_l5s1, workdir)
    signals = a["signals"]
    row = {name.split(".", 1)[1]: value for name, value in case.items()}
    row.update({
        "seat_awz": signals["seat_az"]["Wk"]["rms"],
        "seat_awx": signals["seat_ax"]["Wd"]["rms"],
        "head_awz": signals["head_az"]["Wk"]["rms"],
        "head_awx": signals["head_ax"]["Wd"]["rms"],
        "torso_awz": signals["torso_az"]["Wk"]["rms"],
        "pelvis_awz": signals["pelvis_az"]["Wk"]["rms"],
        "seat_vdv_z": signals["seat_az"]["Wk"]["vdv"],
        "a8": a["vector_sum"]["a8"],
        "dz_seat": a["iso2631_5"]["dz"],
        "dz_l5s1": a["iso2631_5_l5s1"]["dz"],
        "r_l5s1": a["iso2631_5_l5s1"]["r"],
        "r_seat": a["iso2631_5"]["r"],
        "l5s1_fc_static": static_l5s1,
    })
    for disc in DISCS:
        force = tail[f"{disc}_Fc"]
        row[f"{disc.lower()}_fc_dynamic_rms"] = float(np.sqrt(np.mean((force - record[f"{disc}_Fc"][0]) ** 2)))
    row["l5s1_fs_dynamic_rms"] = float(np.sqrt(np.mean((tail["L5S1_Fs"] - record["L5S1_Fs"][0]) ** 2)))
    row["duration"] = duration
    row["step"] = step
    row["settle"] = settle
    row["wall_time_s"] = time.perf_counter() - started
    return row


# ---------------------------------------------------------------------------------------
# Running many
# ---------------------------------------------------------------------------------------
def _progress(total, quiet):
    from tqdm import tqdm

    return tqdm(total=total, desc="sweep", unit="case", disable=quiet, file=sys.stderr)


def run_serial(cases, fmu_dir, cli, quiet=False, **settings):
    """All cases in this process, in order, without Dask."""
    rows = []
    with _progress(len(cases), quiet) as bar:
        for case in cases:
            rows.append(run_case(case, fmu_dir, cli, **settings))
            bar.update()
    return rows


def run_dask(cases, fmu_dir, cli, scheduler=None, workers=None, quiet=False, **settings):
    """All cases as Dask tasks: on the cluster at `scheduler`, or on an embedded
    LocalCluster of `workers` single-threaded processes (default: one per core). Rows come
    back in the order of `cases`; progress is reported as tasks complete."""
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(run_case, cases, fmu_dir=fmu_dir, cli=cli, pure=False, **settings)
        with _progress(len(cases), quiet) as bar:
            for _ in as_completed(futures):
                bar.update()
        return client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def write_table(rows, path):
    """One tidy table, one row per case: Parquet (pyarrow) for .parquet, else CSV."""
    import pandas as pd

    frame = pd.DataFrame(rows)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".parquet":
        frame.to_parquet(path, engine="pyarrow", index=False)
    else:
        frame.to_csv(path, index=False)
    return frame


def plot(frame, folder):
    """PNG plots vs seat stiffness, one line per combination of the other swept
    parameters: like Gągorowski's figure 3, (a) Wk-weighted r.m.s. of head and seat (z) and
    Wd-weighted head x; (b) the dynamic r.m.s. of the L3/L4, L4/L5, L5/S1 compression; and
    the ISO 2631-5 dose D_z from L5/S1 and from the seat vs k."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    others = [c for c in ("seat_damping", "road_class", "speed", "body_mass", "body_height", "posture") if c in frame
              and frame[c].nunique() > 1]
    groups = list(frame.groupby(others)) if others else [((), frame)]

    def label(key):
        key = key if isinstance(key, tuple) else (key,)
        return ", ".join(f"{n}={v}" for n, v in zip(others, key))

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for key, g in groups:
        g = g.sort_values("seat_stiffness")
        k = g["seat_stiffness"] / 1e3
        suffix = f" ({label(key)})" if others else ""
        axes[0].plot(k, g["head_awz"], "o-", label="head z, Wk" + suffix)
        axes[0].plot(k, g["seat_awz"], "s--", label="seat z, Wk" + suffix)
        axes[0].plot(k, g["head_awx"], "^:", label="head x, Wd" + suffix)
        for disc, marker in zip(DISCS, "ovs"):
            axes[1].plot(k, g[f"{disc.lower()}_fc_dynamic_rms"], marker + "-", label=f"{disc} compression" + suffix)
    axes[0].set(xlabel="seat stiffness k [kN/m]", ylabel="weighted r.m.s. [m/s²]", title="(a) weighted r.m.s. acceleration")
    axes[1].set(xlabel="seat stiffness k [kN/m]", ylabel="dynamic r.m.s. [N]", title="(b) disc compression force")
    for ax in axes:
        ax.grid(True, alpha=0.4)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(folder / "weighted_rms_vs_k.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for key, g in groups:
        g = g.sort_values("seat_stiffness")
        k = g["seat_stiffness"] / 1e3
        suffix = f" ({label(key)})" if others else ""
        ax.plot(k, g["dz_l5s1"], "o-", label="from the model's L5/S1 force" + suffix)
        ax.plot(k, g["dz_seat"], "s--", label="from the seat acceleration (ISO 2631-5)" + suffix)
    ax.set(xlabel="seat stiffness k [kN/m]", ylabel="D_z [m/s²]", title="ISO 2631-5 dose D_z vs seat stiffness")
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(folder / "l5s1_dose_vs_k.png", dpi=120)
    plt.close(fig)
    return [folder / "weighted_rms_vs_k.png", folder / "l5s1_dose_vs_k.png"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--k", default="7000:24000:1000", help="seat stiffness [N/m] (Gągorowski: 7–24 kN/m)")
    parser.add_argument("--c", default="980", help="seat damping [N·s/m]")
    parser.add_argument("--road-class", default="3", help="ISO 8608 class 1 (A) … 5 (E)")
    parser.add_argument("--speed", default="15", help="speed [m/s]")
    parser.add_argument("--mass", default="85", help="body mass [kg]")
    parser.add_argument("--height", default="1.76", help="body height [m]")
    parser.add_argument("--posture", default="standard", help="standard, bent-forward, relaxed")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=V1,V2",
                        help="sweep any other FMU parameter (repeatable)")
    parser.add_argument("--duration", type=float, default=30.0, help="simulated time per case [s]")
    parser.add_argument("--settle", type=float, default=2.0, help="initial time left out of the assessment [s]")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    parser.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--fmu-dir", help="folder with SeatedHuman.fmu and SeatVehicle.fmu (default: <target>/fmu)")
    parser.add_argument("--cli", help="the seated-human command-line tool (default: $SEATED_HUMAN_CLI, <target>/release)")
    parser.add_argument("--out", default="sweep-results/sweep.parquet", help="results table (.parquet or .csv)")
    parser.add_argument("--plots", help="folder for the PNG plots (default: beside --out)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)

    fmu_dir = find_fmu_dir(args.fmu_dir)
    cli = find_cli(args.cli)
    axes = {}
    for short in ("k", "c", "road_class", "speed", "mass", "height", "posture"):
        axes[qualify(short, fmu_dir)] = parse_values(getattr(args, short))
    for item in args.set:
        name, _, values = item.partition("=")
        if not values:
            parser.error(f"--set {item}: expected NAME=V1,V2")
        axes[qualify(name.strip(), fmu_dir)] = parse_values(values)
    cases = grid(axes)
    settings = dict(step=args.step, duration=args.duration, settle=args.settle)
    started = time.perf_counter()
    if args.serial:
        rows = run_serial(cases, fmu_dir, cli, quiet=args.quiet, **settings)
    else:
        rows = run_dask(cases, fmu_dir, cli, scheduler=args.scheduler, workers=args.workers, quiet=args.quiet, **settings)
    frame = write_table(rows, args.out)
    plots = plot(frame, args.plots or Path(args.out).parent)
    print(f"{len(rows)} cases in {time.perf_counter() - started:.1f} s → {args.out}; plots: {', '.join(map(str, plots))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
