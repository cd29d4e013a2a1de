"""The packaged FMU passes two independent checkers: fmpy's validation and the
FMU Manipulation Toolbox's `fmutool -check` (XSD schema and semantic checks)."""

import subprocess
import sys
from pathlib import Path


def test_fmpy_validate_reports_no_problem(fmu_path):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(fmu_path)
    assert problems == [], "fmpy.validate_fmu:\n" + "\n".join(problems)


def test_fmutool_check_reports_no_error(fmu_path):
    fmutool = Path(sys.executable).parent / "fmutool"
    cmd = [str(fmutool), "-input", fmu_path, "-check"]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    log = result.stdout + result.stderr
    assert result.returncode == 0, f"fmutool -check exited {result.returncode}:\n{log}"
    bad = [line for line in log.splitlines() if line.startswith(("ERROR", "CRITICAL", "WARNING"))]
    assert bad == [], "fmutool -check:\n" + log
    assert "seems to be compliant with FMI-2.0" in log, log
    assert "No semantic error" in log, log
