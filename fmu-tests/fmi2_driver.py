"""The C importer of fmu-tests/c/fmi2_driver.c: compiled with the system C compiler, given a
spec of the model's variables written from its modelDescription.xml, run on an FMU binary
under valgrind memcheck (scripts/memcheck.py judges the report)."""

import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "scripts"))
import memcheck  # noqa: E402

SOURCE = HERE / "c" / "fmi2_driver.c"
KINDS = {"Real": "R", "Integer": "I", "Enumeration": "I", "Boolean": "B", "String": "S"}


def tools():
    """valgrind and a C compiler, or a test failure: both are on every machine of this
    project's kind (`cargo xtask test` installs valgrind on Debian)."""
    valgrind, compiler = shutil.which("valgrind"), shutil.which("cc") or shutil.which("gcc")
    if valgrind is None or compiler is None:
        pytest.fail(f"the memcheck tests need valgrind ({valgrind}) and a C compiler ({compiler})")
    return valgrind, compiler


def compile_driver(directory):
    _, compiler = tools()
    exe = Path(directory) / "fmi2_driver"
    subprocess.run([compiler, "-std=c11", "-D_GNU_SOURCE", "-O1", "-g", "-Wall", "-Werror", "-o", str(exe), str(SOURCE),
                    "-ldl", "-lm"], check=True)
    return exe


def start_number(variable):
    if variable.type == "Boolean":
        return 1.0 if str(variable.start).lower() in ("true", "1") else 0.0
    return float(variable.start) if variable.start not in (None, "") else 0.0


def input_amplitude(variable, start):
    """A sine amplitude of 10 % of the start value (at least 0.1 in its unit), kept inside
    the declared bounds."""
    amplitude = 0.1 * max(1.0, abs(start))
    for bound in (variable.min, variable.max):
        if bound not in (None, ""):
            amplitude = min(amplitude, 0.5 * abs(float(bound) - start))
    return amplitude


def write_spec(model_description, resources_uri, path, steps=1000, step_size=1e-3):
    """The spec file the driver reads (format in the header of fmi2_driver.c)."""
    lines = [f"guid {model_description.guid}", f"resources {resources_uri}", f"steps {steps}", f"step {step_size!r}"]
    for v in model_description.modelVariables:
        kind = KINDS[v.type]
        head = f"{kind} {v.valueReference} {v.causality} {v.variability}"
        if kind == "S":
            lines.append(f"{head} {v.start or ''}")
            continue
        start = start_number(v)
        assert math.isfinite(start), f"{v.name}: start {v.start}"
        amplitude = input_amplitude(v, start) if kind == "R" and v.causality == "input" else 0.0
        lines.append(f"{head} {start!r} {amplitude!r}")
    Path(path).write_text("\n".join(lines) + "\n")
    return path


def run(exe, binary, spec, report_xml, timeout=900):
    """The driver on `binary` under memcheck: (the finished process, every error valgrind
    reported, described)."""
    valgrind, _ = tools()
    command = [valgrind, *memcheck.OPTIONS, f"--xml-file={report_xml}", str(exe), str(binary), str(spec)]
    result = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    errors = memcheck.read_report(report_xml)
    return result, [memcheck.describe(e) for e in errors]
