"""Shared fixtures of the FMU tests: where the packaged FMU and the CLI are.

The FMU is looked up, in this order, at $SEATED_HUMAN_FMU, $CARGO_TARGET_DIR/fmu/ and
<repo>/target/fmu/. It is built by `cargo xtask fmu` (`cargo xtask test` does that first).
A missing FMU is a test failure, not a skip.
"""

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "sweep"))
from seated_human_sweep import find_cli, target_dirs  # noqa: E402  (the FMU and CLI lookup of the sweep)
MODEL_IDENTIFIER = "SeatedHuman"
GRAVITY = 9.81

INPUTS = ["seat_ax", "seat_az", "floor_ax", "floor_az"]
OUTPUTS = [
    "L3L4_Fc", "L3L4_Fs", "L4L5_Fc", "L4L5_Fs", "L5S1_Fc", "L5S1_Fs",
    "seat_Fx", "seat_Fz", "feet_Fx", "feet_Fz",
    "head_ax", "head_az", "pelvis_az", "torso_az",
]


def find_fmu():
    if os.environ.get("SEATED_HUMAN_FMU"):
        return Path(os.environ["SEATED_HUMAN_FMU"])
    for d in target_dirs():
        p = d / "fmu" / f"{MODEL_IDENTIFIER}.fmu"
        if p.is_file():
            return p
    return target_dirs()[0] / "fmu" / f"{MODEL_IDENTIFIER}.fmu"


@pytest.fixture(scope="session")
def fmu_path():
    path = find_fmu()
    if not path.is_file():
        pytest.fail(f"{path} does not exist: build it with `cargo xtask fmu`")
    return str(path)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    from fmpy import read_model_description

    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="session")
def cli():
    """The `seated-human` command-line tool (release build preferred), found as the sweep
    finds it."""
    try:
        return find_cli()
    except SystemExit:
        pytest.fail("seated-human CLI not found: build it with `cargo build --release --bin seated-human`")


def run_cli(cli, *args):
    result = subprocess.run([cli, *args], capture_output=True, text=True, timeout=300)
    if result.returncode != 0:
        pytest.fail(f"`seated-human {' '.join(args)}` failed ({result.returncode}):\n{result.stderr}")
    return result.stdout
