"""The README's fmpy quick start runs as printed, on the packaged FMU, and its numbers are
physical: the static L5/S1 compression equals the FMU's calculated static value, and a
1.5 m/s² seat vibration at 4.5 Hz (near the main vertical resonance) raises the peak by
a dynamic part of the order of the supported body's inertial force."""

import re
from pathlib import Path

from conftest import ROOT


def readme_python_blocks():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_readme_has_one_fmpy_quick_start_of_at_most_ten_lines():
    blocks = readme_python_blocks()
    assert len(blocks) == 1, f"expected one python block in README.md, found {len(blocks)}"
    code_lines = [l for l in blocks[0].splitlines() if l.strip()]
    assert len(code_lines) <= 10, f"the quick start has {len(code_lines)} lines"


def test_readme_quick_start_runs(fmu_path, capsys):
    code = readme_python_blocks()[0].replace('"target/fmu/SeatedHuman.fmu"', repr(fmu_path))
    namespace = {}
    exec(compile(code, "README.md quick start", "exec"), namespace)
    printed = capsys.readouterr().out
    match = re.search(r"static ([0-9.]+) N, peak ([0-9.]+) N", printed)
    assert match, printed
    static, peak = float(match.group(1)), float(match.group(2))
    result = namespace["result"]

    from fmpy import read_model_description
    from fmpy import simulate_fmu

    # the FMU's own calculated static value for the same subject
    md = read_model_description(fmu_path)
    assert any(v.name == "L5S1_Fc_static" for v in md.modelVariables)
    rest = simulate_fmu(fmu_path, start_values={"body_mass": 82.0, "body_height": 1.76},
                        output=["L5S1_Fc"], stop_time=0.01, step_size=0.001)
    assert abs(static - rest["L5S1_Fc"][0]) < 0.05, (static, rest["L5S1_Fc"][0])
    # the dynamic part: between 1 % and 100 % of the static compression at 1.5 m/s² (0.15 g)
    assert 0.01 * static < peak - static < static, (static, peak)
    # the seat force swings around the supported weight, never lifting off
    assert result["seat_Fz"].min() > 0.0
