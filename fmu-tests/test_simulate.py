"""fmpy's `simulate_fmu` runs the FMU with an input table; static equilibrium at rest."""

import numpy as np
import pytest

from conftest import GRAVITY, OUTPUTS


def sine_input(stop_time, frequency=4.0, amplitude=1.0, dt=1e-3):
    t = np.arange(0.0, stop_time + dt / 2, dt)
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("seat_az", np.float64)])
    signal["time"] = t
    signal["seat_az"] = amplitude * np.sin(2 * np.pi * frequency * t)
    return signal


def test_simulate_with_input_table(fmu_path):
    from fmpy import simulate_fmu

    result = simulate_fmu(
        fmu_path,
        start_time=0.0,
        stop_time=5.0,
        output_interval=1e-3,
        input=sine_input(5.0),
        output=OUTPUTS,
    )
    assert list(result.dtype.names) == ["time"] + OUTPUTS
    assert result["time"][0] == pytest.approx(0.0)
    assert result["time"][-1] == pytest.approx(5.0)
    for name in OUTPUTS:
        assert np.all(np.isfinite(result[name])), name
    # the excitation moves the body: the seat force and the lumbar compression vary
    for name in ["seat_Fz", "L5S1_Fc", "head_az"]:
        assert np.ptp(result[name][len(result) // 2:]) > 0, name


@pytest.mark.parametrize("feet_on_seat", [True, False])
def test_zero_input_is_static_equilibrium(fmu_path, feet_on_seat):
    from fmpy import simulate_fmu

    result = simulate_fmu(
        fmu_path,
        start_time=0.0,
        stop_time=2.0,
        output_interval=1e-2,
        start_values={"feet_on_seat": feet_on_seat},
        output=OUTPUTS + ["total_mass"],
    )
    for name in OUTPUTS:
        x = result[name]
        assert np.all(np.isfinite(x)), name
        assert np.ptp(x) <= 1e-9 * max(1.0, np.max(np.abs(x))), f"{name} is not constant at rest"
    for name in ["head_ax", "head_az", "pelvis_az", "torso_az"]:
        assert np.max(np.abs(result[name])) < 1e-9, f"{name} must be 0 at rest (no gravity in accelerations)"
    total_mass = result["total_mass"][0]
    assert total_mass == pytest.approx(74.97, rel=1e-6), "default body mass"
    weight = total_mass * GRAVITY
    support = result["seat_Fz"] + result["feet_Fz"]
    assert np.all(np.abs(support - weight) <= 1e-3 * weight), (support[0], weight)
    assert np.all(np.abs(result["seat_Fx"] + result["feet_Fx"]) <= 1e-3 * weight)
    # the lumbar spine carries the upper body in compression
    assert result["L5S1_Fc"][0] > 0
