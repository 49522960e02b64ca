"""Long runs under Python: progress through a callback, Ctrl-C between chunks, no temp files.

`simulate` and `campbell` call a progress callback with the fraction done (monotone, the last
call 1.0); an exception of the callback, or Ctrl-C (here `_thread.interrupt_main`, which
raises SIGINT's KeyboardInterrupt in the main thread as a real Ctrl-C does), stops the run
within a hundredth of its way and is raised, the partial result discarded.
"""

import _thread
import tempfile

import numpy as np
import pytest

edgt = pytest.importorskip("edgt", reason="the edgt wheel is not installed (build/test installs it)")


def recorder():
    seen = []
    return seen, seen.append


def test_simulate_reports_monotone_progress_ending_at_one():
    seen, record = recorder()
    r = edgt.Gearbox.load().simulate(duration=0.005, history=False, progress=record)
    assert r.stable
    assert seen and seen[-1] == 1.0 and all(0.0 <= f <= 1.0 for f in seen)
    assert all(b > a for a, b in zip(seen, seen[1:])), seen
    # About one call per hundredth of the duration (the run's own steps decide where).
    assert 20 <= len(seen) <= 101, len(seen)
    # The progress callback does not change the result.
    again = edgt.Gearbox.load().simulate(duration=0.005, history=False, progress=False)
    assert again == r


def test_campbell_reports_progress_per_speed():
    seen, record = recorder()
    c = edgt.Gearbox.load().campbell((1000.0, 3000.0, 500.0), progress=record)
    assert len(c.speeds_rpm) == 5
    # One call before each of the five speeds, then 1.0 when the diagram is done.
    assert seen == [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]


def test_an_exception_of_the_callback_stops_the_run():
    gb = edgt.Gearbox.load()
    seen = []

    def stop_at_a_tenth(fraction):
        seen.append(fraction)
        if fraction >= 0.1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        gb.simulate(duration=0.01, progress=stop_at_a_tenth)
    # Stopped at once: no call after the one that raised, nowhere near the end.
    assert seen[-1] < 0.2 and sum(f >= 0.1 for f in seen) == 1

    def refuse(fraction):
        raise ValueError("not now")

    with pytest.raises(ValueError, match="not now"):
        gb.campbell((1000.0, 3000.0, 500.0), progress=refuse)
    # The interpreter and the design are fine afterwards.
    assert gb.simulate(duration=0.002, history=False, progress=False).stable


def test_ctrl_c_interrupts_between_chunks():
    gb = edgt.Gearbox.load()
    seen, pressed = [], []

    def press_ctrl_c_at_a_fifth(fraction):
        # The callback returns normally: the signal alone must stop the run.
        seen.append(fraction)
        if fraction >= 0.2 and not pressed:
            pressed.append(fraction)
            _thread.interrupt_main()

    with pytest.raises(KeyboardInterrupt):
        gb.simulate(duration=0.01, progress=press_ctrl_c_at_a_fifth)
    # The signal is honoured at the next chunk (before its callback), long before the end.
    assert pressed and seen[-1] == pressed[0], seen[-5:]
    assert gb.steady().stable


def test_no_temporary_files(monkeypatch):
    def refused(*args, **kwargs):
        raise AssertionError("the Python API wrote a temporary file")

    for name in ("mkdtemp", "mkstemp", "TemporaryDirectory", "NamedTemporaryFile"):
        monkeypatch.setattr(tempfile, name, refused)
    gb = edgt.Gearbox.load().with_overrides({"differential.planet_bearing.eccentricity": 0.4})
    assert gb.static().ratio > 1
    r = gb.simulate(duration=0.002, history_interval=1e-4, progress=False)
    assert isinstance(r.history["time"], np.ndarray) and len(r.history["time"]) == 21
    assert r.to_pandas().shape == (21, len(r.history))


def sweep(tmp_path, step=250):
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    study = tmp_path / "sweep.toml"
    study.write_text(
        f"gearbox = '{root / 'gearboxes' / 'reference.toml'}'\npower_kw = 1000\n"
        f'bearings = ["journal"]\n[speed]\nfrom = 1000\nto = 3000\nstep = {step}\n'
    )
    return study


def test_a_study_reports_progress_and_writes_nothing_without_out(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    seen, record = recorder()
    table = edgt.study.run(sweep(tmp_path), jobs=1, progress=record)
    assert len(table) > 0 and table["stable"].all()
    assert seen and seen[-1] == 1.0 and all(0.0 <= f <= 1.0 for f in seen)
    assert all(b >= a for a, b in zip(seen, seen[1:])), seen
    # Without out= nothing is written, and the summary says so.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sweep.toml"]
    assert table.summary["out"] is None and table.summary["studies"][0]["csv"] is None


def test_ctrl_c_interrupts_a_study(tmp_path):
    calls = []

    def press_ctrl_c(fraction):
        calls.append(fraction)
        _thread.interrupt_main()

    with pytest.raises(KeyboardInterrupt):
        edgt.study.run(sweep(tmp_path, step=25), jobs=1, progress=press_ctrl_c)
    # Stopped at the first poll: the callback ran once, far from the end (81 points).
    assert len(calls) == 1 and calls[0] < 0.5, calls
    assert len(edgt.study.run(sweep(tmp_path, step=1000), jobs=1, progress=False)) > 0


def test_the_default_progress_is_a_tqdm_bar_when_tqdm_is_there(monkeypatch):
    # A stand-in for tqdm.auto (the pinned environment has no tqdm): the default progress=True
    # drives its bar to 100 % and closes it.
    import sys
    import types

    bars = []

    class Bar:
        def __init__(self, total, **kwargs):
            self.total, self.n, self.closed, self.kwargs = total, 0, False, kwargs
            bars.append(self)

        def update(self, k):
            self.n += k

        def close(self):
            self.closed = True

    fake = types.ModuleType("tqdm.auto")
    fake.tqdm = Bar
    monkeypatch.setitem(sys.modules, "tqdm", types.ModuleType("tqdm"))
    monkeypatch.setitem(sys.modules, "tqdm.auto", fake)
    edgt.Gearbox.load().simulate(duration=0.003, history=False)
    assert len(bars) == 1 and bars[0].total == 100 and bars[0].n == 100 and bars[0].closed
    assert bars[0].kwargs.get("desc") == "simulate"
    # No bar with progress=False.
    edgt.Gearbox.load().simulate(duration=0.002, history=False, progress=False)
    assert len(bars) == 1
