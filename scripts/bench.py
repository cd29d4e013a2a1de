#!/usr/bin/env python3
"""Speed report: `python3 scripts/bench.py` (with the fmu-tests venv's python, which has numpy
and scipy: `fmu-tests/.venv/bin/python scripts/bench.py`).

1. `cargo bench --bench step` (criterion; skipped with --no-cargo, then the last results in
   <target>/criterion are read): ns per doStep through the C API, real-time factor at 1 ms
   steps, ratio to the bare mat-vec floor, FRF evaluation rate; the call triples (1 in,
   1 out and 4 in, 14 out; linear and with the nonlinear tissue) against a C program of the
   same size that the script builds and runs (`scripts/step_floor.c`: dense and modal
   state matrix), and the retune of one stiffness. Then the same call triples, the C floor
   and the retunes once more, interleaved: each a program run alone, in turns, `--rounds`
   times (default 15), the best of each; on a shared machine whose speed drifts this ratio
   holds where the ratio of two benches run minutes apart does not.
2. The reference a researcher would write: the state-space model of `seated-human export`
   integrated by scipy.integrate.solve_ivp (BDF, analytic Jacobian) over a 10 s ride with
   the same piecewise-linear seat acceleration; the FMU runs the same ride through ctypes
   with first-order input derivatives. Prints the agreement and the speed ratio.
3. The calibration loop: `seated-human synth` writes a virtual-lab dataset (4 excitation
   levels × 64 s at 1 kHz, a 6 kg uncancelled fixture mass injected), `seated-human
   calibrate` fits it (Welch FRFs, base fit, every candidate effect, report); the wall-clock
   time of the whole command is printed (best of `--calibration-runs`, default 3).

It first builds what it measures, so it runs from a fresh clone: the release CLI
(`cargo build --release --bin seated-human`) and the linux64 SeatedHuman.fmu
(`cargo xtask fmu --platforms linux64`); both are quick when up to date.
"""

import argparse
import ctypes
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parent.parent
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
MULTIPLY_ADDS = 56 * 56 + 56 * 4 + 14 * 56 + 14 * 4
OUTPUTS = ["L3L4_Fc", "L3L4_Fs", "L4L5_Fc", "L4L5_Fs", "L5S1_Fc", "L5S1_Fs", "seat_Fx", "seat_Fz",
           "feet_Fx", "feet_Fz", "head_ax", "head_az", "pelvis_az", "torso_az"]


def estimate_ns(name):
    path = TARGET / "criterion" / name / "new" / "estimates.json"
    if not path.is_file():
        sys.exit(f"bench.py: no criterion result for {name} ({path}): run without --no-cargo, "
                 "or `cargo bench --bench step` first")
    doc = json.loads(path.read_text())
    return doc["mean"]["point_estimate"]


def seat_az(t):
    return 0.8 * np.sin(2 * np.pi * 4.0 * t) + 0.5 * np.sin(2 * np.pi * 1.3 * t + 0.4) + 0.3 * np.sin(2 * np.pi * 11.0 * t + 1.1)


def build_floor(directory):
    """scripts/step_floor.c built in `directory` with the system's C compiler (portable flags)."""
    exe = Path(directory) / "step_floor"
    subprocess.run([os.environ.get("CC", "cc"), "-O3", "-o", str(exe), str(ROOT / "scripts" / "step_floor.c")], check=True)
    return exe


def c_floor(floor):
    """The C floor `floor` run on all its cases: ns per exact first-order-hold step of 56
    states, dense and modal, 1 in/1 out and 4 in/14 out."""
    out = subprocess.run([str(floor)], capture_output=True, text=True, check=True).stdout
    return {k: float(v) for k, v in (line.split() for line in out.splitlines())}


def best_of_interleaved_runs(floor, rounds):
    """The call triples, the C floor `floor` and the retune timed in turns, `rounds` times,
    each run a program alone (examples/call_count.rs, examples/retune_count.rs, the floor
    with arguments); the best of each. A machine whose speed drifts (a shared host) moves
    all in a round alike, so the ratios hold where a ratio of two separate benches would not."""
    subprocess.run(["cargo", "build", "--release", "--example", "call_count", "--example", "retune_count"], cwd=ROOT, check=True)
    examples = TARGET / "release" / "examples"

    def timing(command, unit):
        # The floor prints "<value>"; the examples "<count> call triples, <value> ns each" and
        # "<count> retunes, <value> µs each".
        text = subprocess.run(command, capture_output=True, text=True, check=True).stdout
        words = text.rsplit(",", 1)[-1].split()
        try:
            if words[1:] == [unit, "each"] or (unit is None and len(words) == 1):
                return float(words[0])
        except (IndexError, ValueError):
            pass
        sys.exit(f"bench.py: {' '.join(command)} printed {text!r}, not a timing")

    runs = {
        "modal 1 in, 1 out": ([str(floor), "modal", "1", "1", "200000", "3"], None),
        "modal 4 in, 14 out": ([str(floor), "modal", "4", "14", "100000", "3"], None),
        "call 1 in, 1 out": ([str(examples / "call_count"), "300000"], "ns"),
        "call 4 in, 14 out": ([str(examples / "call_count"), "100000", "all"], "ns"),
        "retune stiffness": ([str(examples / "retune_count"), "200"], "µs"),
        "retune damping ratio": ([str(examples / "retune_count"), "200", "damping"], "µs"),
    }
    best = {name: math.inf for name in runs}
    for _ in range(rounds):
        for name, (command, unit) in runs.items():
            best[name] = min(best[name], timing(command, unit))
    print(f"  interleaved, best of {rounds} rounds (each case a program run alone, in turns):")
    for label, key in (("1 in, 1 out ", "1 in, 1 out"), ("4 in, 14 out", "4 in, 14 out")):
        call, modal = best["call " + key], best["modal " + key]
        print(f"    {label}: {call:7.1f} ns; modal floor {modal:6.1f} ns; ratio {call / modal:.2f} (goal ≤ 1.5)")
    print(f"    retune: pelvis_seat_axial_stiffness + one step {best['retune stiffness']:7.1f} µs (goal ≤ 150 µs), "
          f"damping_ratio_mode3 + one step {best['retune damping ratio']:7.1f} µs")


def call_triples_against_the_floor(same_run, rounds):
    """The call triples (fmi2SetReal + fmi2DoStep 1 ms + fmi2GetReal) against the C floor of the
    same run, and the retune."""
    with tempfile.TemporaryDirectory() as d:
        floor = build_floor(d)
        floor_ns = c_floor(floor)
        report_call_triples(floor_ns, same_run)
        if rounds > 0:
            best_of_interleaved_runs(floor, rounds)
    retune_ns = estimate_ns("fmi_retune_stiffness")
    print(f"retune: pelvis_seat_axial_stiffness set in step mode + one step: {retune_ns / 1e3:8.1f} µs (goal ≤ 150 µs)")
    damping_ns = estimate_ns("fmi_retune_damping_ratio")
    print(f"retune: damping_ratio_mode3 (the stiffness unchanged, the undamped modes kept) + one step: {damping_ns / 1e3:8.1f} µs")


def report_call_triples(floor, same_run):
    """The criterion times of the call triples against the C floor's times `floor`."""
    print("call triple SetReal + DoStep (1 ms) + GetReal through the C API, against a C program of the same size "
          "(scripts/step_floor.c, cc -O3):")
    if not same_run:
        print("  (--no-cargo: the call times are from the last cargo bench, the floor from now; "
              "the ratios compare two runs and may be off by the machine's drift)")
    triples = [("1 in, 1 out ", "fmi_call_1in_1out", "1_1", " (goal ≤ 500 ns)"),
               ("4 in, 14 out", "fmi_call_4in_14out", "4_14", "")]
    for label, bench, key, goal in triples:
        ns = estimate_ns(bench)
        tissue = estimate_ns(bench + "_tissue_law")
        dense, modal = floor["dense_" + key], floor["modal_" + key]
        print(f"  {label}: {ns:7.0f} ns{goal}; floor dense {dense:6.0f} ns, modal {modal:6.0f} ns; "
              f"ratio to the modal floor {ns / modal:.2f} (goal ≤ 1.5), to the dense floor {ns / dense:.2f}")
        print(f"    with the nonlinear pelvis tissue (150 1/m): {tissue:7.0f} ns (ratio to the linear call {tissue / ns:.2f})")


def build_what_is_measured():
    """The release CLI (the reference's model export, the calibration) and the packaged
    linux64 FMU (the ride through ctypes), built as a user builds them."""
    for command in (["cargo", "build", "--release", "--bin", "seated-human"], ["cargo", "xtask", "fmu", "--platforms", "linux64"]):
        print("bench.py: running " + " ".join(command), flush=True)
        subprocess.run(command, cwd=ROOT, check=True)


def main(run_cargo_bench, rounds):
    if run_cargo_bench:
        subprocess.run(["cargo", "bench", "--bench", "step"], cwd=ROOT, check=True)
    step_ns = estimate_ns("fmi_doStep_1ms")
    tissue_ns = estimate_ns("fmi_doStep_1ms_tissue_law")
    sim_ns = estimate_ns("simulator_step_and_outputs")
    floor_ns = estimate_ns("floor_matvec")
    frf_ns = estimate_ns("frf_200_frequencies")
    print(f"doStep (SetReal 2 + DoStep 1 ms + GetReal 14) through the C API: {step_ns:8.0f} ns")
    print(f"  real-time factor at 1 ms steps: {1e6 / step_ns:8.0f} × faster than real time")
    print(f"  with the nonlinear pelvis tissue (pelvis_tissue_softening = 150 1/m): {tissue_ns:8.0f} ns "
          f"(ratio to the linear doStep {tissue_ns / step_ns:.2f})")
    print(f"  simulator step + outputs (no FMI layer): {sim_ns:8.0f} ns")
    print(f"  mat-vec floor ({MULTIPLY_ADDS} multiply-adds, nalgebra gemv): {floor_ns:8.0f} ns "
          f"({MULTIPLY_ADDS / floor_ns:.2f} multiply-adds/ns)")
    print(f"  ratio doStep / floor: {step_ns / floor_ns:.2f} (goal ≤ 2); simulator / floor: {sim_ns / floor_ns:.2f}")
    print(f"FRF: 4 responses × 200 frequencies in {frf_ns / 1e6:.2f} ms = {200 / (frf_ns * 1e-9):.0f} frequencies/s "
          f"({4 * 200 / (frf_ns * 1e-9):.0f} FRF points/s)")
    call_triples_against_the_floor(run_cargo_bench, rounds)

    # --- reference implementation -------------------------------------------------------
    cli = TARGET / "release" / "seated-human"
    doc = json.loads(subprocess.run([str(cli), "export"], capture_output=True, text=True, check=True).stdout)
    ss = doc["state_space"]
    A, B, C, D = (np.atleast_2d(np.asarray(ss[k], dtype=float)) for k in "abcd")
    y0 = np.asarray(ss.get("y0", np.zeros(C.shape[0])), dtype=float).ravel()
    h, T = 1e-3, 10.0
    n_steps = int(round(T / h))
    grid = np.arange(n_steps + 1) * h
    samples = seat_az(grid)
    bz = B[:, 1]

    def rhs(t, x):
        return A @ x + bz * np.interp(t, grid, samples)

    started = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, T), np.zeros(A.shape[0]), method="BDF", jac=A, rtol=1e-8, atol=1e-12,
                    t_eval=grid[1:], max_step=h)
    scipy_s = time.perf_counter() - started
    assert sol.success, sol.message
    # outputs read after step k use the input value last set (samples[k]) for the feedthrough D u
    y_ref = (C @ sol.y).T + np.outer(samples[:-1], D[:, 1]) + y0

    # --- the FMU through ctypes -----------------------------------------------------------
    fmu = TARGET / "fmu" / "SeatedHuman.fmu"
    with tempfile.TemporaryDirectory() as d, zipfile.ZipFile(fmu) as z:
        z.extractall(d)
        md = (Path(d) / "modelDescription.xml").read_text()
        guid = md.split('guid="', 1)[1].split('"', 1)[0]
        lib = ctypes.CDLL(str(Path(d) / "binaries" / "linux64" / "SeatedHuman.so"))
        lib.fmi2Instantiate.restype = ctypes.c_void_p
        lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
        for f in ["fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2DoStep",
                  "fmi2SetReal", "fmi2GetReal", "fmi2SetRealInputDerivatives", "fmi2FreeInstance"]:
            getattr(lib, f).argtypes = None
        lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        lib.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_double, ctypes.c_int, ctypes.c_double]
        c = ctypes.c_void_p(lib.fmi2Instantiate(b"bench", 1, guid.encode(), None, None, 0, 0))
        vrs = {}
        import re
        for m in re.finditer(r'name="([^"]+)" valueReference="(\d+)"', md):
            vrs[m.group(1)] = int(m.group(2))
        assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0
        assert lib.fmi2EnterInitializationMode(c) == 0 and lib.fmi2ExitInitializationMode(c) == 0
        vin = (ctypes.c_uint * 1)(vrs["seat_az"])
        vout = (ctypes.c_uint * 14)(*[vrs[o] for o in OUTPUTS])
        one = (ctypes.c_int * 1)(1)
        yv = (ctypes.c_double * 14)()
        val, der = (ctypes.c_double * 1)(), (ctypes.c_double * 1)()
        y_fmu = np.empty((n_steps, 14))
        started = time.perf_counter()
        for k in range(n_steps):
            val[0] = samples[k]
            der[0] = (samples[k + 1] - samples[k]) / h
            lib.fmi2SetReal(c, vin, ctypes.c_size_t(1), val)
            lib.fmi2SetRealInputDerivatives(c, vin, ctypes.c_size_t(1), one, der)
            lib.fmi2DoStep(c, k * h, h, 1)
            lib.fmi2GetReal(c, vout, ctypes.c_size_t(14), yv)
            y_fmu[k] = yv[:]
        ctypes_s = time.perf_counter() - started
        lib.fmi2FreeInstance(c)
    order = [doc_name for doc_name in OUTPUTS]
    names = [s["name"] if isinstance(s, dict) else s for s in ss.get("outputs", OUTPUTS)] or OUTPUTS
    idx = [names.index(o) for o in order]
    y_ref = y_ref[:, idx]
    dyn = y_ref - y0[idx]
    scale = np.max(np.abs(dyn), axis=0)
    err = np.max(np.abs(y_fmu - y_ref), axis=0) / scale
    worst = int(np.argmax(err))
    fmu_native_s = n_steps * step_ns * 1e-9
    print(f"10 s ride, 1 kHz, seat_az sum of sines, piecewise-linear input:")
    print(f"  scipy solve_ivp (BDF, analytic Jacobian, rtol 1e-8, atol 1e-12): {scipy_s:.2f} s")
    print(f"  FMU: {fmu_native_s * 1e3:.1f} ms native (criterion doStep × {n_steps}), {ctypes_s:.2f} s driven from Python/ctypes")
    print(f"  agreement: largest deviation {err[worst] * 100:.4f} % of the dynamic peak ({OUTPUTS[worst]}); "
          f"all outputs within {'0.1 %' if err.max() < 1e-3 else 'NOT 0.1 %'}")
    print(f"  speed ratio scipy / FMU native: {scipy_s / fmu_native_s:.0f}×; scipy / FMU via ctypes: {scipy_s / ctypes_s:.1f}×")


CALIBRATION_CASES = [
    # (description, synth options): 3 records of 64 s (2 random levels and a sweep) with
    # several effects at once, at the lowest and highest sampling rate of the issue.
    ("cushion 1.2e5 N/m, 600 N·s/m, 3 kg + force gain 1.05, 128 Hz",
     ["--effect", "seat_contact_compliance", "--effect-values", "1.2e5,600,3",
      "--effect", "measurement_gain", "--effect-values", "1.05", "--channel", "force", "--sample-rate", "128"]),
    ("accelerometer low-pass 15 Hz + fixture mass 6 kg, 500 Hz",
     ["--effect", "sensor_filter", "--effect-values", "15", "--channel", "acceleration",
      "--effect", "measurement_mass", "--effect-values", "6", "--sample-rate", "500"]),
]


def calibration_timing(cli, runs):
    """Wall-clock time of `seated-human calibrate` (the whole run: Welch FRFs, base fit, every
    stage of candidates of the library on both channels, report) on 3-record datasets."""
    for description, options in CALIBRATION_CASES:
        with tempfile.TemporaryDirectory() as d:
            data = Path(d) / "data"
            subprocess.run([str(cli), "synth", *options, "--levels", "0.5,2", "--duration", "64",
                            "--seed", "3", "--out", str(data)], check=True, capture_output=True)
            times = []
            for i in range(runs):
                out = Path(d) / f"out{i}"
                started = time.perf_counter()
                subprocess.run([str(cli), "calibrate", str(data), "--out", str(out), "--quiet"], check=True, capture_output=True)
                times.append(time.perf_counter() - started)
            summary = json.loads((out / "summary.json").read_text())
        effects = " + ".join(f"{e['class']}@{e['channel']}" if e["channel"] else e["class"] for e in summary["effects"])
        print(f"calibration, {description} (3 records × 64 s):")
        print(f"  wall {min(times):.2f} s (best of {runs}; all: {', '.join(f'{t:.2f}' for t in times)}; target ≤ 15 s on 2 cores); "
              f"decision {summary['decision']}: {effects or summary['effect_class']}, "
              f"error {summary['error_before']:.4f} → {summary['error_after']:.4f}, {len(summary['candidates'])} candidates")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Speed report of SeatedHuman (see the module documentation).")
    parser.add_argument("--no-cargo", action="store_true", help="reuse the last criterion results instead of running cargo bench")
    parser.add_argument("--calibration-runs", type=int, default=3, metavar="N",
                        help="repetitions of each calibration timing (best of N; 0 skips them; default 3)")
    parser.add_argument("--rounds", type=int, default=15, metavar="N",
                        help="rounds of the interleaved runs of the call triples, the C floor and the retunes "
                             "(best of N; 0 skips them; default 15)")
    arguments = parser.parse_args()
    if arguments.calibration_runs < 0:
        parser.error(f"--calibration-runs must be 0 or more, not {arguments.calibration_runs}")
    if arguments.rounds < 0:
        parser.error(f"--rounds must be 0 or more, not {arguments.rounds}")
    build_what_is_measured()
    main(not arguments.no_cargo, arguments.rounds)
    if arguments.calibration_runs > 0:
        calibration_timing(TARGET / "release" / "seated-human", arguments.calibration_runs)
