"""The Dask sweep runner (sweep/seated_human_sweep.py): a small sweep on an embedded
LocalCluster equals the same cases run serially without Dask and the Rust `seated-human
sweep` (in-process co-simulation, same master scheme, same assessment) where their columns
overlap; the tidy table and the plots are written; and the trend of Gągorowski over its
stiffness range is checked on the Rust sweep."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "sweep"))
import seated_human_sweep as sweep  # noqa: E402

import os

# Under valgrind (scripts/memcheck.py) the in-process rides are ~50× slower: two stiffnesses
# and short rides there; the Dask cases run in worker processes, which valgrind does not
# trace, so the tests that need a cluster are skipped in that run.
UNDER_VALGRIND = bool(os.environ.get("SEATED_HUMAN_UNDER_VALGRIND"))
K = [7000.0, 24000.0] if UNDER_VALGRIND else [7000.0, 15000.0, 24000.0]
DURATION = 2.5 if UNDER_VALGRIND else 6.0
SETTLE = 2.0
STEP = 1e-3
needs_cluster = pytest.mark.skipif(UNDER_VALGRIND, reason="Dask workers are separate processes, not traced by valgrind")


@pytest.fixture(scope="module")
def fmu_dir(fmu_path):
    folder = Path(fmu_path).parent
    if not (folder / "SeatVehicle.fmu").is_file():
        pytest.fail(f"{folder}/SeatVehicle.fmu does not exist: build it with `cargo xtask fmu`")
    return str(folder)


@pytest.fixture(scope="module")
def cases(fmu_dir):
    axes = {sweep.qualify("k", fmu_dir): K, sweep.qualify("c", fmu_dir): [980.0],
            sweep.qualify("road_class", fmu_dir): [3], sweep.qualify("speed", fmu_dir): [15.0],
            sweep.qualify("mass", fmu_dir): [85.0], sweep.qualify("height", fmu_dir): [1.76],
            sweep.qualify("posture", fmu_dir): [1]}
    return sweep.grid(axes)


@pytest.fixture(scope="module")
def dask_rows(cases, fmu_dir, cli):
    return sweep.run_dask(cases, fmu_dir, cli, workers=2, quiet=True, step=STEP, duration=DURATION, settle=SETTLE)


@pytest.fixture(scope="module")
def serial_rows(cases, fmu_dir, cli):
    return sweep.run_serial(cases, fmu_dir, cli, quiet=True, step=STEP, duration=DURATION, settle=SETTLE)


def test_grid_is_the_full_factorial(fmu_dir):
    axes = {"vehicle.seat_stiffness": [1, 2, 3], "vehicle.road_class": [3, 4], "human.body_mass": [60, 90]}
    g = sweep.grid(axes)
    assert len(g) == 12
    assert len({tuple(c.values()) for c in g}) == 12
    assert [c["vehicle.seat_stiffness"] for c in g[:3]] == [1, 2, 3], "first axis varies fastest"
    assert sweep.qualify("tyre_stiffness", fmu_dir) == "vehicle.tyre_stiffness"
    assert sweep.qualify("lumbar_disc_axial_stiffness", fmu_dir) == "human.lumbar_disc_axial_stiffness"
    assert sweep.parse_values("7000:9000:1000") == [7000.0, 8000.0, 9000.0]


def test_serial_sweep_runs_every_case_in_process(serial_rows):
    """The serial runner drives both FMUs in this process (under valgrind too)."""
    assert len(serial_rows) == len(K)
    for row in serial_rows:
        numbers = [v for v in row.values() if isinstance(v, float)]
        assert numbers and all(np.isfinite(numbers)), row


@needs_cluster
def test_local_cluster_equals_serial(dask_rows, serial_rows):
    assert len(dask_rows) == len(serial_rows) == len(K)
    for d, s in zip(dask_rows, serial_rows):
        assert d["seat_stiffness"] == s["seat_stiffness"]
        for column in sweep.RUST_COLUMNS + ["l3l4_fc_dynamic_rms", "l4l5_fc_dynamic_rms", "r_seat"]:
            assert d[column] == pytest.approx(s[column], rel=1e-12, abs=1e-15), column


@needs_cluster
def test_dask_sweep_equals_the_rust_sweep(dask_rows, cli, tmp_path):
    out = tmp_path / "rust.csv"
    subprocess.run([cli, "sweep", "--k", ",".join(str(k) for k in K), "--duration", str(DURATION), "--step", str(STEP),
                    "--threads", "1", "--csv", str(out)], check=True, capture_output=True, timeout=600)
    rust = np.genfromtxt(out, delimiter=",", names=True, dtype=None, encoding="utf-8")
    for row, r in zip(dask_rows, rust):
        assert row["seat_stiffness"] == r["seat_stiffness"]
        for column in sweep.RUST_COLUMNS:
            theirs = float(r[column])
            # the Rust table prints 4–6 decimals: compare to its printed precision
            assert row[column] == pytest.approx(theirs, rel=1e-6, abs=6e-5), (row["seat_stiffness"], column, row[column], theirs)
        print(f"k = {row['seat_stiffness']:.0f}: seat a_wz {row['seat_awz']:.6f} (Rust {float(r['seat_awz']):.6f}), "
              f"head a_wz {row['head_awz']:.6f}, D_z L5/S1 {row['dz_l5s1']:.4f}, {row['wall_time_s']:.1f} s")


@needs_cluster
def test_table_and_plots_are_written(dask_rows, tmp_path):
    import pandas as pd

    frame = sweep.write_table(dask_rows, tmp_path / "sweep.parquet")
    back = pd.read_parquet(tmp_path / "sweep.parquet")
    assert list(back.columns) == list(frame.columns)
    assert len(back) == len(K)
    assert set(sweep.RUST_COLUMNS) <= set(back.columns)
    for path in sweep.plot(back, tmp_path / "plots"):
        assert path.stat().st_size > 10_000, path
    sweep.write_table(dask_rows, tmp_path / "sweep.csv")
    assert len(pd.read_csv(tmp_path / "sweep.csv")) == len(K)


def test_command_line_serial_run(fmu_dir, cli, tmp_path):
    result = subprocess.run([sys.executable, str(ROOT / "sweep" / "seated_human_sweep.py"), "--serial", "--k", "9000,20000",
                             "--duration", "3", "--settle", "1", "--fmu-dir", fmu_dir, "--cli", cli,
                             "--set", "vehicle.tyre_stiffness=300000", "--out", str(tmp_path / "s.csv")],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "sweep" in result.stderr, "progress is reported"
    import pandas as pd

    frame = pd.read_csv(tmp_path / "s.csv")
    assert list(frame["seat_stiffness"]) == [9000.0, 20000.0]
    assert (frame["tyre_stiffness"] == 300000).all()
    assert (tmp_path / "weighted_rms_vs_k.png").is_file() and (tmp_path / "l5s1_dose_vs_k.png").is_file()


def test_seed_002_stiffness_range_trend(cli, tmp_path):
    """Gągorowski (k = 7–24 kN/m at c = 980 N·s/m, one random road) reports a strongly
    nonlinear dependence with several peaks of the head's weighted r.m.s. (z: at 15, 20,
    24 kN/m; minima at 7, 16, 19, 21 kN/m), which it ties to resonances of its multibody
    model. This model does not reproduce those peaks: on a class C road at 15 m/s the
    Wk-weighted seat and head r.m.s., the Wd head r.m.s. and the L5/S1 dose rise smoothly
    and monotonically with k (a stiffer seat moves its suspension frequency √(k/m) from
    about 1.5 to 2.8 Hz with the 20 kg seat and the occupant's 58 kg on it, up into the
    Wk-emphasised band: less isolation). What is asserted
    is that trend and that the change over the paper's range is large (seat +32 %, head z
    +37 % over 30 s rides; docs/coupling.md)."""
    out = tmp_path / "range.csv"
    k = [7000, 10000, 13000, 16000, 19000, 22000, 24000]
    subprocess.run([cli, "sweep", "--k", ",".join(map(str, k)), "--duration", "12", "--csv", str(out)],
                   check=True, capture_output=True, timeout=900)
    rows = np.genfromtxt(out, delimiter=",", names=True, dtype=None, encoding="utf-8")
    assert list(rows["seat_stiffness"]) == k
    for column in ("seat_awz", "head_awz", "head_awx", "dz_l5s1"):
        values = np.asarray(rows[column], dtype=float)
        print(f"{column}: " + " ".join(f"{v:.4g}" for v in values))
        assert np.all(np.diff(values) > 0), column
    # 12 s rides: seat +19 %, head z +25 % from 7 to 24 kN/m
    assert rows["seat_awz"][-1] / rows["seat_awz"][0] > 1.1
    assert rows["head_awz"][-1] / rows["head_awz"][0] > 1.1
