"""The FMU's time response to a sine equals the frequency response of the linear model.

The FMU is driven through fmpy's low-level FMU2Slave API, as a co-simulation master
does: at each communication point it sets seat_az and its first derivative (the secant
slope (u(t+h) - u(t))/h, so the FMU interpolates the input linearly within the step),
then calls doStep. After the transient has died out, amplitude and phase of L5S1_Fc and
of the dynamic part of seat_Fz are fitted by least squares and compared with the
frequency response H(jw) = C (jwI - A)^-1 B + D of the state-space model exported by
`seated-human export`.

Linear interpolation of the samples of a sine is itself a (slightly) different input:
its fundamental is scaled by sinc^2(wh/2) (no phase shift) and it has images at
w + k*2pi/h. The FMU steps exactly, so what it must reproduce is the sampled-data
response sum_k H(j(w + k ws)) sinc^2((w + k ws) h / 2). That is the reference for every
step size; in addition, where the interpolation changes the amplitude by less than
0.75 % (w h <= 0.3), the response must equal H(jw) itself within 1 %.
"""

import json

import numpy as np
import pytest

from conftest import INPUTS, OUTPUTS, run_cli

FREQUENCIES = [2.0, 4.5, 8.0]
STEP_SIZES = [1e-4, 1e-3, 1e-2]
RAMP = 2.0  # s, raised-cosine fade-in of the sine (excites fewer free vibrations)
SETTLE = 6.0  # s, until the fit window starts
FIT = 2.0  # s, fit window (an integer number of periods at every frequency)
AMPLITUDE = 1.0  # m/s2
CHECKED = ["L5S1_Fc", "seat_Fz"]
TOLERANCE = 0.01


def as_matrix(value):
    """A matrix from JSON: rows as lists, or nalgebra's {data|nrows|ncols} forms."""
    if isinstance(value, dict):
        data = value.get("data")
        rows = value.get("nrows", value.get("rows"))
        cols = value.get("ncols", value.get("cols", value.get("columns")))
        if data is not None and rows is not None and cols is not None:
            data = np.asarray(data, dtype=float)
            if data.ndim == 2:
                return data.reshape(rows, cols)
            order = "C" if value.get("order", value.get("layout", "")) in ("row-major", "row_major", "C") else "F"
            return data.reshape((rows, cols), order=order)
    if isinstance(value, list) and len(value) == 3 and isinstance(value[1], int) and isinstance(value[2], int):
        return np.asarray(value[0], dtype=float).reshape((value[1], value[2]), order="F")
    return np.atleast_2d(np.asarray(value, dtype=float))


def find_state_space(node):
    if isinstance(node, dict):
        if all(k in node for k in "ABCD"):
            return node
        if all(k in node for k in "abcd"):
            return {**node, **{k.upper(): node[k] for k in "abcd"}}
        for v in node.values():
            found = find_state_space(v)
            if found is not None:
                return found
    elif isinstance(node, list):
        for v in node:
            found = find_state_space(v)
            if found is not None:
                return found
    return None


def names(value, default):
    if not value:
        return default
    return [v if isinstance(v, str) else v["name"] for v in value]


@pytest.fixture(scope="module")
def state_space(cli, model_description):
    start = {v.name: v.start for v in model_description.modelVariables}
    posture = {"1": "standard", "2": "bent-forward", "3": "relaxed"}[str(start["posture"])]
    text = run_cli(cli, "--height", str(start["body_height"]),
                   "--mass", str(start["body_mass"]), "--posture", posture, "export")
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        pytest.fail(f"`seated-human export` did not print JSON ({e}); output: {text[:200]!r}")
    ss = find_state_space(doc)
    assert ss is not None, "no A, B, C, D in `seated-human export`"
    A, B, C, D = (as_matrix(ss[k]) for k in "ABCD")
    inputs = names(ss.get("inputs", doc.get("inputs")), INPUTS)
    outputs = names(ss.get("outputs", doc.get("outputs")), OUTPUTS)
    n = A.shape[0]
    assert A.shape == (n, n) and B.shape == (n, len(inputs)) and C.shape == (len(outputs), n)
    assert D.shape == (len(outputs), len(inputs))
    return A, B, C, D, inputs, outputs


def frequency_response(ss, omega, output, input_name="seat_az"):
    A, B, C, D, inputs, outputs = ss
    j, i = outputs.index(output), inputs.index(input_name)
    x = np.linalg.solve(1j * omega * np.eye(A.shape[0]) - A, B[:, i])
    return C[j] @ x + D[j, i]


def sampled_response(ss, omega, h, output, images=60):
    ws = 2 * np.pi / h
    total = 0j
    for k in range(-images, images + 1):
        w = omega + k * ws
        total += frequency_response(ss, w, output) * np.sinc(w * h / (2 * np.pi)) ** 2
    return total


def seat_az(t, omega):
    ramp = np.where(t < RAMP, 0.5 - 0.5 * np.cos(np.pi * np.minimum(t, RAMP) / RAMP), 1.0)
    return AMPLITUDE * ramp * np.sin(omega * t)


def run_fmu(fmu_path, model_description, unzipdir, omega, h):
    from fmpy.fmi2 import FMU2Slave

    vr = {v.name: v.valueReference for v in model_description.modelVariables}
    out_vrs = [vr[n] for n in CHECKED]
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=str(unzipdir),
                    modelIdentifier=model_description.coSimulation.modelIdentifier,
                    instanceName="sine")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        n_settle = int(round(SETTLE / h))
        n_total = n_settle + int(round(FIT / h))
        t = np.arange(n_total + 2) * h
        u = seat_az(t, omega)
        times, values = [], []
        for k in range(n_total + 1):
            fmu.setReal([vr["seat_az"]], [u[k]])
            fmu.setRealInputDerivatives([vr["seat_az"]], [1], [(u[k + 1] - u[k]) / h])
            if k >= n_settle:
                times.append(t[k])
                values.append(fmu.getReal(out_vrs))
            if k < n_total:
                fmu.doStep(currentCommunicationPoint=t[k], communicationStepSize=h)
        fmu.terminate()
    finally:
        fmu.freeInstance()
    return np.asarray(times), np.asarray(values)


def fit_phasor(t, y, omega):
    """Complex amplitude Y of y = c + Im(Y e^{jwt}), by linear least squares."""
    basis = np.column_stack([np.ones_like(t), np.sin(omega * t), np.cos(omega * t)])
    (c, s, co), *_ = np.linalg.lstsq(basis, y, rcond=None)
    residual = y - basis @ np.array([c, s, co])
    return s + 1j * co, np.sqrt(np.mean(residual ** 2))


@pytest.mark.parametrize("h", STEP_SIZES, ids=lambda h: f"h={h * 1e3:g}ms")
@pytest.mark.parametrize("frequency", FREQUENCIES, ids=lambda f: f"{f:g}Hz")
def test_sine_response_matches_frf(fmu_path, model_description, unzipdir, state_space, frequency, h):
    omega = 2 * np.pi * frequency
    t, y = run_fmu(fmu_path, model_description, unzipdir, omega, h)
    assert np.all(np.isfinite(y))
    report = []
    failures = []
    for j, name in enumerate(CHECKED):
        measured, residual = fit_phasor(t, y[:, j], omega)
        reference = sampled_response(state_space, omega, h, name) * AMPLITUDE
        exact = frequency_response(state_space, omega, name) * AMPLITUDE
        mag_err = abs(measured) / abs(reference) - 1
        phase_err = np.angle(measured / reference)
        report.append(f"{name}: |Y| {abs(measured):.4g} vs {abs(reference):.4g} ({mag_err:+.2%}), "
                      f"phase error {np.degrees(phase_err):+.3f} deg, fit residual {residual:.3g}, "
                      f"vs H(jw): {abs(measured) / abs(exact) - 1:+.2%}")
        if abs(measured - reference) > TOLERANCE * abs(reference):
            failures.append(f"{name} differs from the sampled-data frequency response")
        if omega * h <= 0.3 and abs(measured - exact) > TOLERANCE * abs(exact):
            failures.append(f"{name} differs from H(jw)")
    print("\n".join(report))
    assert not failures, "; ".join(failures) + "\n" + "\n".join(report)
