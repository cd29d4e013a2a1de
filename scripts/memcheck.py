#!/usr/bin/env python3
"""The whole fmu-tests suite under valgrind memcheck: `python scripts/memcheck.py` with the
fmu-tests venv's python (`cargo xtask test --full` runs it after the plain pytest run; it
takes about 20 minutes on 2 cores).

The Python interpreter runs pytest under memcheck (PYTHONMALLOC=malloc so that valgrind sees
every allocation); every FMU that fmpy or ctypes loads in that process is checked. Errors
are attributed to the FMUs when any frame of their stack lies in an FMU binary
(`binaries/linux64/*.so`) or in this library's code; those fail the run: invalid reads and
writes, use of uninitialised values, invalid frees, overlapping copies, and definite leaks.
Errors of the interpreter or of numpy/scipy themselves are counted and listed, not failed.
Child processes (the `seated-human` CLI the tests start) are not traced.

The default memcheck pass of `cargo xtask test` is fmu-tests/test_valgrind.py: a C importer
(fmu-tests/c/fmi2_driver.c) runs the whole FMI API of every packaged FMU under memcheck with
the options and report reader of this module, without an interpreter's allocations around
it. It skips itself here: valgrind does not run inside valgrind.

Exit status 0 when no FMU error was found; prints one summary line per category.
"""

import glob
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUR_MARKERS = ("binaries/linux64/", "seated_human", "SeatedHuman", "SeatVehicle")
# every error kind counts; of the leaks only definite ones (an FMU cannot free what the
# dynamic loader or the importer keeps reachable)
OPTIONS = [
    "--tool=memcheck", "--leak-check=full", "--show-leak-kinds=definite", "--errors-for-leak-kinds=definite",
    "--num-callers=40", "--xml=yes",
]


def read_report(path):
    """The <error> elements of one memcheck XML report."""
    return list(ET.parse(path).getroot().iter("error"))


def frames(error):
    for frame in error.iter("frame"):
        yield {child.tag: (child.text or "") for child in frame}


def is_ours(error):
    for f in frames(error):
        text = " ".join([f.get("obj", ""), f.get("fn", ""), f.get("dir", ""), f.get("file", "")])
        if any(marker in text for marker in OUR_MARKERS):
            return True
    return False


def describe(error):
    kind = error.findtext("kind")
    what = error.findtext("what") or error.findtext("xwhat/text") or ""
    stack = [f"{f.get('fn', '?')} ({Path(f.get('obj', '?')).name})" for f in frames(error)][:8]
    return f"{kind}: {what}\n      " + "\n      ".join(stack)


def main():
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        print("memcheck: valgrind is not installed (Debian: apt-get install valgrind)", file=sys.stderr)
        return 2
    # one process: pytest-xdist workers would not be traced
    pytest_args = sys.argv[1:] or ["fmu-tests", "-q", "-p", "no:cacheprovider", "-p", "no:xdist"]
    with tempfile.TemporaryDirectory() as d:
        env = dict(os.environ, PYTHONMALLOC="malloc", SEATED_HUMAN_UNDER_VALGRIND="1")
        command = [valgrind, *OPTIONS, f"--xml-file={d}/memcheck.%p.xml", sys.executable, "-m", "pytest", *pytest_args]
        print("memcheck: " + " ".join(command), flush=True)
        tests = subprocess.run(command, cwd=ROOT, env=env)
        ours, foreign = [], Counter()
        reports = sorted(glob.glob(f"{d}/memcheck.*.xml"))
        for path in reports:
            text = Path(path).read_text(errors="replace")
            try:
                root = ET.fromstring(text)
            except ET.ParseError as e:
                if "<error>" not in text:
                    # a child forked by the tests that then ran another program (untraced)
                    continue
                print(f"memcheck: cannot read {path}: {e}", file=sys.stderr)
                return 1
            for error in root.iter("error"):
                if is_ours(error):
                    ours.append(describe(error))
                else:
                    foreign[error.findtext("kind")] += 1
    print(f"memcheck: {len(reports)} process report(s); pytest exit status {tests.returncode}")
    print(f"memcheck: errors in the FMU binaries: {len(ours)}")
    for e in ours:
        print("   " + e)
    if foreign:
        print("memcheck: errors outside the FMUs (interpreter, numpy, scipy; not failed): "
              + ", ".join(f"{k} {n}" for k, n in sorted(foreign.items())))
    if tests.returncode != 0:
        print("memcheck: the tests themselves failed under valgrind", file=sys.stderr)
        return 1
    return 1 if ours else 0


if __name__ == "__main__":
    sys.exit(main())
