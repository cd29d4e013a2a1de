"""Both memcheck passes can fail.

The C driver pass (test_valgrind.py): a faulty FMU binary, which serves every call with the
real binary but reads past a block in fmi2DoStep and drops a block in fmi2FreeInstance,
passes every check of the driver and is still failed by memcheck, with both errors in its
code.

The whole-suite pass (scripts/memcheck.py, `cargo xtask test --full`): a faulty library
placed where an FMU's binary lives (`binaries/linux64/`), loaded by the interpreter under
valgrind, makes it report an invalid read and a definite leak attributed to the FMU
binaries, while the interpreter's own reports stay outside.

Skipped when this run is itself under valgrind."""

import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import fmi2_driver
from conftest import MODEL_IDENTIFIER

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "scripts"))
import memcheck  # noqa: E402

FAULTY = r"""
#include <stdlib.h>
int faulty_read(void) {
    int *block = malloc(4 * sizeof(int));
    int value = block[4];          /* one past the end: invalid read */
    free(block);
    return value;
}
void *faulty_leak(void) {
    void *lost = malloc(64);        /* pointer dropped: definite leak */
    (void)lost;
    return NULL;
}
"""


# the real binary's functions, with two memory errors in front of two of them
FAULTY_FMU = r"""
#include <dlfcn.h>
#include <stdlib.h>
static void *real(const char *name) {
    static void *library;
    if (!library) library = dlopen(REAL_BINARY, RTLD_NOW | RTLD_LOCAL);
    return dlsym(library, name);
}
int fmi2DoStep(void *c, double t, double h, int no_prior) {
    int *block = malloc(4 * sizeof(int));
    volatile int past_the_end = block[4];   /* invalid read */
    (void)past_the_end;
    free(block);
    return ((int (*)(void *, double, double, int))real("fmi2DoStep"))(c, t, h, no_prior);
}
void fmi2FreeInstance(void *c) {
    void *lost = malloc(64);                 /* definite leak */
    (void)lost;
    ((void (*)(void *))real("fmi2FreeInstance"))(c);
}
"""


def test_the_driver_pass_fails_a_binary_with_memory_errors(tmp_path):
    if os.environ.get("SEATED_HUMAN_UNDER_VALGRIND"):
        pytest.skip("already under valgrind")
    _, compiler = fmi2_driver.tools()
    from fmpy import read_model_description
    from test_valgrind import unpacked

    fmu, binary, resources = unpacked(MODEL_IDENTIFIER, tmp_path / "fmu")
    source = tmp_path / "faulty_fmu.c"
    source.write_text(FAULTY_FMU)
    faulty = tmp_path / "Faulty.so"
    # linked against the real binary (kept by --no-as-needed although no symbol of it is
    # used here), so that every function not defined here resolves to it
    subprocess.run([compiler, "-g", "-O0", "-shared", "-fPIC", f'-DREAL_BINARY="{binary}"', "-o", str(faulty),
                    str(source), "-Wl,--no-as-needed", str(binary), f"-Wl,-rpath,{binary.parent}", "-ldl"], check=True)
    driver = fmi2_driver.compile_driver(tmp_path)
    spec = fmi2_driver.write_spec(read_model_description(str(fmu)), resources, tmp_path / "spec.txt", steps=20)
    result, errors = fmi2_driver.run(driver, faulty, spec, tmp_path / "memcheck.xml")
    assert "driver done" in result.stdout, result.stderr[-4000:]
    assert errors, "memcheck found nothing in the faulty binary"
    assert any(e.startswith("InvalidRead") and "fmi2DoStep (Faulty.so)" in e for e in errors), errors
    # memcheck's stack of a lost block skips the frames of the wrapper (its unwinder starts
    # from malloc's replacement), so the leaks are known by their size: one 64-byte block
    # per fmi2FreeInstance (two life cycles, two instances at once); the real binary under
    # the same driver loses none (test_valgrind.py)
    leaks = [e for e in errors if e.startswith("Leak_DefinitelyLost: 64 bytes in 1 blocks")]
    assert len(leaks) == 4, errors


def test_errors_in_an_fmu_binary_are_attributed_to_it(tmp_path):
    if os.environ.get("SEATED_HUMAN_UNDER_VALGRIND"):
        pytest.skip("already under valgrind")
    valgrind, compiler = shutil.which("valgrind"), shutil.which("cc") or shutil.which("gcc")
    if valgrind is None or compiler is None:
        pytest.fail("valgrind and a C compiler are on every machine of this project's kind")
    binaries = tmp_path / "binaries" / "linux64"
    binaries.mkdir(parents=True)
    source = tmp_path / "faulty.c"
    source.write_text(FAULTY)
    library = binaries / "Faulty.so"
    subprocess.run([compiler, "-g", "-O0", "-shared", "-fPIC", "-o", str(library), str(source)], check=True)
    report = tmp_path / "report.xml"
    script = f"import ctypes; lib = ctypes.CDLL({str(library)!r}); lib.faulty_read(); lib.faulty_leak()"
    subprocess.run(
        [valgrind, "--tool=memcheck", "--leak-check=full", "--show-leak-kinds=definite",
         "--errors-for-leak-kinds=definite", "--xml=yes", f"--xml-file={report}", sys.executable, "-c", script],
        check=True, env=dict(os.environ, PYTHONMALLOC="malloc"), capture_output=True,
    )
    root = ET.parse(report).getroot()
    ours = [e.findtext("kind") for e in root.iter("error") if memcheck.is_ours(e)]
    assert "InvalidRead" in ours, ours
    assert "Leak_DefinitelyLost" in ours, ours
    foreign = [e for e in root.iter("error") if not memcheck.is_ours(e)]
    assert all("Faulty.so" not in memcheck.describe(e) for e in foreign)
