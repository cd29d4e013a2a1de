"""Archive layout of the FMU and the exported FMI 2.0 Co-Simulation API."""

import ctypes
import functools
import shutil
import subprocess
import zipfile

import pytest

from conftest import MODEL_IDENTIFIER, OUTPUTS, INPUTS

# FMI 2.0, section 2.1: the functions of both interface types.
COMMON_FUNCTIONS = [
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging",
    "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
    "fmi2Terminate", "fmi2Reset",
    "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString",
    "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString",
    "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
]
# FMI 2.0, section 4.2: the functions of Co-Simulation.
CO_SIMULATION_FUNCTIONS = [
    "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep",
    "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
]
ALL_FUNCTIONS = COMMON_FUNCTIONS + CO_SIMULATION_FUNCTIONS

ALLOWED_TOP_LEVEL = {"modelDescription.xml", "binaries", "documentation", "resources", "sources", "model.png"}


def test_function_list_is_complete():
    assert len(COMMON_FUNCTIONS) == 25 and len(CO_SIMULATION_FUNCTIONS) == 9
    assert len(set(ALL_FUNCTIONS)) == 34


def test_archive_contains_the_required_files(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        assert z.testzip() is None
        for info in z.infolist():
            if not info.is_dir() and info.file_size > 1024:
                assert info.compress_type == zipfile.ZIP_DEFLATED, info.filename
    for required in ["modelDescription.xml", f"binaries/linux64/{MODEL_IDENTIFIER}.so", "documentation/index.html"]:
        assert required in names, f"{required} missing from {sorted(names)}"
    top = {n.split("/")[0] for n in names}
    assert top <= ALLOWED_TOP_LEVEL, f"unexpected entries: {top - ALLOWED_TOP_LEVEL}"
    # no junk: every binary is named after the model identifier
    for n in names:
        if n.startswith("binaries/") and not n.endswith("/"):
            assert n.rsplit("/", 1)[1].rsplit(".", 1)[0] == MODEL_IDENTIFIER, n


def test_model_identifier_matches_binary_name(fmu_path, model_description):
    assert model_description.fmiVersion == "2.0"
    assert model_description.coSimulation is not None
    assert model_description.modelExchange is None
    assert model_description.coSimulation.modelIdentifier == MODEL_IDENTIFIER
    assert model_description.guid
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
    assert f"binaries/linux64/{model_description.coSimulation.modelIdentifier}.so" in names


def test_interface_names(model_description):
    by_causality = {}
    for v in model_description.modelVariables:
        by_causality.setdefault(v.causality, []).append(v.name)
    assert by_causality.get("input") == INPUTS
    assert by_causality.get("output") == OUTPUTS


def test_documentation_lists_every_variable(fmu_path, model_description):
    with zipfile.ZipFile(fmu_path) as z:
        html = z.read("documentation/index.html").decode("utf-8")
    assert html.lstrip().startswith("<!DOCTYPE html>")
    for v in model_description.modelVariables:
        assert f"<code>{v.name}</code>" in html, v.name
    for phrase in ["Sign conventions", "compression", "anterior shear", "without gravity", "References"]:
        assert phrase in html, phrase


def test_binary_is_a_linux_x86_64_shared_library(unzipdir):
    data = (unzipdir / "binaries" / "linux64" / f"{MODEL_IDENTIFIER}.so").read_bytes()
    assert data[:4] == b"\x7fELF"
    assert data[4] == 2, "not a 64-bit ELF"
    assert int.from_bytes(data[16:18], "little") == 3, "not a shared object (ET_DYN)"
    assert int.from_bytes(data[18:20], "little") == 62, "not x86-64"


@functools.lru_cache(maxsize=None)
def defined_dynamic_symbols(path):
    result = subprocess.run(["nm", "-D", "--defined-only", str(path)], capture_output=True, text=True, check=True)
    return {line.split()[-1] for line in result.stdout.splitlines() if line.strip()}


@pytest.mark.parametrize("function", ALL_FUNCTIONS)
def test_fmi2_function_is_exported(unzipdir, function):
    so = unzipdir / "binaries" / "linux64" / f"{MODEL_IDENTIFIER}.so"
    if shutil.which("nm"):
        assert function in defined_dynamic_symbols(so), f"{function} is not exported by {so.name}"
    lib = ctypes.CDLL(str(so))
    assert hasattr(lib, function), f"{function} cannot be resolved in {so.name}"


def test_win64_binary_if_present(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        dlls = [n for n in z.namelist() if n.startswith("binaries/win64/")]
        if not dlls:
            return  # optional platform; `cargo xtask fmu` says why it was skipped
        assert f"binaries/win64/{MODEL_IDENTIFIER}.dll" in dlls
        assert z.read(f"binaries/win64/{MODEL_IDENTIFIER}.dll")[:2] == b"MZ"
