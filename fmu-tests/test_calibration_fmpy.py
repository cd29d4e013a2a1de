"""A shaker record made with fmpy's default protocol calibrates to `none`.

fmpy's `simulate_fmu` sets the input at each output point and holds it over the step (no
input derivatives), so the FMU's response, read at the end of the step and paired with the
drive sample of that time, lags the drive samples by half a step. `seated-human calibrate`
must recognise that drive timing (`held_response_lags`) instead of reporting the lag as an
effect (docs/calibration.md, "the drive timing"). One record of the relaxed posture, the
one with the lightly damped low modes: 64 s at 500 Hz, band-limited random seat
acceleration of 1 m/s² rms (0.5-20 Hz), 0.5 % sensor noise, feet on the moving footrest.
"""

import json

import numpy as np
from fmpy import simulate_fmu

from conftest import run_cli

SAMPLE_RATE_HZ = 500.0
DURATION_S = 64.0
MASS_KG, HEIGHT_M, POSTURE = 68.0, 1.70, ("relaxed", 3)


def band_limited_drive(rng, n, fs, rms):
    spectrum = np.fft.rfft(rng.standard_normal(n))
    f = np.fft.rfftfreq(n, 1.0 / fs)
    spectrum[(f < 0.5) | (f > 20.0)] = 0.0
    x = np.fft.irfft(spectrum, n)
    return x * rms / np.sqrt(np.mean(x**2))


def with_noise(rng, v, fraction=0.005):
    return v + fraction * np.std(v) * rng.standard_normal(len(v))


def test_a_record_made_with_fmpy_defaults_calibrates_to_none_with_the_held_timing(cli, fmu_path, tmp_path):
    rng = np.random.default_rng(19)
    n = int(DURATION_S * SAMPLE_RATE_HZ) + 1
    t = np.arange(n) / SAMPLE_RATE_HZ
    x = band_limited_drive(rng, n, SAMPLE_RATE_HZ, 1.0)
    signals = np.array(list(zip(t, x)), dtype=[("time", float), ("seat_az", float)])
    result = simulate_fmu(
        fmu_path,
        input=signals,
        output=["seat_Fz", "head_az"],
        stop_time=DURATION_S,
        output_interval=1.0 / SAMPLE_RATE_HZ,
        start_values={"body_mass": MASS_KG, "body_height": HEIGHT_M, "posture": POSTURE[1], "feet_on_seat": True},
    )
    time = result["time"]
    assert np.allclose(time, t[: len(time)]), "fmpy's output points are not the drive's samples"
    columns = [time, with_noise(rng, x[: len(time)]), with_noise(rng, result["seat_Fz"]), with_noise(rng, result["head_az"])]
    data = tmp_path / "data"
    data.mkdir()
    np.savetxt(data / "record.csv", np.column_stack(columns), delimiter=",", header="time,seat_az,seat_Fz,head_az", comments="")
    subject = {"mass_kg": MASS_KG, "height_m": HEIGHT_M, "posture": POSTURE[0], "feet_on_seat": True}
    (data / "dataset.json").write_text(json.dumps({"subject": subject, "records": [{"file": "record.csv", "kind": "time_series"}]}))
    out = tmp_path / "out"
    run_cli(cli, "calibrate", str(data), "--out", str(out), "--quiet")
    summary = json.loads((out / "summary.json").read_text())
    description = f"{summary['effect_class']}, {summary['drive_timing']}, error {summary['error_after']:.4f}, noise {summary['noise_error']:.4f}: {summary['decision']}"
    assert summary["drive_timing"] == "held_response_lags", description
    assert summary["effect_class"] == "none", description
    assert summary["error_after"] <= 1.5 * summary["noise_error"], description
