"""fmpy's getDirectionalDerivative on every packaged FMU that declares
providesDirectionalDerivative="true" gives the same Jacobian of the outputs with respect to
the inputs as central differences through fmpy (setReal u +/- delta, getReal, no step),
after a driven run; the FMUs that declare "false" refuse the call. SeatedHuman is checked
with its nonlinear pelvis tissue too.

The outputs are linear in the inputs at a fixed state, so the central difference is exact
but for rounding: the tolerance is 1e-9 of max(1, |entry|) (measured: 3e-12).
"""

import zipfile

import numpy as np
import pytest

from test_all_fmus import MODEL_IDENTIFIERS, fmu_of
TOLERANCE = 1e-9
STEP = 1e-3


def unpacked(identifier, tmp_path):
    """The model description of one packaged FMU, unzipped into `tmp_path`."""
    from fmpy import read_model_description

    path = fmu_of(identifier)
    with zipfile.ZipFile(path) as z:
        z.extractall(tmp_path)
    return read_model_description(path), tmp_path


def started(md, unzipdir, parameters=()):
    """Instantiated, the parameters set, initialized, driven for 50 steps by distinct sines
    on every input, so that the state is away from rest."""
    from fmpy.fmi2 import FMU2Slave

    fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(unzipdir), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="derivatives")
    fmu.instantiate()
    for vr, value in parameters:
        fmu.setReal([vr], [value])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    for k in range(50):
        t = k * STEP
        fmu.setReal(inputs, [2.0 * (1 + 0.3 * i) * np.sin(2 * np.pi * (3 + i) * t) for i in range(len(inputs))])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
    return fmu


def jacobians(fmu, md):
    """(by getDirectionalDerivative, by central differences), outputs x inputs."""
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    exact = np.zeros((len(outputs), len(inputs)))
    difference = np.zeros_like(exact)
    for j, u in enumerate(inputs):
        exact[:, j] = fmu.getDirectionalDerivative(outputs, [u], [1.0])
        u0 = fmu.getReal([u])[0]
        delta = 1e-3 * max(1.0, abs(u0))
        fmu.setReal([u], [u0 + delta])
        plus = np.array(fmu.getReal(outputs))
        fmu.setReal([u], [u0 - delta])
        minus = np.array(fmu.getReal(outputs))
        fmu.setReal([u], [u0])
        difference[:, j] = (plus - minus) / (2 * delta)
    return exact, difference


def assert_same(exact, difference, md, what):
    scale = np.maximum(1.0, np.abs(difference))
    error = np.abs(exact - difference) / scale
    assert error.max() <= TOLERANCE, f"{what}: largest scaled difference {error.max():.3g}\n{exact}\n{difference}"
    # SemiSupineHuman's and StandingHuman's outputs depend on the states only (D = 0).
    declared = any(u.dependencies for u in md.outputs)
    significant = np.count_nonzero(np.abs(exact) > 1e-9 * np.maximum(1.0, np.abs(difference).max(axis=0)))
    assert significant > 0 or not declared, f"{what}: the ModelStructure declares direct feedthrough, every derivative is zero"


@pytest.mark.parametrize("identifier", MODEL_IDENTIFIERS)
def test_directional_derivatives_equal_central_differences(identifier, tmp_path):
    from fmpy.fmi1 import FMICallException

    md, unzipdir = unpacked(identifier, tmp_path)
    fmu = started(md, unzipdir)
    try:
        if md.coSimulation.providesDirectionalDerivative:
            exact, difference = jacobians(fmu, md)
            assert_same(exact, difference, md, identifier)
        else:
            output = next(v.valueReference for v in md.modelVariables if v.causality == "output")
            known = next(v.valueReference for v in md.modelVariables if v.causality == "input")
            with pytest.raises(FMICallException):
                fmu.getDirectionalDerivative([output], [known], [1.0])
    finally:
        fmu.freeInstance()


def test_seated_human_with_the_nonlinear_pelvis_tissue(tmp_path):
    md, unzipdir = unpacked("SeatedHuman", tmp_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    assert md.coSimulation.providesDirectionalDerivative
    nonlinear = started(md, unzipdir, [(vr["pelvis_tissue_softening"], 2000.0)])
    linear = started(md, unzipdir)
    try:
        seat_fz = [fmu.getReal([vr["seat_Fz"]])[0] for fmu in (nonlinear, linear)]
        assert abs(seat_fz[0] - seat_fz[1]) > 1.0, f"seat_Fz {seat_fz}: the tissue law is not in force"
        exact, difference = jacobians(nonlinear, md)
        assert_same(exact, difference, md, "SeatedHuman, pelvis_tissue_softening = 2000")
        assert np.count_nonzero(np.abs(exact) > 1e-6) > 0
        exact_linear, _ = jacobians(linear, md)
        np.testing.assert_array_equal(exact, exact_linear)
    finally:
        nonlinear.freeInstance()
        linear.freeInstance()
