"""The propulsion chain of examples/propulsion (engine -> gearbox -> propeller -> hull) as four
FMUs, run by the example's own masters: fmpy and libcosim (OspSystemStructure.xml with the OSP-IS
port connections). The FMUs come from the ``fmu_dir`` fixture (conftest.py).

Each check says where its expected value comes from: the gearbox loses what it reports
(`power_loss_total`; its mesh damping only takes vibration energy), so power in = power out +
losses and work = kinetic energy + the energy lost; the gear ratio ties the two speeds; the hull
is in equilibrium when T(1 - t) = R; the mean mesh force is the static force T/(N r_b) of the
stage less the losses' share (docs/model.md §20).
"""

import math
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "propulsion"))
import chain  # noqa: E402

RATED = chain.RATED


def test_partners_pass_fmpy_validate(fmu_dir):
    from fmpy.validation import validate_fmu

    for name in ("Engine", "Propeller", "Hull"):
        assert validate_fmu(str(fmu_dir / f"{name}.fmu")) == [], name


def test_the_system_structure_is_valid_osp(fmu_dir):
    """libcosim's own schema of OspSystemStructure.xml (tests/data/osp) accepts the example."""
    import subprocess
    import shutil

    if not shutil.which("xmllint"):
        pytest.skip("xmllint is not installed (build/system-deps installs libxml2-utils)")
    done = subprocess.run(
        [
            "xmllint",
            "--noout",
            "--schema",
            str(ROOT / "tests/data/osp/OspSystemStructure.xsd"),
            str(ROOT / "examples/propulsion/OspSystemStructure.xml"),
        ],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr


def mean(result, name, seconds):
    rows = [r for r in result.rows if r["time"] > result.rows[-1]["time"] - seconds]
    return sum(r[name] for r in rows) / len(rows)


# A steady state reached in seconds: the design point with the governor set to 90 %, and a light
# hull (20 t instead of 1000 t: the ship's time constant drops from about 70 s to 1.5 s; the
# equilibrium does not depend on the mass).
STEADY = chain.Scenario(
    "steady_90",
    15.0,
    "90 % set-point from the design point, light hull",
    initial={"engine": {"speed_set_point": 0.9 * RATED}, "hull": {"mass": 2.0e4}},
)


@pytest.fixture(scope="module")
def steady(fmu_dir):
    return {m: chain.run(fmu_dir, STEADY, m) for m in ("fmpy", "libcosim")}


def test_steady_state_closes_the_balances(steady):
    for master, r in steady.items():
        last = r.rows[-1]
        ratio = r.gearbox["ratio"]
        # Governor (PI): no speed offset.
        assert last["engine_speed"] == pytest.approx(0.9 * RATED, rel=1e-4), master
        # Kinematics: engine speed = ratio x propeller speed.
        assert last["engine_speed"] == pytest.approx(ratio * last["propeller_speed"], rel=1e-4), master
        # Engine power = propeller power + the gearbox's losses (1 s means smooth the mesh
        # vibration), and the efficiency is their ratio.
        p_in, p_out = mean(r, "engine_power", 1.0), mean(r, "propeller_power", 1.0)
        loss = mean(r, "gearbox_power_loss", 1.0)
        assert 0.005 * p_in < loss < 0.05 * p_in, master
        assert p_in == pytest.approx(p_out + loss, rel=1e-4), master
        assert mean(r, "gearbox_efficiency", 1.0) == pytest.approx(p_out / p_in, rel=1e-4), master
        # Hull equilibrium: T(1 - t) = R at the ship speed reached.
        assert last["hull_thrust"] == pytest.approx(last["resistance"], rel=1e-3), master
        assert p_in < 0.9 * 1e6, "less than rated power at 90 % speed"
        # Mean mesh force = static force T/(N r_b) of each stage less the losses' share: the
        # planets' loss torques lighten their ring meshes, the differential stage's losses the
        # encased stage (about 1 % and 2 % at rated, docs/model.md §20).
        for stage in chain.STAGES:
            got = mean(r, f"mesh_force_mean_{stage}", 1.0)
            want = mean(r, f"static_mesh_force_{stage}", 1.0)
            assert 0.97 * want < got < want, (master, stage, got, want)
            assert mean(r, f"mesh_force_min_{stage}", 1.0) > 0, "the drive flank carries the load"


def test_libcosim_and_fmpy_agree_on_the_steady_state(steady):
    a, b = steady["fmpy"].rows[-1], steady["libcosim"].rows[-1]
    for name in ("engine_speed", "propeller_speed", "engine_torque", "propeller_torque", "ship_speed", "thrust"):
        assert a[name] == pytest.approx(b[name], rel=1e-3), name


@pytest.fixture(scope="module")
def run_up(fmu_dir):
    scenario = chain.scenarios()["run_up"]
    return {m: chain.run(fmu_dir, scenario, m, duration=20.0) for m in ("fmpy", "libcosim")}


def test_run_up_from_rest(run_up):
    for master, r in run_up.items():
        g = r.gearbox
        ratio = g["ratio"]
        # Rigid shaft line referred to the engine: J = J_in + J_train + J_out / i^2.
        j = g["input_inertia"] + g["train_inertia_input"] + g["output_inertia"] / ratio**2
        h = chain.STEP
        # Work done on the gearbox over each step: the torque it got at the step's start (the
        # partners' outputs of the step before) times the step's angle increment (mean speed x h).
        # Less the gearbox's losses over the step (its step-mean loss power).
        work = sum(
            (
                prev["engine_torque"] * cur["engine_speed"]
                - prev["propeller_torque"] * cur["propeller_speed"]
                - cur["gearbox_power_loss"]
            )
            * h
            for prev, cur in zip(r.rows, r.rows[1:])
        )
        w0, w1 = r.rows[0]["engine_speed"], r.rows[-1]["engine_speed"]
        kinetic = 0.5 * j * (w1**2 - w0**2)
        gross = sum(abs(p["engine_torque"] * c["engine_speed"]) * h for p, c in zip(r.rows, r.rows[1:]))
        assert work == pytest.approx(kinetic, abs=2e-3 * gross), master
        # The engine never exceeds its torque limit, reaches half speed, and the ship gathers way.
        assert all(x["engine_torque"] <= x["torque_limit"] * (1 + 1e-9) for x in r.rows[1:])
        assert r.run_up_time() is not None and r.run_up_time() < 10.0, master
        assert r.rows[-1]["ship_speed"] > 0.1
        assert r.rows[-1]["engine_speed"] == pytest.approx(ratio * r.rows[-1]["propeller_speed"], rel=1e-3)


def test_libcosim_and_fmpy_agree_on_the_run_up(run_up):
    ta, tb = run_up["fmpy"].run_up_time(), run_up["libcosim"].run_up_time()
    assert ta == pytest.approx(tb, rel=2e-2)
    a, b = run_up["fmpy"].rows[-1], run_up["libcosim"].rows[-1]
    assert a["engine_speed"] == pytest.approx(b["engine_speed"], rel=1e-3)


def test_propeller_emergence_is_caught_by_the_governor(fmu_dir):
    r = chain.run(fmu_dir, chain.scenarios()["propeller_emergence"], "fmpy", duration=8.0)
    during = [x for x in r.rows if 2.1 < x["time"] < 4.0]
    after = r.rows[-1]
    assert max(x["propeller_torque"] for x in during) < 0.3 * r.rows[0]["propeller_torque"]
    peak = max(x["engine_speed"] for x in r.rows)
    assert RATED * 1.005 < peak < RATED * 1.15, peak / RATED
    assert after["engine_speed"] == pytest.approx(RATED, rel=1e-2)


def test_a_lower_set_point_cuts_the_fuel_without_braking(fmu_dir):
    """A diesel brakes at most with its friction torque (docs/model.md A.1: friction_torque =
    0.08 of the rated torque): on the 85 % set-point the engine torque falls to that floor, not
    below, while the propeller's load slows the shaft to the new set-point."""
    r = chain.run(fmu_dir, chain.scenarios()["set_point_change"], "fmpy", duration=8.0)
    friction = 0.08 * 1e6 / RATED
    assert all(x["gear"] == 1 for x in r.rows), "ahead throughout"
    assert all(x["braking_limit"] == pytest.approx(friction, rel=1e-12) for x in r.rows)
    least = r.least_torque_ahead()
    assert -friction * (1 + 1e-9) <= least < -0.9 * friction, least / friction
    # The PI settles on the new set-point (zero offset; a dip of at most 0.5 % below it).
    assert min(x["engine_speed"] for x in r.rows) > 0.845 * RATED
    assert r.rows[-1]["engine_speed"] == pytest.approx(0.85 * RATED, rel=1e-3)


def test_crash_stop_reverses_the_shaft(fmu_dir):
    """The reversing gear's sequence (docs/model.md A.1): declutch at the reversal (2 s), the
    shaft coasts in neutral for the 2 s reversing delay with no engine torque, the astern clutch
    closes at 4 s and the engine brakes the shaft through zero and drives it astern."""
    r = chain.run(fmu_dir, chain.scenarios()["crash_stop"], "fmpy", duration=12.0)
    gears = [r.rows[0]["gear"]]
    for x in r.rows:
        if x["gear"] != gears[-1]:
            gears.append(x["gear"])
    assert gears == [1, 0, -1]
    neutral = [x for x in r.rows if x["gear"] == 0]
    assert neutral[0]["time"] == pytest.approx(2.0, abs=2e-3)
    assert neutral[-1]["time"] - neutral[0]["time"] == pytest.approx(2.0, abs=3e-3)
    assert all(x["engine_torque"] == 0 for x in neutral)
    # Running ahead the engine never braked beyond its friction torque.
    assert r.least_torque_ahead() >= -0.08 * 1e6 / RATED * (1 + 1e-9)
    zero = r.first_time(lambda x: x["engine_speed"] <= 0)
    assert zero is not None and neutral[-1]["time"] < zero < 9.0, zero
    assert min(x["engine_speed"] for x in r.rows) < -0.3 * RATED, "astern"
    late = [x for x in r.rows if x["time"] > 11.0]
    # Astern torque: the coast flank carries the load (negative mesh forces).
    assert all(x["engine_torque"] < 0 for x in late)
    for stage in chain.STAGES:
        assert all(x[f"mesh_force_max_{stage}"] < 0 for x in late), stage
    assert all(math.isfinite(v) for x in r.rows for v in x.values())
