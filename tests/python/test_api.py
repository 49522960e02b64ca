"""The Python package `edgt` (the wheel built from this crate) against the command line.

Every API result is the `edgt` binary's JSON for the same case (to 1e-12; timing fields
aside), errors arrive as Python exceptions with the field and range, the GIL is released
during a solve, a study returns the CLI's CSV table (studies/README.md columns) that iterates
like a DataFrame, and the packager refuses the wheel's own extension module as an FMU binary.
"""

import json
import math
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

edgt = pytest.importorskip("edgt", reason="the edgt wheel is not installed (build/test installs it)")

ROOT = Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "edgt"
TIMING = {"wall_seconds", "setup_seconds", "solver_seconds", "points_per_second", "seconds", "csv", "png", "svg", "out"}
UNSTABLE = {
    "differential.planet_bearing.eccentricity": 0.01,
    "differential.planet_bearing.clearance_ratio": 0.005,
    "encased.planet_bearing.eccentricity": 0.01,
    "encased.planet_bearing.clearance_ratio": 0.005,
}


def cli(*args):
    """The binary's JSON and exit status (cargo build --release made it)."""
    if not BIN.exists():
        subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    done = subprocess.run([str(BIN), *args, "--json"], cwd=ROOT, capture_output=True, text=True)
    return json.loads(done.stdout), done.returncode


def assert_same(a, b, path="$"):
    """Equal JSON, numbers to 1e-12 relative (timing fields skipped)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), f"{path}: keys {set(a) ^ set(b)}"
        for k in a:
            if k not in TIMING:
                assert_same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= 1e-12 * max(abs(a), abs(b)), f"{path}: {a} vs {b}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


def test_results_equal_the_command_line():
    gb = edgt.Gearbox.load()
    marine = edgt.Gearbox.load(ROOT / "gearboxes" / "marine2mw.toml").with_overrides(
        {"encased.planet_bearing.eccentricity": 0.55}
    )
    cases = [
        (gb.static(speed_rpm=2000, power_kw=800), ["static", "--speed", "2000", "--power", "800"]),
        (gb.modes(speed_rpm=1500, bearing="spring"), ["modes", "--speed", "1500", "--bearing", "spring"]),
        (gb.matrices(speed_rpm=2500), ["matrices", "--speed", "2500"]),
        (gb.steady(speed_rpm=3000, power_kw=1000), ["steady", "--speed", "3000", "--power", "1000"]),
        (
            marine.steady(),
            [
                "steady",
                "--config",
                str(ROOT / "gearboxes" / "marine2mw.toml"),
                "--set",
                "encased.planet_bearing.eccentricity=0.55",
            ],
        ),
        (gb.simulate(duration=0.005, history=False), ["simulate", "--duration", "0.005"]),
        (edgt.bearing(0.6), ["bearing", "--eps", "0.6"]),
        (
            edgt.bearing(diameter=0.08, width=0.06, clearance_ratio=1e-3, viscosity=0.02, speed_rpm=1500, load=2e4),
            ["bearing", "--diameter", "0.08", "--width", "0.06", "--clearance-ratio", "0.001",
             "--viscosity", "0.02", "--speed", "1500", "--load", "20000"],
        ),
        (gb.campbell((500, 1500, 250)), ["campbell", "--speeds", "500:1500:250"]),
    ]
    for result, args in cases:
        expected, status = cli(*args)
        assert status == 0, args
        assert_same(result.json, expected)
    # NumPy out: matrices as arrays in the order of dof_names; the ratio of the train.
    m = gb.matrices()
    assert isinstance(m.M, np.ndarray) and m.M.shape == (len(gb.dof_names),) * 2
    assert np.allclose(m.M, m.M.T) and np.all(np.diag(m.M) > 0)
    assert math.isclose(gb.ratio, cli("static")[0]["ratio"], rel_tol=1e-15)


def test_defaults_follow_the_gearbox_file_and_results_compare():
    # Without bearing= the file's model.planet_support decides, as on the command line.
    spring = edgt.Gearbox.load().with_overrides({"model.planet_support": "spring"})
    expected, _ = cli("modes", "--set", "model.planet_support=spring")
    assert_same(spring.modes().json, expected)
    m = spring.modes()
    assert m == spring.modes() and m != edgt.Gearbox.load().modes()


def test_simulate_histories_are_arrays():
    gb = edgt.Gearbox.load()
    r = gb.simulate(duration=0.01, history_interval=1e-4)
    t = r.history["time"]
    assert isinstance(t, np.ndarray) and np.all(np.diff(t) > 0)
    forces = r.history["mesh_force_differential_external_1"]
    assert forces.shape == t.shape
    # The summary's mean force is the time mean of the history's (within the sampling).
    mesh = next(m for m in r.meshes if m["name"] == "differential_external_1")
    assert abs(forces.mean() / mesh["mean"] - 1) < 0.02
    df = r.to_pandas()
    assert list(df.columns) == list(r.history)
    # The same samples as the command line's CSV (which rounds to 10 significant digits).
    import csv as _csv
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "h.csv"
        _, status = cli("simulate", "--duration", "0.01", "--csv-interval", "0.0001", "--csv", str(path))
        assert status == 0
        rows = list(_csv.reader(path.open()))
    assert rows[0] == list(r.history)
    table = np.array(rows[1:], dtype=float)
    assert table.shape == (len(t), len(rows[0]))
    for k, name in enumerate(rows[0]):
        assert np.allclose(table[:, k], r.history[name], rtol=1e-9, atol=1e-9 * np.abs(table[:, k]).max()), name


def test_errors_are_exceptions_with_the_field_and_range():
    gb = edgt.Gearbox.load()
    with pytest.raises(ValueError) as e:
        gb.with_overrides({"differential.planet_bearing.eccentricity": 1.5})
    msg = str(e.value)
    assert "differential.planet_bearing.eccentricity" in msg and "0.999" in msg and "1.5" in msg
    with pytest.raises(ValueError, match="nonexistent"):
        gb.with_overrides({"differential.nonexistent": 1})
    with pytest.raises(ValueError):
        gb.steady(speed_rpm=float("nan"))
    with pytest.raises(ValueError):
        gb.static(bearing="roller")
    with pytest.raises(ValueError):
        edgt.Gearbox.load("/nonexistent/gearbox.toml")
    # The messages name the Python argument, and the allowed values of a choice.
    with pytest.raises(edgt.InvalidInput, match="speed_rpm"):
        gb.steady(speed_rpm=float("inf"))
    with pytest.raises(ValueError, match="journal, spring"):
        gb.static(bearing="roller")
    with pytest.raises(ValueError, match="missing: width"):
        edgt.bearing(diameter=0.08)
    with pytest.raises(ValueError, match="history_interval"):
        gb.simulate(duration=0.001, history_interval=0)
    with pytest.raises(TypeError, match="sped_rpm"):
        gb.static(sped_rpm=1000)
    unstable = gb.with_overrides(UNSTABLE)
    with pytest.raises(edgt.UnstableOperatingPoint) as u:
        unstable.steady(speed_rpm=6000, power_kw=1000)
    assert u.value.data["stable"] is False and u.value.data["max_relative_growth"] > 1e-6
    # A free-speed runaway is refused, not returned.
    with pytest.raises(edgt.UnstableOperatingPoint, match="runaway"):
        gb.simulate(duration=0.05, speed_mode="free", input_torque=1e6, load_torque=0, history=False)
    # The interpreter is still fine.
    assert gb.steady().stable


def test_the_gil_is_released_during_a_solve():
    gb = edgt.Gearbox.load()
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.perf_counter()
    gb.simulate(duration=0.3, history=False)
    end = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # A held GIL would freeze the counter for the whole call; released, it ticks throughout
    # (a tick per millisecond of sleep at most; a third of that is plenty).
    expected = (end - start) / 1e-3
    assert len(during) >= max(5, 0.3 * expected), (end - start, len(during))


def test_study_table_is_the_command_line_csv(tmp_path):
    study = tmp_path / "sweep.toml"
    study.write_text(
        f"gearbox = '{ROOT / 'gearboxes' / 'reference.toml'}'\npower_kw = 1000\n"
        'bearings = ["journal"]\n[speed]\nfrom = 1000\nto = 3000\nstep = 1000\n'
        '[vary]\npath = "differential.planet_bearing.clearance_ratio"\nvalues = [0.0005, 0.002]\n'
    )
    table = edgt.study.run(study, jobs=2, out=tmp_path / "py")
    _, status = cli("study", str(study), "--out", str(tmp_path / "cli"))
    assert status == 0
    assert table.csv == (tmp_path / "cli" / "sweep.csv").read_text()
    path = "differential.planet_bearing.clearance_ratio"
    # The CSV's columns, then the varied parameter as a numeric column of its own.
    assert table.columns == edgt.study.COLUMNS + (path,) and table.design == (path,)
    assert len(table) == 2 * 3 * 3 * 4
    assert table[path].dtype == float
    assert np.array_equal(table[path], np.array([float(v) for v in table["value"]]))
    assert set(table[path]) == {0.0005, 0.002} and path in table.to_pandas().columns
    assert table["mean"].dtype == float and table["stable"].all()
    assert edgt.study.points(study) == 6
    with pytest.raises(ValueError):
        edgt.study.run(tmp_path / "missing.toml")


def test_a_study_table_iterates_like_a_dataframe(tmp_path):
    study = tmp_path / "one.toml"
    study.write_text(
        f"gearbox = '{ROOT / 'gearboxes' / 'reference.toml'}'\npower_kw = 1000\n"
        'bearings = ["journal", "spring"]\n[speed]\nfrom = 3000\nto = 3000\nstep = 1000\n'
    )
    table = edgt.study.run(study, jobs=1, out=tmp_path / "out")
    frame = table.to_pandas()
    # Columns: iteration, membership and names as a DataFrame has them.
    assert list(table) == list(frame.columns) == list(table.columns) == list(edgt.study.COLUMNS)
    assert "mean" in table and "nonexistent" not in table and 0 not in table
    assert len(table) == len(frame) > 0 and table.shape == frame.shape
    # Rows: every value of every row is the DataFrame's (NaN where it has NaN).
    rows = list(table.rows())
    assert len(rows) == len(table) and repr(table.row(-1)) == repr(rows[-1])  # NaN != NaN
    for i, row in enumerate(rows):
        assert list(row) == list(table.columns)
        for name, value in row.items():
            expected = frame[name].iloc[i]
            if isinstance(value, float) and math.isnan(value):
                assert math.isnan(expected), (i, name)
            else:
                assert value == expected and type(value) in (float, bool, str), (i, name, value)
    assert {r["bearing"] for r in rows} == {"journal", "spring"}
    with pytest.raises(IndexError):
        table.row(len(table))
    with pytest.raises(KeyError, match="not a column.*table.row"):
        table[0]


def test_the_packager_refuses_the_python_extension(tmp_path):
    # The wheel's edgt/_native is the crate built as a Python extension: not an FMU binary.
    # Refused from the command line and in-process, where the Python symbols it needs are there
    # and it would load.
    extension = Path(edgt._native.__file__)
    wanted = ("Python extension module", "PyInit__native", "cargo build --release", "build/fmu-binary")
    out, status = cli("package", "--library", str(extension), "--out", str(tmp_path / "cli"))
    assert status != 0 and all(w in out["error"] for w in wanted), out
    with pytest.raises(edgt.InvalidInput) as e:
        edgt.run_cli(["package", "--library", str(extension), "--out", str(tmp_path / "py")])
    assert all(w in str(e.value) for w in wanted), e.value
    assert not list(tmp_path.glob("*/*.fmu"))


def test_the_notebook_example_runs(tmp_path, monkeypatch):
    import runpy

    monkeypatch.chdir(tmp_path)
    ns = runpy.run_path(str(ROOT / "examples" / "python" / "design_sweep.py"), run_name="__main__")
    assert ns["table"] is not None and len(ns["table"]) > 0


def test_the_reference_gearbox_is_the_built_in_one(tmp_path, monkeypatch):
    # A gearboxes/reference.toml in the working directory is not the reference gearbox.
    (tmp_path / "gearboxes").mkdir()
    text = (ROOT / "gearboxes" / "reference.toml").read_text()
    (tmp_path / "gearboxes" / "reference.toml").write_text(
        text.replace("eccentricity = 0.37", "eccentricity = 0.45", 1)
    )
    before = edgt.Gearbox.load().static()
    monkeypatch.chdir(tmp_path)
    assert edgt.Gearbox.load().static() == before


def test_a_gearbox_is_its_content(tmp_path):
    """A Gearbox holds its file's text: a later edit does not change it, it compares equal and
    pickles by content (no file needed where it is unpickled), it is validated when made, and
    a model option of the wrong type is refused by name."""
    import pickle

    path = tmp_path / "design.toml"
    text = (ROOT / "gearboxes" / "marine2mw.toml").read_text()
    path.write_text(text)
    gb = edgt.Gearbox.load(path)
    before = gb.static()
    path.write_text(text.replace("eccentricity = 0.37", "eccentricity = 0.55"))
    assert gb.static() == before, "a later edit of the file does not change the design"
    assert edgt.Gearbox.load() == edgt.Gearbox.load()
    assert edgt.Gearbox.load().with_overrides({"model.gyroscopic": True}) != edgt.Gearbox.load()
    path.unlink()
    again = pickle.loads(pickle.dumps(gb))
    assert again == gb and again.static() == before
    with pytest.raises(edgt.InvalidInput, match="eccentricity"):
        edgt.Gearbox(path=ROOT / "gearboxes" / "reference.toml",
                     overrides={"differential.planet_bearing.eccentricity": 1.5})
    with pytest.raises(edgt.InvalidInput, match="gyroscopic"):
        gb.static(gyroscopic="false")


def test_errors_name_the_python_arguments():
    """The command line's flags become the Python arguments in error messages."""
    gb = edgt.Gearbox.load()
    for call, name in [
        (lambda: gb.steady(speed_rpm=-100), "speed_rpm = -100"),
        (lambda: gb.steady(harmonics=(0, 8)), "harmonics '0,8'"),
        (lambda: gb.simulate(duration=-1, history=False), "duration = -1"),
        (lambda: gb.static(input_inertia=-1.0), "input_inertia = -1"),
    ]:
        with pytest.raises(edgt.InvalidInput) as e:
            call()
        assert name in str(e.value) and "--" not in str(e.value), str(e.value)


def test_results_carry_the_text_rendering():
    """A result holds the command line's text as well as its JSON fields."""
    st = edgt.Gearbox.load().static()
    assert "ratio" in st.text or "i =" in st.text, st.text[:200]
    assert len(st.text) > 200


def test_model_notes_are_warnings():
    """The model's notes on a result reach Python's warnings (and stay in ``notes``)."""
    import warnings

    gb = edgt.Gearbox.load()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        st = gb.static()
    texts = [str(w.message) for w in caught if issubclass(w.category, edgt.ModelWarning)]
    assert st.notes and texts == list(st.notes), (texts, st.notes)


def test_nested_numbers_are_arrays():
    """Lists of numbers are arrays at any depth: each Campbell mode's curves (NaN where the mode
    does not exist), the steady state's per-mesh fields stay dicts of plain values."""
    c = edgt.Gearbox.load().campbell((1000.0, 3000.0, 500.0))
    f = c.modes[0]["frequency_hz"]
    assert isinstance(f, np.ndarray) and f.shape == (5,)
    assert np.array_equal(np.asarray(c.json["modes"][0]["frequency_hz"], dtype=float), f, equal_nan=True)
