"""The manoeuvre benchmark through fmpy: the packaged gearbox FMU driven every 1 ms by a Python
master in the five manoeuvres of benches/manoeuvres.rs (steady at rated, run-up from rest, +30 %
load step, propeller emergence, crash stop to astern), both mesh models, and the cost of saving
and restoring an FMU state. Prints figures, asserts nothing.

    .venv/bin/python benches/fmu_manoeuvres.py out/EncasedDifferentialGearbox.fmu [SECONDS]
        [--baseline OTHER.fmu]

The master: a proportional-integral governor on the input speed (full torque at 5 % error, the
integral's time constant 2 s, limited to +-1.1 x rated (so that it holds rated speed against the
losses), the integral held while the limit acts) and a
propeller Q = k w|w| on the step-mean output speed, with the README's shaft line (20 / 5000
kg m^2). Each averaged manoeuvre runs SECONDS (default 10) simulated seconds, the resolved one
a tenth of that (its rate per simulated second is the baseline). "master" is the same loop's
getReal/setReal calls without the doStep, timed apart, so "doStep" is the FMU's share with
fmpy's call into it. With --baseline, the averaged model of another build of the FMU (e.g. the
previous commit's, packaged the same way) runs the same manoeuvres in the same run, and its
us/doStep and the ratio are printed beside.
"""

import os
import sys
import time

# NumPy (through fmpy) would start BLAS threads that spin on the other core and count as CPU time.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

RATED_SPEED = 314.159  # input [rad/s], 3000 r/min
RATED_TORQUE = 3183.0  # input [N m], 1 MW
LIMIT = 1.1 * RATED_TORQUE  # the engine's torque limit
PROPELLER = 30.95  # k [N m s^2/rad^2] on the output: rated load at rated speed
H = 1e-3

MANOEUVRES = [
    # name, set-point share of rated speed at t, load factor at t, from rest
    ("steady", lambda t: 1.0, lambda t: 1.0, False),
    ("run-up", lambda t: 1.0, lambda t: 1.0, True),
    ("load-step", lambda t: 1.0, lambda t: 1.0 if t < 1.0 else 1.3, False),
    ("emergence", lambda t: 1.0, lambda t: 0.3 if 1.0 <= t < 1.5 else 1.0, False),
    ("crash-stop", lambda t: 1.0 if t < 1.0 else -1.0, lambda t: 1.0, False),
]


def instance(path, md, directory, mesh_model, from_rest):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=directory,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bench",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr["mesh_model"], vr["speed_mode"]], [mesh_model, 1])
    fmu.setReal(
        [vr["input_inertia"], vr["output_inertia"], vr["initial_speed"]],
        [20.0, 5000.0, 0.0 if from_rest else RATED_SPEED],
    )
    fmu.exitInitializationMode()
    return fmu, vr


def run(path, md, directory, mesh_model, manoeuvre, duration):
    name, set_point, load, from_rest = manoeuvre
    fmu, vr = instance(path, md, directory, mesh_model, from_rest)
    gain = RATED_TORQUE / (0.05 * RATED_SPEED)
    integral = 0.0 if from_rest else RATED_TORQUE
    inputs = [vr["input_torque"], vr["load_torque"]]
    speeds = [vr["input_speed"], vr["output_speed_mean"]]
    t, steps, stepping = 0.0, 0, 0.0
    cpu0 = time.process_time()
    while t < duration - 0.5 * H:
        w_in, w_out = fmu.getReal(speeds)
        error = set_point(t) * RATED_SPEED - w_in
        demand = integral + gain * error
        engine = max(-LIMIT, min(LIMIT, demand))
        if demand == engine:
            integral += gain / 2.0 * error * H
        fmu.setReal(inputs, [engine, load(t) * PROPELLER * w_out * abs(w_out)])
        c = time.process_time()
        fmu.doStep(t, H)
        stepping += time.process_time() - c
        t += H
        steps += 1
    cpu = time.process_time() - cpu0
    fmu.terminate()
    fmu.freeInstance()
    return cpu, stepping, steps


def state_cost(path, md, directory, mesh_model, repeats=50):
    fmu, _ = instance(path, md, directory, mesh_model, False)
    t = 0.0
    for _ in range(50):
        fmu.doStep(t, H)
        t += H
    c = time.process_time()
    for _ in range(repeats):
        s = fmu.getFMUstate()
        fmu.setFMUstate(s)
        fmu.freeFMUstate(s)
    cost = (time.process_time() - c) / repeats
    fmu.terminate()
    fmu.freeInstance()
    return cost


def main():
    args = sys.argv[1:]
    baseline = None
    if "--baseline" in args:
        i = args.index("--baseline")
        baseline = args[i + 1]
        del args[i : i + 2]
    path = args[0]
    seconds = float(args[1]) if len(args) > 1 else 10.0
    md = read_model_description(path)
    directory = extract(path)
    other = None
    if baseline is not None:
        other = (baseline, read_model_description(baseline), extract(baseline))
    print(
        f"{'manoeuvre':<11} {'model':<9} {'sim [s]':>8} {'CPU [s]':>8} {'sim s/s':>8} "
        f"{'us/doStep':>10} {'master us':>10} {'vs resolved':>12}"
        + (f" {'baseline us':>12} {'vs baseline':>12}" if other else "")
    )
    for m in MANOEUVRES:
        figures = {}
        for model, mesh_model, duration in (
            ("resolved", 0, seconds / 10.0),
            ("averaged", 1, seconds),
        ):
            cpu, stepping, steps = run(path, md, directory, mesh_model, m, duration)
            figures[model] = (duration, cpu, stepping, steps)
        base = figures["resolved"][0] / figures["resolved"][1]
        for model, (duration, cpu, stepping, steps) in figures.items():
            rate = duration / cpu
            line = (
                f"{m[0]:<11} {model:<9} {duration:>8.1f} {cpu:>8.3f} {rate:>8.1f} "
                f"{stepping / steps * 1e6:>10.1f} {(cpu - stepping) / steps * 1e6:>10.1f} "
                f"{rate / base:>12.2f}"
            )
            if other and model == "averaged":
                _, b_stepping, b_steps = run(*other, 1, m, duration)
                ours, theirs = stepping / steps, b_stepping / b_steps
                line += f" {theirs * 1e6:>12.1f} {theirs / ours:>12.2f}"
            print(line)
    for model, mesh_model in (("resolved", 0), ("averaged", 1)):
        cost = state_cost(path, md, directory, mesh_model)
        print(f"FMU state get + set, {model}: {cost * 1e3:.2f} ms")


if __name__ == "__main__":
    main()
