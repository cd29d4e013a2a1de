"""fmi2Instantiate with every fmuResourceLocation form real importers send, called
through ctypes on the packaged binary: each instance is created, simulated, and gives the
same outputs as the others."""

import ctypes
import math
from pathlib import Path
from urllib.parse import quote

import pytest

from conftest import MODEL_IDENTIFIER, OUTPUTS

LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p)


class Callbacks(ctypes.Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ctypes.c_void_p),
        ("freeMemory", ctypes.c_void_p),
        ("stepFinished", ctypes.c_void_p),
        ("componentEnvironment", ctypes.c_void_p),
    ]


MESSAGES = []


@LOGGER
def _logger(env, name, status, category, fmt, message):
    # The FMU logs as (..., "%s", message): on x86_64 the first variadic argument arrives
    # like a sixth fixed pointer argument (test-only shortcut, as in tests/common).
    MESSAGES.append((status, (message or b"").decode(errors="replace")))


@pytest.fixture(scope="module")
def lib(unzipdir):
    so = Path(unzipdir) / "binaries" / "linux64" / f"{MODEL_IDENTIFIER}.so"
    lib = ctypes.CDLL(str(so))
    lib.fmi2Instantiate.restype = ctypes.c_void_p
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.POINTER(Callbacks), ctypes.c_int, ctypes.c_int]
    for f in ["fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate"]:
        getattr(lib, f).argtypes = [ctypes.c_void_p]
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    lib.fmi2FreeInstance.restype = None
    lib.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_double, ctypes.c_int, ctypes.c_double]
    lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    for f in ["fmi2SetReal", "fmi2GetReal"]:
        getattr(lib, f).argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint), ctypes.c_size_t, ctypes.POINTER(ctypes.c_double)]
    return lib


def simulate(lib, model_description, location):
    vrs = {v.name: v.valueReference for v in model_description.modelVariables}
    callbacks = Callbacks(_logger, None, None, None, None)
    MESSAGES.clear()
    c = lib.fmi2Instantiate(b"located", 1, model_description.guid.encode(), location, ctypes.byref(callbacks), 0, 1)
    assert c, f"fmi2Instantiate refused {location!r}: {MESSAGES}"
    assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0
    assert lib.fmi2EnterInitializationMode(c) == 0
    assert lib.fmi2ExitInitializationMode(c) == 0
    seat_az = (ctypes.c_uint * 1)(vrs["seat_az"])
    out = (ctypes.c_uint * len(OUTPUTS))(*[vrs[n] for n in OUTPUTS])
    y = (ctypes.c_double * len(OUTPUTS))()
    for k in range(500):
        u = (ctypes.c_double * 1)(math.sin(2 * math.pi * 4.0 * k * 1e-3))
        assert lib.fmi2SetReal(c, seat_az, 1, u) == 0
        assert lib.fmi2DoStep(c, k * 1e-3, 1e-3, 1) == 0
    assert lib.fmi2GetReal(c, out, len(OUTPUTS), y) == 0
    assert lib.fmi2Terminate(c) == 0
    lib.fmi2FreeInstance(c)
    events = [m for s, m in MESSAGES if "instantiated" in m]
    return list(y), events


def locations(resources):
    p = str(resources)
    spaced = str(resources.parent / "with space" / "resources")
    return {
        "file:///p": f"file://{p}",
        "file:/p": f"file:{p}",
        "file:////p": f"file:///{p}",
        "file://localhost/p": f"file://localhost{p}",
        "trailing slash": f"file://{p}/",
        "percent-encoded space": "file://" + quote(spaced),
        "NULL": None,
    }


@pytest.fixture(scope="module")
def resources(unzipdir):
    r = Path(unzipdir) / "resources"
    (Path(unzipdir) / "with space" / "resources").mkdir(parents=True, exist_ok=True)
    return r


@pytest.mark.parametrize("form", ["file:///p", "file:/p", "file:////p", "file://localhost/p", "trailing slash", "percent-encoded space", "NULL"])
def test_resource_location_forms_instantiate_and_simulate(lib, model_description, resources, form):
    location = locations(resources)[form]
    reference, _ = simulate(lib, model_description, f"file://{resources}".encode())
    y, events = simulate(lib, model_description, None if location is None else location.encode())
    assert all(math.isfinite(v) for v in y)
    assert y == reference, form
    # the instance reports the folder it understood (logEvents with loggingOn)
    if location is None:
        assert any("resources: none" in e for e in events), events
    else:
        expected = str(resources.parent / "with space" / "resources") if "space" in form else str(resources)
        assert any(f"resources: {expected}" in e for e in events), (form, events)
