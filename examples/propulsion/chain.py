"""The propulsion chain: engine -> gearbox -> propeller -> hull, as four FMUs coupled at a fixed
communication step, run by fmpy (this file's master) or by libcosim (OspSystemStructure.xml, the
Open Simulation Platform's master, through libcosimpy). Both are Jacobi masters: every FMU steps
from the same communication point with the inputs of the previous one, then outputs go to inputs.

    python examples/propulsion/chain.py --fmus DIR [--out DIR] [--master fmpy|libcosim|both]
                                        [--scenario NAME ...] [--no-plot]
    python examples/propulsion/chain.py --fmus DIR --bench SECONDS

DIR holds EncasedDifferentialGearbox.fmu, Engine.fmu, Propeller.fmu and Hull.fmu (with their
*_OspModelDescription.xml; `edgt package --partners --out DIR` writes them) and, for libcosim, a
copy of OspSystemStructure.xml. Each scenario writes <out>/<scenario>-<master>.csv (SI units, one
row per communication step) and <scenario>-<master>.png, and prints its figures.

The connections are those the gearbox's coupling section recommends: torques forward, step-mean
speeds back, the shaft-line inertias on the gearbox (engine and flywheel 20 kg m^2 on the input,
propeller with entrained water and shafting 400 kg m^2 on the output), the gearbox in free speed
mode, a 1 ms communication step.
"""

from __future__ import annotations

import argparse
import csv
import math
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
STEP = 1e-3
RATED = 3000 * math.pi / 30
MODELS = {
    "engine": "Engine",
    "gearbox": "EncasedDifferentialGearbox",
    "propeller": "Propeller",
    "hull": "Hull",
}
# (source, output, target, input): what the OSP ports of OspSystemStructure.xml connect.
CONNECTIONS = [
    ("engine", "torque", "gearbox", "input_torque"),
    ("gearbox", "input_speed_mean", "engine", "shaft_speed"),
    ("propeller", "torque", "gearbox", "load_torque"),
    ("gearbox", "output_speed_mean", "propeller", "shaft_speed"),
    ("propeller", "hull_thrust", "hull", "thrust"),
    ("hull", "ship_speed", "propeller", "ship_speed"),
]
# The InitialValues of OspSystemStructure.xml (the fmpy master sets the same).
SHAFT_LINE = {"gearbox": {"speed_mode": 1, "input_inertia": 20.0, "output_inertia": 400.0}}


@dataclass
class Scenario:
    name: str
    duration: float
    text: str
    initial: dict = field(default_factory=dict)
    # (time, model, variable, value), applied at the first communication point >= time.
    events: list = field(default_factory=list)


def scenarios() -> dict[str, Scenario]:
    """The start values of the four FMUs are their common design point: 1 MW at 3000 r/min,
    the ship at the speed where the propeller absorbs it. The scenarios start there unless
    they say otherwise."""
    rest = {
        "gearbox": {"initial_speed": 0.0, "input_torque": 0.0, "load_torque": 0.0},
        "engine": {"shaft_speed": 0.0},
        "propeller": {"shaft_speed": 0.0, "ship_speed": 0.0},
        "hull": {"initial_ship_speed": 0.0},
    }
    return {
        s.name: s
        for s in [
            Scenario(
                "run_up",
                90.0,
                "start from rest in harbour: the starter cranks, the engine fires at 12 % speed, the "
                "governor runs up to rated on the torque limit while the ship gathers way",
                initial=rest,
            ),
            Scenario(
                "set_point_change",
                20.0,
                "at design speed the governor set-point drops to 85 % at t = 1 s",
                events=[(1.0, "engine", "speed_set_point", 0.85 * RATED)],
            ),
            Scenario(
                "propeller_emergence",
                10.0,
                "in a seaway the propeller emerges: 20 % immersion for 2 s from t = 2 s",
                events=[(2.0, "propeller", "immersion", 0.2), (4.0, "propeller", "immersion", 1.0)],
            ),
            Scenario(
                "crash_stop",
                30.0,
                "full ahead to full astern: the set-point reverses at t = 2 s, the reversing gear declutches "
                "(fuel cut, the shaft coasts on the propeller for the 2 s neutral time), engages astern (the "
                "slipping clutch brakes the shaft with the engine's torque) and the engine drives the shaft astern",
                events=[(2.0, "engine", "speed_set_point", -RATED)],
            ),
        ]
    }


# ------------------------------------------------------------------------------------------
# What is recorded: (column, model, variable). Units SI (rad/s, N m, N, m/s, W).

SIGNALS = [
    ("engine_speed", "gearbox", "input_speed_mean"),
    ("propeller_speed", "gearbox", "output_speed_mean"),
    ("set_point", "engine", "speed_set_point"),
    ("engine_torque", "engine", "torque"),
    ("torque_limit", "engine", "torque_limit"),
    ("braking_limit", "engine", "braking_limit"),
    ("gear", "engine", "gear"),
    ("engine_power", "engine", "power"),
    ("gearbox_output_torque", "gearbox", "output_torque"),
    ("gearbox_power_loss", "gearbox", "power_loss_total"),
    ("gearbox_efficiency", "gearbox", "efficiency"),
    ("propeller_torque", "propeller", "torque"),
    ("propeller_power", "propeller", "power"),
    ("thrust", "propeller", "thrust"),
    ("hull_thrust", "propeller", "hull_thrust"),
    ("advance_ratio", "propeller", "advance_ratio"),
    ("immersion", "propeller", "immersion"),
    ("ship_speed", "hull", "ship_speed"),
    ("resistance", "hull", "resistance"),
    ("static_mesh_force_differential", "gearbox", "static_mesh_force_differential"),
    ("static_mesh_force_encased", "gearbox", "static_mesh_force_encased"),
]
STAGES = ("differential", "encased")


def mesh_names(variables) -> dict[str, list[str]]:
    """mesh_force_{stage}_{external|internal}_{i} of the gearbox, by stage."""
    return {
        stage: sorted(
            v[len("mesh_force_") :]
            for v in variables
            if v.startswith(f"mesh_force_{stage}_") and not v.startswith("mesh_force_rms")
        )
        for stage in STAGES
    }


def columns(meshes) -> list[str]:
    cols = ["time"] + [c for c, _, _ in SIGNALS]
    for stage in STAGES:
        cols += [f"mesh_force_mean_{stage}", f"mesh_force_max_{stage}", f"mesh_force_min_{stage}"]
    return cols + ["contact_loss"]


def row(t, values, meshes) -> dict:
    """One CSV row from `values[(model, variable)]`: the signals, and per stage the mean of its
    mesh forces and the envelope (per-step extremes over every mesh of the stage)."""
    r = {"time": t}
    for c, m, v in SIGNALS:
        r[c] = values[(m, v)]
    for stage in STAGES:
        names = meshes[stage]
        r[f"mesh_force_mean_{stage}"] = sum(values[("gearbox", "mesh_force_" + n)] for n in names) / len(names)
        r[f"mesh_force_max_{stage}"] = max(values[("gearbox", "mesh_force_max_" + n)] for n in names)
        r[f"mesh_force_min_{stage}"] = min(values[("gearbox", "mesh_force_min_" + n)] for n in names)
    r["contact_loss"] = values[("gearbox", "contact_loss")]
    return r


def wanted(meshes) -> list[tuple[str, str]]:
    w = {(m, v) for _, m, v in SIGNALS} | {("gearbox", "contact_loss")}
    for names in meshes.values():
        for n in names:
            w |= {("gearbox", f"mesh_force_{n}"), ("gearbox", f"mesh_force_max_{n}"), ("gearbox", f"mesh_force_min_{n}")}
    return sorted(w)


# ------------------------------------------------------------------------------------------
# The fmpy master.


class FmpyChain:
    def __init__(self, fmu_dir: Path, scenario: Scenario, step: float = STEP):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.step_size = step
        self.slaves, self.refs, self.types, self.dirs = {}, {}, {}, []
        for model, ident in MODELS.items():
            path = fmu_dir / f"{ident}.fmu"
            md = read_model_description(str(path))
            unzipped = extract(str(path))
            self.dirs.append(unzipped)
            s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=ident, instanceName=model)
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            self.slaves[model] = s
            self.refs[model] = {v.name: v.valueReference for v in md.modelVariables}
            self.types[model] = {v.name: v.type for v in md.modelVariables}
        self.meshes = mesh_names(self.refs["gearbox"])
        self.wanted = wanted(self.meshes)
        for model, values in _merge(SHAFT_LINE, scenario.initial).items():
            for name, value in values.items():
                self.set(model, name, value)
        for s in self.slaves.values():
            s.enterInitializationMode()
        # Propagate the initial values through the connections as libcosim does (N rounds).
        for _ in range(len(self.slaves)):
            self.transfer()
        for s in self.slaves.values():
            s.exitInitializationMode()
        self.transfer()
        self.time = 0.0
        self.stepped = False

    def set(self, model, name, value):
        s, vr = self.slaves[model], self.refs[model][name]
        if self.types[model][name] == "Integer":
            s.setInteger([vr], [int(value)])
        else:
            s.setReal([vr], [float(value)])

    def get(self, model, name):
        s, vr = self.slaves[model], self.refs[model][name]
        if self.types[model][name] == "Integer":
            return s.getInteger([vr])[0]
        return s.getReal([vr])[0]

    def read(self, model, names):
        return [self.get(model, n) for n in names]

    def transfer(self):
        outs = [self.get(src, out) for src, out, _, _ in CONNECTIONS]
        for (_, _, dst, inp), v in zip(CONNECTIONS, outs):
            self.set(dst, inp, v)

    def advance(self):
        """One communication step. As in libcosim, the outputs go to the inputs just before the
        next step, so what `values` reads after a step is what the FMUs returned from it."""
        if self.stepped:
            self.transfer()
        for s in self.slaves.values():
            s.doStep(currentCommunicationPoint=self.time, communicationStepSize=self.step_size)
        self.time = round((self.time + self.step_size) / self.step_size) * self.step_size
        self.stepped = True

    def values(self):
        by_model = {}
        for m, v in self.wanted:
            by_model.setdefault(m, []).append(v)
        out = {}
        for m, names in by_model.items():
            reals = [n for n in names if self.types[m][n] == "Real"]
            vals = self.slaves[m].getReal([self.refs[m][n] for n in reals])
            out.update({(m, n): x for n, x in zip(reals, vals)})
            for n in names:
                if self.types[m][n] == "Integer":
                    out[(m, n)] = self.get(m, n)
        return out

    def close(self):
        for s in self.slaves.values():
            s.terminate()
            s.freeInstance()
        for d in self.dirs:
            shutil.rmtree(d, ignore_errors=True)


# ------------------------------------------------------------------------------------------
# The libcosim master (OspSystemStructure.xml in the FMU directory).


class LibcosimChain:
    def __init__(self, fmu_dir: Path, scenario: Scenario, step: float = STEP):
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimManipulator import CosimManipulator
        from libcosimpy.CosimObserver import CosimObserver

        log_output_level(CosimLogLevel.WARNING)
        config = fmu_dir / "OspSystemStructure.xml"
        if not config.exists():
            shutil.copy(HERE / "OspSystemStructure.xml", config)
        self.ex = CosimExecution.from_osp_config_file(str(config))
        self.step_size = step
        self.index = {m: self.ex.slave_index_from_instance_name(m) for m in MODELS}
        self.refs, self.types = {}, {}
        for m, i in self.index.items():
            vs = self.ex.slave_variables(i)
            self.refs[m] = {v.name.decode(): v.reference for v in vs}
            self.types[m] = {v.name.decode(): v.type for v in vs}
        self.meshes = mesh_names(self.refs["gearbox"])
        self.wanted = wanted(self.meshes)
        for model, values in scenario.initial.items():
            for name, value in values.items():
                i, vr = self.index[model], self.refs[model][name]
                if name in ("speed_mode", "run"):
                    self.ex.integer_initial_value(i, vr, int(value))
                else:
                    self.ex.real_initial_value(i, vr, float(value))
        self.observer = CosimObserver.create_last_value()
        self.ex.add_observer(self.observer)
        self.manipulator = CosimManipulator.create_override()
        self.ex.add_manipulator(self.manipulator)
        self.time = 0.0
        self.by_model = {}
        for m, v in self.wanted:
            self.by_model.setdefault(m, []).append(v)
        integer = 1  # libcosim's variable type code of an Integer
        self.ints = {m: [n for n in names if self.types[m][n] == integer] for m, names in self.by_model.items()}

    def set(self, model, name, value):
        self.manipulator.slave_real_values(self.index[model], [self.refs[model][name]], [float(value)])

    def advance(self):
        if not self.ex.step(1):
            from libcosimpy.CosimLogging import get_last_error_message  # noqa: F401

            raise RuntimeError("libcosim: the step failed")
        self.time = round((self.time + self.step_size) / self.step_size) * self.step_size

    def read(self, model, names):
        return self.observer.last_real_values(self.index[model], [self.refs[model][n] for n in names])

    def values(self):
        out = {}
        for m, names in self.by_model.items():
            reals = [n for n in names if n not in self.ints[m]]
            vals = self.observer.last_real_values(self.index[m], [self.refs[m][n] for n in reals])
            out.update({(m, n): x for n, x in zip(reals, vals)})
            if self.ints[m]:
                ivals = self.observer.last_integer_values(self.index[m], [self.refs[m][n] for n in self.ints[m]])
                out.update({(m, n): x for n, x in zip(self.ints[m], ivals)})
        return out

    def close(self):
        del self.ex


def _merge(a, b):
    out = {m: dict(v) for m, v in a.items()}
    for m, v in b.items():
        out.setdefault(m, {}).update(v)
    return out


MASTERS = {"fmpy": FmpyChain, "libcosim": LibcosimChain}


# ------------------------------------------------------------------------------------------
# Running a scenario.


# Gearbox parameters a check needs (read after the first step).
PARAMETERS = ["ratio", "train_inertia_input", "input_inertia", "output_inertia"]


@dataclass
class Result:
    scenario: Scenario
    master: str
    rows: list
    wall: float
    gearbox: dict

    def column(self, name):
        return [r[name] for r in self.rows]

    def run_up_time(self, fraction=0.5):
        """First time the engine speed reaches `fraction` of rated (None if never)."""
        for r in self.rows:
            if r["engine_speed"] >= fraction * RATED:
                return r["time"]
        return None

    def first_time(self, condition):
        """First recorded time at which `condition(row)` holds (None if never)."""
        return next((r["time"] for r in self.rows if condition(r)), None)

    def least_torque_ahead(self):
        """The least engine torque while the shaft turns ahead on a positive set-point (a diesel
        brakes at most with its friction torque there)."""
        ahead = [r["engine_torque"] for r in self.rows if r["engine_speed"] > 0 and r["set_point"] > 0]
        return min(ahead) if ahead else None


def run(
    fmu_dir: Path, scenario: Scenario, master: str = "fmpy", step: float = STEP, duration=None, record=True
) -> Result:
    chain = MASTERS[master](fmu_dir, scenario, step)
    events = sorted(scenario.events)
    end = scenario.duration if duration is None else duration
    n = int(round(end / step))
    rows, gearbox = [], {}
    start = time.perf_counter()
    try:
        for _ in range(n):
            while events and events[0][0] <= chain.time + 1e-9:
                _, model, name, value = events.pop(0)
                chain.set(model, name, value)
            chain.advance()
            if record or not rows:
                rows.append(row(chain.time, chain.values(), chain.meshes))
            if not gearbox:
                gearbox = dict(zip(PARAMETERS, chain.read("gearbox", PARAMETERS)))
    finally:
        wall = time.perf_counter() - start
        chain.close()
    return Result(scenario, master, rows, wall, gearbox)


def write_csv(result: Result, path: Path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(result.rows[0].keys()))
        w.writeheader()
        w.writerows(result.rows)


def plot(result: Result, path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result.column("time")
    rpm = 30 / math.pi
    fig, ax = plt.subplots(4, 1, figsize=(10, 12), sharex=True)
    ax[0].plot(t, [x * rpm for x in result.column("engine_speed")], label="engine (gearbox input, step mean)")
    ax[0].plot(t, [x * rpm for x in result.column("set_point")], "--", label="governor set-point")
    ax0b = ax[0].twinx()
    ax0b.plot(t, [x * rpm for x in result.column("propeller_speed")], color="C2", label="propeller (gearbox output)")
    # The right axes are the left ones through the gear ratio: the curves coincide when the
    # shaft line turns as one rigid body and the torques balance.
    ratio = result.gearbox["ratio"]
    lo, hi = ax[0].get_ylim()
    lo, hi = min(lo, min(result.column("propeller_speed")) * rpm * ratio), max(hi, max(result.column("propeller_speed")) * rpm * ratio)
    ax[0].set_ylim(lo, hi)
    ax0b.set_ylim(lo / ratio, hi / ratio)
    ax[0].set_ylabel("engine speed [r/min]")
    ax0b.set_ylabel(f"propeller speed [r/min] (left / {ratio:.3f})")
    ax[0].legend(loc="lower left")
    ax0b.legend(loc="lower right")
    ax[1].plot(t, [x / 1e3 for x in result.column("engine_torque")], label="engine torque")
    # The fuel band in the engaged gear's sense (both 0 in neutral): smoke limit and friction braking.
    gear = result.column("gear")
    ax[1].plot(t, [g * x / 1e3 for g, x in zip(gear, result.column("torque_limit"))], "--", label="torque limit (engaged sense)")
    ax[1].plot(t, [-g * x / 1e3 for g, x in zip(gear, result.column("braking_limit"))], ":", color="C1", label="braking limit (fuel cut)")
    ax1b = ax[1].twinx()
    ax1b.plot(t, [x / 1e3 for x in result.column("propeller_torque")], color="C2", label="propeller torque")
    lo, hi = ax[1].get_ylim()
    q = [x / 1e3 / ratio for x in result.column("propeller_torque")]
    lo, hi = min(lo, min(q)), max(hi, max(q))
    ax[1].set_ylim(lo, hi)
    ax1b.set_ylim(lo * ratio, hi * ratio)
    ax[1].set_ylabel("engine torque [kN m]")
    ax1b.set_ylabel(f"propeller torque [kN m] (left x {ratio:.3f})")
    ax[1].legend(loc="lower left")
    ax1b.legend(loc="lower right")
    ax[2].plot(t, result.column("ship_speed"), label="ship speed")
    ax2b = ax[2].twinx()
    ax2b.plot(t, [x / 1e3 for x in result.column("hull_thrust")], color="C1", label="thrust T(1-t)")
    ax2b.plot(t, [x / 1e3 for x in result.column("resistance")], "--", color="C3", label="resistance")
    ax[2].set_ylabel("ship speed [m/s]")
    ax2b.set_ylabel("force [kN]")
    ax[2].legend(loc="lower left")
    ax2b.legend(loc="lower right")
    for stage, color in zip(STAGES, ("C0", "C3")):
        lo = [x / 1e3 for x in result.column(f"mesh_force_min_{stage}")]
        hi = [x / 1e3 for x in result.column(f"mesh_force_max_{stage}")]
        ax[3].fill_between(t, lo, hi, color=color, alpha=0.3, label=f"{stage} stage: envelope of every mesh")
        ax[3].plot(t, [x / 1e3 for x in result.column(f"static_mesh_force_{stage}")], color=color, lw=0.8, label=f"{stage} stage: static T/(N r_b)")
    ax[3].set_ylabel("mesh force [kN]")
    ax[3].set_xlabel("time [s]")
    ax[3].legend(loc="lower left", fontsize=8)
    fig.suptitle(f"{result.scenario.name} ({result.master}): {result.scenario.text}", fontsize=9, wrap=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summary(result: Result) -> str:
    last = result.rows[-1]
    simulated = last["time"]
    parts = [
        f"{result.scenario.name:20s} {result.master:8s} {simulated:6.1f} s simulated in {result.wall:6.1f} s wall "
        f"({result.wall / simulated:.2f} wall s per simulated s)",
        f"engine {last['engine_speed'] * 30 / math.pi:7.1f} r/min, propeller {last['propeller_speed'] * 30 / math.pi:6.1f} r/min, "
        f"ship {last['ship_speed']:.2f} m/s",
    ]
    t_up = result.run_up_time()
    if result.scenario.name == "run_up" and t_up is not None:
        parts.append(f"50 % rated speed at {t_up:.3f} s")
    least = result.least_torque_ahead()
    if least is not None:
        parts.append(f"least engine torque running ahead {least / 1e3:.3f} kN m")
    if result.scenario.name == "crash_stop":
        neutral = result.first_time(lambda r: r["gear"] == 0)
        astern = result.first_time(lambda r: r["gear"] < 0)
        zero = result.first_time(lambda r: r["engine_speed"] <= 0)
        half = result.first_time(lambda r: r["engine_speed"] <= -0.5 * RATED)
        at = lambda t: "never" if t is None else f"{t:.3f} s"  # noqa: E731
        parts.append(
            f"neutral at {at(neutral)}, astern clutch at {at(astern)}, shaft through zero at {at(zero)}, "
            f"50 % astern at {at(half)}"
        )
    return "; ".join(parts)


def gearbox_alone(fmu_dir: Path, seconds: float, step: float = STEP) -> float:
    """Wall seconds of the gearbox FMU alone through fmpy at the design point (free speed,
    balanced start torques, the chain's inertias and step): the baseline of `bench`."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    ident = MODELS["gearbox"]
    path = fmu_dir / f"{ident}.fmu"
    md = read_model_description(str(path))
    unzipped = extract(str(path))
    refs = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=ident, instanceName="alone")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setInteger([refs["speed_mode"]], [1])
    s.setReal([refs["input_inertia"], refs["output_inertia"]], [20.0, 400.0])
    s.enterInitializationMode()
    s.exitInitializationMode()
    start = time.perf_counter()
    t = 0.0
    for k in range(int(round(seconds / step))):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        t = (k + 1) * step
    wall = time.perf_counter() - start
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    return wall


def bench(fmu_dir: Path, seconds: float):
    """The whole chain's run-up from rest against the gearbox alone at the design point, both
    measured in this run; the FMU's own benchmark (BENCHMARKS.md) has a run-up at 1.18 x a
    run at constant speed, which predicts the chain's stepping cost."""
    alone = gearbox_alone(fmu_dir, seconds)
    print(f"gearbox alone, design point (fmpy)      {alone / seconds:.3f} wall s per simulated s (1.00)")
    print(f"predicted run-up (x 1.18)               {1.18 * alone / seconds:.3f} wall s per simulated s (1.18)")
    for master in ("fmpy", "libcosim"):
        for record in (False, True):
            r = run(fmu_dir, scenarios()["run_up"], master, duration=seconds, record=record)
            what = "stepping and recording" if record else "stepping only"
            print(
                f"chain run-up from rest, {master:8s} {what:22s} {r.wall / seconds:.3f} wall s per simulated s "
                f"({r.wall / alone:.2f})",
                flush=True,
            )


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--fmus", type=Path, required=True, help="directory with the four FMUs")
    p.add_argument("--out", type=Path, default=None, help="directory for CSV and PNG (default: --fmus)")
    p.add_argument("--master", choices=["fmpy", "libcosim", "both"], default="fmpy")
    p.add_argument("--scenario", action="append", choices=list(scenarios()), help="default: all")
    p.add_argument("--no-plot", action="store_true")
    p.add_argument("--bench", type=float, metavar="SECONDS", help="time the chain's run-up against the gearbox alone")
    a = p.parse_args(argv)
    if a.bench:
        bench(a.fmus, a.bench)
        return 0
    out = a.out or a.fmus
    out.mkdir(parents=True, exist_ok=True)
    masters = ["fmpy", "libcosim"] if a.master == "both" else [a.master]
    for name in a.scenario or list(scenarios()):
        for master in masters:
            result = run(a.fmus, scenarios()[name], master)
            write_csv(result, out / f"{name}-{master}.csv")
            if not a.no_plot:
                plot(result, out / f"{name}-{master}.png")
            print(summary(result), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
