"""Every packaged FMU's binary under valgrind memcheck, driven by a C importer
(c/fmi2_driver.c) instead of the Python interpreter: instantiate with the resource URI,
set/get of every variable kind, initialization, 200 steps with input derivatives, FMU
state get/set/serialize/deserialize with a bit-identical replay, tunable parameters,
refused calls, terminate, reset, a second life cycle, two instances, free. Any invalid
access, use of uninitialised memory, invalid free or definite leak fails; so does any
check of the driver. test_memcheck_attribution.py shows that a faulty binary fails it.

This is the memcheck pass of `cargo xtask test`; `cargo xtask test --full` also runs the
whole fmu-tests suite under memcheck (scripts/memcheck.py), where this test skips itself."""

import os
import zipfile
from pathlib import Path

import pytest

import fmi2_driver
from conftest import ROOT, find_fmu

MEMCHECK_STEPS = 200
MODEL_IDENTIFIERS = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))


@pytest.fixture(scope="module")
def driver(tmp_path_factory):
    if os.environ.get("SEATED_HUMAN_UNDER_VALGRIND"):
        pytest.skip("this run is itself under valgrind (scripts/memcheck.py), which checks every test's FMU calls")
    return fmi2_driver.compile_driver(tmp_path_factory.mktemp("driver"))


def unpacked(identifier, directory):
    """The binary and the resource URI of one packaged FMU, unzipped into `directory`."""
    path = find_fmu().with_name(f"{identifier}.fmu")
    if not path.is_file():
        pytest.fail(f"{path} does not exist: `cargo xtask fmu` packages one FMU per modelDescription/*.xml")
    with zipfile.ZipFile(path) as z:
        z.extractall(directory)
    resources = Path(directory) / "resources"
    resources.mkdir(exist_ok=True)
    return path, Path(directory) / "binaries" / "linux64" / f"{identifier}.so", resources.as_uri()


@pytest.mark.parametrize("identifier", MODEL_IDENTIFIERS)
def test_binary_has_no_memory_error_and_no_definite_leak(identifier, driver, tmp_path):
    from fmpy import read_model_description

    fmu, binary, resources = unpacked(identifier, tmp_path / "fmu")
    # 200 steps take every path of the step loop (snapshot in the middle, tunable changes,
    # replay); under memcheck each step costs ~100x its native time, so no more.
    spec = fmi2_driver.write_spec(read_model_description(str(fmu)), resources, tmp_path / "spec.txt", steps=MEMCHECK_STEPS)
    result, errors = fmi2_driver.run(driver, binary, spec, tmp_path / "memcheck.xml")
    print(result.stdout + result.stderr[-3000:])
    assert result.returncode == 0, f"{identifier}: driver exit {result.returncode}:\n{result.stderr[-6000:]}"
    assert "driver done" in result.stdout
    assert errors == [], f"{identifier}: {len(errors)} memcheck error(s):\n" + "\n".join(errors)
