"""A gearbox design and the analyses of the command line, as methods."""

from __future__ import annotations

import math
import os
import re
import warnings
from typing import Any, Mapping

import numpy as np

from . import _native
from ._core import EdgtError, InvalidInput, ModelWarning, ProgressArg, Result, _answer, _format, _progress


class SimulationResult(Result):
    """``simulate``'s result: the command line's JSON fields, and ``history``, the time
    histories as NumPy arrays by column name (SI units: ``time`` [s], speeds [rad/s], torques
    [N·m], ``mesh_force_*`` [N], ``dte_*`` [m], ``bearing_force_*`` [N])."""

    def __init__(self, data, notes, text, history: dict[str, np.ndarray]):
        super().__init__(data, notes, text)
        self.history = history

    def __repr__(self) -> str:
        return f"SimulationResult({', '.join(self.json)}; history: {len(self.history)} columns)"

    def to_pandas(self):
        """The time histories as a pandas DataFrame (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("to_pandas() needs pandas: pip install pandas") from e
        return pd.DataFrame(self.history)


#: The command line's flags and the Python arguments they are (error messages name the latter).
_ARGUMENTS = {
    "--speed": "speed_rpm",
    "--power": "power_kw",
    "--bearing": "bearing",
    "--carrier-bearing": "carrier_bearing",
    "--input-inertia": "input_inertia",
    "--output-inertia": "output_inertia",
    "--harmonics": "harmonics",
    "--deviation": "deviation",
    "--duration": "duration",
    "--settle": "settle",
    "--steps-per-period": "steps_per_period",
    "--rho-inf": "rho_inf",
    "--speed-mode": "speed_mode",
    "--mesh-model": "mesh_model",
    "--csv-interval": "history_interval",
    "--input-torque": "input_torque",
    "--load-torque": "load_torque",
    "--schedule": "schedule",
    "--propeller": "propeller",
    "--control-interval": "control_interval",
    "--max-speed": "max_speed_rpm",
    "--orders": "orders",
    "--speeds": "speeds_rpm",
}
_FLAG = re.compile(r"--[a-z][a-z-]*(?![a-z-])")


def _python_names(message: str) -> str:
    """A command-line message with the Python argument names in place of the flags."""
    return _FLAG.sub(lambda m: _ARGUMENTS.get(m.group(0), m.group(0)), message)


def _named(call):
    """Runs ``call()`` (a report's ``_answer`` tuple), its errors naming the Python arguments,
    its notes issued as warnings."""
    try:
        data, text, notes = call()
    except EdgtError as e:
        e.args = (_python_names(str(e)),) + e.args[1:]
        raise
    level = _caller_level()
    for note in notes:
        warnings.warn(_python_names(note), ModelWarning, stacklevel=level)
    return data, text, notes


def _caller_level() -> int:
    """The ``stacklevel`` of the first frame outside this package (a warning names the user's
    line, whichever method of the package issued it)."""
    import sys

    here = os.path.dirname(__file__)
    frame, level = sys._getframe(1), 1
    while frame is not None and os.path.dirname(frame.f_code.co_filename) == here:
        frame, level = frame.f_back, level + 1
    return level


def _check_numbers(arguments: Mapping[str, Any]) -> None:
    """A number of the arguments must be finite (NaN and infinities are no operating point)."""
    for name, v in arguments.items():
        if isinstance(v, (float, np.floating)) and not math.isfinite(float(v)):
            raise InvalidInput(f"{name} = {float(v)!r} is outside the allowed range: a finite number")


class Gearbox:
    """A gearbox design: the text of a parameter file (TOML, the command line's ``--config``)
    with overrides, read and validated when the object is made.

    ``Gearbox.load()`` is the reference gearbox; ``Gearbox.load("gearboxes/marine2mw.toml")``
    another design; ``gb.with_overrides({"differential.planet_bearing.eccentricity": 0.55})``
    a variant (dotted paths of the file, values in its units). A ``Gearbox`` holds the file's
    content, not its path: a later edit of the file does not change it, it compares equal and
    pickles by content (a Dask worker needs no copy of the file). Every analysis takes the
    operating point as ``speed_rpm`` (input speed [r/min]) and ``power_kw`` [kW] (default: the
    file's rating), ``bearing`` ("journal" or "spring" planet supports) and returns a ``Result``
    with the command line's JSON fields. An invalid file or override raises ``InvalidInput`` (a
    ``ValueError``) naming every field, value and allowed range.
    """

    def __init__(self, path: str | os.PathLike | None = None, overrides: Mapping[str, Any] | None = None):
        # Absolute: the file this design was read from (for messages; the design is `text`).
        self.path = None if path is None else os.path.abspath(os.fspath(path))
        if self.path is None:
            from . import _native

            self.text = _native.reference_gearbox()
        else:
            try:
                with open(self.path, encoding="utf-8") as f:
                    self.text = f.read()
            except OSError as e:
                raise InvalidInput(f"cannot read parameter file {self.path}: {e.strerror or e}") from None
        self.overrides = dict(overrides or {})
        self._static: Result | None = None
        self._matrices: Result | None = None
        self._static = self.static()

    @classmethod
    def load(cls, path: str | os.PathLike | None = None) -> "Gearbox":
        """Reads and validates a gearbox file (the reference gearbox when ``path`` is None)."""
        return cls(path)

    def with_overrides(self, overrides: Mapping[str, Any]) -> "Gearbox":
        """A copy with further overrides (``{"dotted.path": value}``), validated at once."""
        merged = dict(self.overrides)
        merged.update(overrides)
        gb = Gearbox.__new__(Gearbox)
        gb.path, gb.text, gb.overrides = self.path, self.text, merged
        gb._static = gb._matrices = None
        gb._static = gb.static()
        return gb

    def _key(self):
        return (self.text, tuple(sorted((k, repr(v)) for k, v in self.overrides.items())))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Gearbox) and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __getstate__(self):
        return {"path": self.path, "text": self.text, "overrides": self.overrides}

    def __setstate__(self, state):
        self.path, self.text, self.overrides = state["path"], state["text"], state["overrides"]
        self._static = self._matrices = None

    def __repr__(self) -> str:
        where = self.path or "reference gearbox"
        return f"Gearbox({where!r}, overrides={self.overrides!r})"

    # -- the command line's model options --------------------------------------------------

    def _overrides(self) -> list[str]:
        """The overrides as ``path=value`` lines (values in the file's TOML syntax)."""
        return [f"{key}={_format(value, key)}" for key, value in self.overrides.items()]

    #: The model options every analysis takes as keywords (besides speed_rpm, power_kw, bearing).
    MODEL_OPTIONS = ("carrier_bearing", "gyroscopic", "input_inertia", "output_inertia")

    def _arguments(
        self,
        command: str,
        speed_rpm: float | None = None,
        power_kw: float | None = None,
        bearing: str | None = None,
        **model: Any,
    ) -> dict[str, Any]:
        """The request's keyword arguments, the model options checked by name and type."""
        unknown = sorted(set(model) - set(self.MODEL_OPTIONS))
        if unknown:
            raise TypeError(
                f"{command}() got unexpected keyword argument(s) {', '.join(unknown)}; the model options are "
                f"speed_rpm, power_kw, bearing, {', '.join(self.MODEL_OPTIONS)}"
            )
        gyroscopic = model.get("gyroscopic", False)
        if not isinstance(gyroscopic, (bool, np.bool_)):
            raise InvalidInput(
                f"gyroscopic = {gyroscopic!r} is outside the allowed range: True or False (a bool, not a string)"
            )
        return {"speed_rpm": speed_rpm, "power_kw": power_kw, "bearing": bearing, **model,
                "gyroscopic": bool(gyroscopic)}

    def _request(self, command: str, arguments: dict[str, Any], progress: ProgressArg = False):
        """Runs the analysis ``command`` on this design: (JSON object, text, notes, history)."""
        _check_numbers(arguments)
        callback, end = _progress(progress, command)
        history = None

        def call():
            nonlocal history
            try:
                *answer, history = _native.run(command, self.text, self._overrides(), arguments, callback)
            finally:
                end()
            return _answer(*answer)

        data, text, notes = _named(call)
        return data, text, notes, history

    def _run(self, command: str, arguments: dict[str, Any]) -> Result:
        data, text, notes, _ = self._request(command, arguments)
        return Result(data, notes, text)

    # -- constants of the design -----------------------------------------------------------

    @property
    def ratio(self) -> float:
        """Overall ratio i = input speed / output speed."""
        if self._static is None:
            self._static = self.static()
        return float(self._static.json["ratio"])

    @property
    def dof_names(self) -> list[str]:
        """Names of the 19 + 3(N + M) degrees of freedom, in the order of the matrices."""
        if self._matrices is None:
            self._matrices = self.matrices()
        return list(self._matrices.json["dof_names"])

    # -- analyses ----------------------------------------------------------------------------

    def static(self, speed_rpm=None, power_kw=None, bearing=None, **model) -> Result:
        """Static solution at mean stiffness: mesh forces [N], bearing reactions and films,
        torques [N·m], load sharing K_γ, working geometry, derived values (``edgt static``).

        Every analysis takes ``speed_rpm`` (input speed [r/min]; default: the file's rating),
        ``power_kw`` [kW] (default: the rating), ``bearing`` ("journal" or "spring" planet
        supports; default: the file's ``model.planet_support``) and the model options
        ``carrier_bearing`` ("journal" or "spring"), ``gyroscopic`` (bool),
        ``input_inertia`` and ``output_inertia`` [kg·m²] (shaft-line inertias on s1 and H)."""
        return self._run("static", self._arguments("static", speed_rpm, power_kw, bearing, **model))

    def modes(self, speed_rpm=None, power_kw=None, bearing=None, **model) -> Result:
        """Natural frequencies [Hz], mode shapes, damped eigenvalues and mode classes
        (``edgt modes``)."""
        return self._run("modes", self._arguments("modes", speed_rpm, power_kw, bearing, **model))

    def matrices(self, speed_rpm=None, power_kw=None, bearing=None, **model) -> Result:
        """The assembled system: ``M``, ``C``, ``G``, ``K`` (mean) as NumPy arrays [SI], the
        static force ``F``, every mesh in low-rank form and the conventions (``edgt matrices``)."""
        return self._run("matrices", self._arguments("matrices", speed_rpm, power_kw, bearing, **model))

    def steady(
        self,
        speed_rpm=None,
        power_kw=None,
        bearing=None,
        *,
        harmonics: tuple[int, int] = (8, 8),
        deviation: str = "rms",
        **model,
    ) -> Result:
        """Periodic steady state by harmonic balance: per mesh mean, RMS, dynamic RMS, extremes
        [N], ISO 6336 stresses [Pa], dynamic deviations, load sharing, bearing films
        (``edgt steady``). An unstable operating point raises ``UnstableOperatingPoint``."""
        arguments = self._arguments("steady", speed_rpm, power_kw, bearing, **model)
        arguments.update(harmonics=(int(harmonics[0]), int(harmonics[1])), deviation=deviation)
        return self._run("steady", arguments)

    def simulate(
        self,
        speed_rpm=None,
        power_kw=None,
        bearing=None,
        *,
        duration: float = 0.05,
        settle: float | None = None,
        steps_per_period: int | None = None,
        rho_inf: float | None = None,
        speed_mode: str | None = None,
        mesh_model: str | None = None,
        deviation: str | None = None,
        history_interval: float | None = None,
        input_torque: float | None = None,
        load_torque: float | None = None,
        schedule: str | os.PathLike | None = None,
        propeller: float | None = None,
        control_interval: float | None = None,
        max_speed_rpm: float | None = None,
        history: bool = True,
        progress: ProgressArg = True,
        **model,
    ) -> SimulationResult:
        """Time integration (generalized-α) from the static state: the summary of
        ``edgt simulate --json`` and, with ``history``, every output's time history as NumPy
        arrays (``result.history``, ``result.to_pandas()``), sampled every ``history_interval``
        [s] (default: the command line's). ``duration``, ``settle`` [s]; torques [N·m];
        ``propeller`` K of the load law Q = K·ω|ω| on the output [N·m·s²]; ``schedule`` a CSV
        file of time, input and load torque. In ``speed_mode="free"`` a run beyond
        ``max_speed_rpm`` (default three times the rated input speed) raises
        ``UnstableOperatingPoint`` as a runaway. ``history_interval`` must be > 0; the default
        records every internal step (a few µs apart: long runs make large histories).

        ``progress``: True (default) shows a tqdm bar for runs longer than half a second when
        tqdm is installed; a callable receives the fraction of the simulated time done
        (monotone, the last call 1.0); False shows nothing. Ctrl-C (or an exception of the
        callback) stops the run within a hundredth of its duration and raises
        ``KeyboardInterrupt`` (or that exception); the partial result is discarded."""
        if history_interval is not None and not (history_interval > 0):
            raise InvalidInput(f"history_interval = {history_interval!r} is outside the allowed range: > 0 s")
        arguments = self._arguments("simulate", speed_rpm, power_kw, bearing, **model)
        arguments.update(
            duration=duration,
            settle=settle,
            steps_per_period=steps_per_period,
            rho_inf=rho_inf,
            speed_mode=speed_mode,
            mesh_model=mesh_model,
            deviation=deviation,
            history_interval=history_interval,
            input_torque=input_torque,
            load_torque=load_torque,
            schedule=None if schedule is None else os.fspath(schedule),
            propeller=propeller,
            control_interval=control_interval,
            max_speed_rpm=max_speed_rpm,
            history=bool(history),
        )
        data, text, notes, raw = self._request("simulate", arguments, progress)
        columns: dict[str, np.ndarray] = {}
        if raw is not None:
            names, samples = raw
            values = np.frombuffer(samples, dtype="<f8").reshape(len(names), -1)
            columns = {name: values[k].copy() for k, name in enumerate(names)}
        return SimulationResult(data, notes, text, columns)

    def campbell(
        self,
        speeds_rpm: tuple[float, float, float] = (300.0, 3000.0, 25.0),
        bearing: str | None = None,
        *,
        power_kw: float | None = None,
        orders: int | None = None,
        out: str | os.PathLike | None = None,
        progress: ProgressArg = True,
    ) -> Result:
        """Campbell (interference) diagram over ``speeds_rpm`` = (from, to, step) [r/min]
        (``edgt campbell``): the oscillatory damped roots of ``modes()``, each followed over the
        speeds by the MAC of its shape, with per speed its damped ``frequency_hz`` [Hz],
        ``damping_ratio`` −Re λ/|λ| (the number ``modes()`` gives for that root at that speed)
        and ``class`` (``None`` where the mode does not live; ``np.asarray(…, dtype=float)``
        reads that as NaN); the mesh-frequency lines; the crossings, whose ``mode`` indexes
        ``modes`` from 0. With ``out`` also its CSV and figures in that folder. ``progress`` as
        for ``simulate`` (the fraction of the speeds done)."""
        lo, hi, step = speeds_rpm
        arguments = {
            "speeds_rpm": (float(lo), float(hi), float(step)),
            "bearing": bearing,
            "power_kw": power_kw,
            "orders": None if orders is None else int(orders),
            "out": None if out is None else os.fspath(out),
        }
        data, text, notes, _ = self._request("campbell", arguments, progress)
        return Result(data, notes, text)


__all__ = ["Gearbox", "SimulationResult", "InvalidInput"]
