"""The bridge to the Rust core: a request (or a command line) in, its report out, errors as
exceptions."""

from __future__ import annotations

import json
import math
from typing import Any, Callable, Iterable, Mapping, Union

import numpy as np

from . import _native

__version__: str = _native.__version__


class EdgtError(Exception):
    """A failure of the model or its inputs; ``status`` is the command line's exit status."""

    def __init__(self, message: str, status: int = 1, data: Mapping[str, Any] | None = None):
        super().__init__(message)
        self.status = status
        self.data = dict(data or {})


class UnstableOperatingPoint(EdgtError):
    """The averaged system is unstable at this operating point (no steady state exists), or a
    time integration diverged. ``data`` holds the command's JSON (e.g. ``max_relative_growth``)."""


class ModelWarning(UserWarning):
    """A note of the model on a result (a limit of the model, a default it took, an oil film
    near its limits): issued through ``warnings.warn``; the result's ``notes`` hold them too."""


class InvalidInput(EdgtError, ValueError):
    """An invalid parameter or argument: the message names the field, the value and the
    allowed range."""


def _format(value: Any, name: str = "value") -> str:
    """A Python value as the command line writes it (``--set PATH=VALUE``, ``--speed=…``);
    ``name`` is the argument or path an error names."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            raise InvalidInput(f"{name} = {v!r} is outside the allowed range: a finite number")
        return repr(v)
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_format(v, name) for v in value) + "]"
    return str(value)


#: A long run's ``progress``: True (a tqdm bar when tqdm is installed, else nothing), False or
#: None (nothing), or a callable that receives the fraction done (monotone, the last call 1.0).
ProgressArg = Union[bool, None, Callable[[float], Any]]


def _progress(progress: ProgressArg, what: str):
    """The callback for the native run and a function that ends it (closes a bar)."""
    if progress is None or progress is False:
        return None, lambda: None
    if callable(progress):
        return progress, lambda: None
    if progress is not True:
        raise InvalidInput(f"progress = {progress!r} is outside the allowed range: True, False or a callable")
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None, lambda: None
    # Shown only for runs longer than half a second; in a notebook a widget, else on stderr.
    bar = tqdm(total=100, desc=what, unit="%", leave=False, delay=0.5)

    def advance(fraction: float) -> None:
        bar.update(int(round(100 * fraction)) - bar.n)

    return advance, bar.close



def run_cli(args: Iterable[Any]) -> tuple[dict | None, str, list[str]]:
    """Runs one ``edgt`` command line in-process (the arguments after the program name) and
    returns (JSON object or None, text, notes); a failure raises an ``EdgtError``."""
    args = [str(a) for a in args]
    return _answer(*_native.invoke(args))


def _answer(status: int, js: str | None, text: str, notes: list[str], error: str | None):
    """(JSON object or None, text, notes) of a report, or its failure raised as an
    ``EdgtError`` (``UnstableOperatingPoint`` for status 3)."""
    data = json.loads(js) if js is not None else None
    if error is not None:
        cls = UnstableOperatingPoint if status == 3 else InvalidInput
        raise cls(error, status, data if isinstance(data, dict) else None)
    if status == 3:
        data = data or {}
        message = data.get("error") or "; ".join(n for n in data.get("notes", []) if "unstable" in n) or (
            "unstable operating point"
        )
        raise UnstableOperatingPoint(message, status, data)
    if status != 0:
        raise EdgtError(text or f"edgt exited with status {status}", status, data)
    return data, text, list(notes)


def _is_numeric_list(v: Any) -> bool:
    if not isinstance(v, list) or not v:
        return False
    first = v[0]
    if isinstance(first, list):
        return all(_is_numeric_list(row) for row in v)
    return all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)


def _is_gappy_numbers(v: Any) -> bool:
    """A flat list of numbers with gaps (None where a value does not exist, e.g. a Campbell
    mode outside its speeds)."""
    return (
        isinstance(v, list)
        and any(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)
        and all(x is None or (isinstance(x, (int, float)) and not isinstance(x, bool)) for x in v)
    )


def _arrays(v: Any) -> Any:
    """The JSON value with its lists of numbers as NumPy arrays, at any depth (gaps as NaN)."""
    if _is_numeric_list(v):
        return np.asarray(v, dtype=float)
    if _is_gappy_numbers(v):
        return np.asarray([np.nan if x is None else x for x in v], dtype=float)
    if isinstance(v, list):
        return [_arrays(x) for x in v]
    if isinstance(v, dict):
        return {k: _arrays(x) for k, x in v.items()}
    return v


_TIMINGS = {"seconds", "points_per_second"}


def _without_timings(value):
    """A JSON value without its wall-clock timings (keys ending in `_seconds`, at any depth)."""
    if isinstance(value, dict):
        return {
            k: _without_timings(v)
            for k, v in value.items()
            if k not in _TIMINGS and not k.endswith("_seconds")
        }
    if isinstance(value, list):
        return [_without_timings(v) for v in value]
    return value


class Result(Mapping[str, Any]):
    """A command's result: the fields of the command line's JSON, as a read-only mapping and as
    attributes. Lists of numbers (and lists of such lists, e.g. matrices) read as NumPy arrays at
    any depth (e.g. each Campbell mode's ``frequency_hz``; where a value does not exist, NaN);
    ``json`` is the raw JSON object, ``notes`` the model's notes, ``text`` the CLI's text."""

    def __init__(self, data: Mapping[str, Any], notes: list[str] | None = None, text: str = ""):
        self.json = dict(data)
        self.notes = list(notes if notes is not None else data.get("notes", []))
        self.text = text
        self._converted: dict[str, Any] = {}

    def __getitem__(self, key: str) -> Any:
        if key not in self._converted:
            self._converted[key] = _arrays(self.json[key])
        return self._converted[key]

    def __getattr__(self, key: str) -> Any:
        if key.startswith("_") or key in ("json", "notes", "text"):
            raise AttributeError(key)
        try:
            return self[key]
        except KeyError:
            raise AttributeError(f"result has no field {key!r}; fields: {', '.join(self.json)}") from None

    def __iter__(self):
        return iter(self.json)

    def __len__(self) -> int:
        return len(self.json)

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.json))

    def __eq__(self, other: object) -> bool:
        """Equal fields, wall-clock timings aside."""
        if not isinstance(other, Result):
            return False
        return _without_timings(self.json) == _without_timings(other.json)

    __hash__ = None

    def __repr__(self) -> str:
        return f"Result({', '.join(self.json)})"


def bearing(
    eps: float | None = None,
    *,
    diameter: float | None = None,
    width: float | None = None,
    clearance_ratio: float | None = None,
    viscosity: float | None = None,
    speed_rpm: float | None = None,
    load: float | None = None,
) -> Result:
    """Short-bearing oil-film coefficients.

    ``bearing(eps)``: the dimensionless stiffness K* and damping D* (4 + 4 coefficients) at the
    eccentricity ratio 0 < eps < 1. The dimensional form gives ``diameter`` d [m], ``width``
    B [m], ``clearance_ratio`` ψ = c/R (a fraction), ``viscosity`` μ [Pa·s], ``speed_rpm``
    (journal relative to the bush [r/min]) and ``load`` W [N] and returns K [N/m], D [N·s/m]
    and the eccentricity that carries the load.
    """
    arguments = {
        "eps": eps,
        "diameter": diameter,
        "width": width,
        "clearance_ratio": clearance_ratio,
        "viscosity": viscosity,
        "speed_rpm": speed_rpm,
        "load": load,
    }
    for name, v in arguments.items():
        if isinstance(v, (float, np.floating)) and not math.isfinite(float(v)):
            raise InvalidInput(f"{name} = {float(v)!r} is outside the allowed range: a finite number")
    if eps is None and None in (diameter, width, clearance_ratio, viscosity, speed_rpm, load):
        missing = [n for n, v in [("diameter", diameter), ("width", width), ("clearance_ratio", clearance_ratio),
                                  ("viscosity", viscosity), ("speed_rpm", speed_rpm), ("load", load)] if v is None]
        raise InvalidInput("bearing() needs eps, or all of diameter, width, clearance_ratio, viscosity, "
                           f"speed_rpm and load (missing: {', '.join(missing)})")
    data, text, notes = _answer(*_native.bearing(arguments))
    return Result(data, notes, text)
