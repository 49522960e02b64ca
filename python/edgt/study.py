"""Parameter studies (``studies/*.toml``, schema in studies/README.md), locally or on a Dask
cluster.

``run(path)`` is ``edgt study path``: the same points, the same table (and, locally with
``out=``, the same CSV file and figures). With ``client=`` (a ``dask.distributed.Client``) the operating points are solved in
chunks on the cluster's workers and collected by index, so the table is identical whatever the
cluster size and equal to the local run. The workers need the ``edgt`` package, not the files:
the study and its gearbox file travel as text.
"""

from __future__ import annotations

import io
import os
from typing import Any, Iterator

import numpy as np

from . import _native
from ._core import InvalidInput, ProgressArg, _answer, _progress

#: Columns of the table, in order (studies/README.md).
COLUMNS: tuple[str, ...] = tuple(_native.study_header().split(","))
_TEXT = {"study", "bearing", "parameter", "value", "group", "stage", "kind", "metric", "unit", "status"}
_BOOL = {"stable", "contact_loss"}


class StudyTable:
    """The study's tidy table: one row per case × speed × metric × mesh group, the command
    line's CSV columns (``COLUMNS``).

    Like a pandas DataFrame it is a collection of columns: ``table["mean"]`` is a NumPy array
    (float for numbers, bool for ``stable``/``contact_loss``, str for text), ``list(table)`` and
    ``table.columns`` the column names, ``"mean" in table`` asks for a column, ``len(table)`` is
    the number of rows and ``table.shape`` (rows, columns). Rows: ``table.row(i)`` (a dict of
    Python values, negative ``i`` from the end) and ``table.rows()`` (an iterator of them).
    ``csv`` is the exact CSV text, ``to_pandas()`` a DataFrame.

    Besides the CSV's columns, each varied parameter of the design is a column of its own,
    named by its path (``table["differential.planet_bearing.clearance_ratio"]``: the values
    the CSV joins in ``value`` with ';', as floats, NaN where a row's case does not vary it;
    text where the values are words); ``design`` lists those paths."""

    def __init__(self, csv: str, summary: dict | None = None):
        self.csv = csv
        #: The command line's JSON summary of a local run (points, unstable, failed, notes
        #: with the reasons of failed points …); None for a distributed run.
        self.summary = summary
        self.notes: list[str] = list((summary or {}).get("notes", []))
        lines = csv.splitlines()
        if not lines or tuple(lines[0].split(",")) != COLUMNS:
            raise ValueError("not a study table: the header differs from edgt's CSV columns")
        rows = [_split(line) for line in lines[1:]]
        self._columns: dict[str, np.ndarray] = {}
        for k, name in enumerate(COLUMNS):
            raw = [r[k] for r in rows]
            if name in _TEXT:
                self._columns[name] = np.array(raw, dtype=str)
            elif name in _BOOL:
                self._columns[name] = np.array([v == "true" for v in raw], dtype=bool)
            else:
                self._columns[name] = np.array([float(v) for v in raw], dtype=float)
        #: The design's parameter paths (the CSV's ``parameter``, split at ';'), in order.
        self.design: tuple[str, ...] = ()
        values: dict[str, list[str | None]] = {}
        for k, (params, vals) in enumerate(zip(self._columns["parameter"], self._columns["value"])):
            if not params:
                continue
            for path, v in zip(params.split(";"), vals.split(";")):
                if path in COLUMNS:
                    continue
                values.setdefault(path, [None] * len(rows))[k] = v
        for path, column in values.items():
            try:
                self._columns[path] = np.array(
                    [np.nan if v is None else float(v) for v in column], dtype=float
                )
            except ValueError:
                self._columns[path] = np.array(["" if v is None else v for v in column], dtype=str)
        self.design = tuple(values)

    @property
    def columns(self) -> tuple[str, ...]:
        """The column names, in order: ``COLUMNS``, then the design's parameter paths."""
        return COLUMNS + self.design

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns), as a DataFrame's."""
        return len(self), len(self.columns)

    def __getitem__(self, name: str) -> np.ndarray:
        """The column ``name`` as a NumPy array."""
        try:
            return self._columns[name]
        except (KeyError, TypeError):
            raise KeyError(
                f"{name!r} is not a column of the study table (columns: {', '.join(self.columns)}); "
                "rows are table.row(i) and table.rows()"
            ) from None

    def __iter__(self) -> Iterator[str]:
        """The column names, as iterating a DataFrame gives them."""
        return iter(self.columns)

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name in self._columns

    def __len__(self) -> int:
        """The number of rows."""
        return len(self._columns[COLUMNS[0]])

    def row(self, i: int) -> dict[str, Any]:
        """Row ``i`` (negative from the end) as ``{column: value}`` with Python values (float,
        bool, str)."""
        n = len(self)
        k = int(i)
        if not -n <= k < n:
            raise IndexError(f"row {i} is outside the table's {n} rows")
        return {name: self._columns[name][k].item() for name in self.columns}

    def rows(self) -> Iterator[dict[str, Any]]:
        """The rows in order, each as ``row(i)`` gives it."""
        return (self.row(i) for i in range(len(self)))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, StudyTable) and other.csv == self.csv

    def __repr__(self) -> str:
        return f"StudyTable({len(self)} rows)"

    def to_pandas(self):
        """The table as a pandas DataFrame (needs pandas)."""
        import pandas as pd

        frame = pd.read_csv(io.StringIO(self.csv), keep_default_na=False, na_values=["NaN"])
        for path in self.design:
            frame[path] = self._columns[path]
        return frame


def _split(line: str) -> list[str]:
    """One CSV line (RFC 4180 quoting, as edgt writes it)."""
    import csv as _csv

    return next(_csv.reader([line]))


def _payload(path: str | os.PathLike) -> dict[str, str]:
    """The study and its gearbox file as texts (what a worker needs)."""
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise InvalidInput(f"cannot read the study file {path}: {e}") from e
    name = os.path.splitext(os.path.basename(path))[0]
    directory = os.path.dirname(path) or "."
    try:
        gearbox_file = _native.study_gearbox_path(text, path, directory)
    except ValueError as e:
        raise InvalidInput(str(e)) from None
    with open(gearbox_file, encoding="utf-8") as f:
        gearbox_text = f.read()
    return {
        "study_text": text,
        "name": name,
        "source": path,
        "gearbox_file": gearbox_file,
        "gearbox_text": gearbox_text,
    }


def points(path: str | os.PathLike) -> int:
    """Number of operating points (cases × speeds) of a study file."""
    p = _payload(path)
    try:
        return _native.study_points(**p)
    except ValueError as e:
        raise InvalidInput(str(e)) from None


def solve_chunk(payload: dict[str, str], start: int, end: int, jobs: int = 1) -> str:
    """Solves points start..end of a study given as texts (``_payload``) and returns their CSV
    rows: the task a Dask worker runs."""
    return _native.study_rows(
        payload["study_text"],
        payload["name"],
        payload["source"],
        payload["gearbox_file"],
        payload["gearbox_text"],
        int(start),
        int(end),
        int(jobs),
    )


def run(
    path: str | os.PathLike,
    jobs: int | None = None,
    client: Any = None,
    *,
    out: str | os.PathLike | None = None,
    chunk_size: int | None = None,
    progress: ProgressArg = True,
) -> StudyTable:
    """Runs a study file and returns its table (``StudyTable``).

    Without ``client``: ``edgt study PATH --jobs JOBS`` in-process (all cores by default): the
    same points and table; the CSV and the figures are written into ``out`` when given (nothing
    is written without it). ``progress``: True (default) a tqdm bar when tqdm is installed, a
    callable receives the fraction of points done (the last call 1.0), False nothing; Ctrl-C
    (or an exception of the callback) stops the run before its next points and raises
    ``KeyboardInterrupt`` (or that exception), the partial table discarded.

    With ``client`` (``dask.distributed.Client``): the points are split into chunks of
    ``chunk_size`` (default: about four chunks per worker thread) solved on the cluster, each
    chunk on ``jobs`` threads of its worker (default 1); results are joined by point index, so
    the table equals the local one. No figures are drawn (``edgt study`` draws them from the same
    table) and no notes are collected (a failed point's reason: run it locally).
    """
    if client is None:
        callback, end = _progress(progress, "study")
        try:
            *answer, tables = _native.run_studies(
                [os.fspath(path)],
                None if jobs is None else int(jobs),
                None if out is None else os.fspath(out),
                callback,
            )
        finally:
            end()
        data, _, _ = _answer(*answer)
        return StudyTable(tables[0], data)
    payload = _payload(path)
    n = points(path)
    if chunk_size is None:
        threads = sum(client.nthreads().values()) or 1
        chunk_size = max(1, -(-n // (4 * threads)))
    if chunk_size < 1:
        raise InvalidInput(f"chunk_size = {chunk_size} is outside the allowed range: at least 1")
    bounds = [(s, min(s + chunk_size, n)) for s in range(0, n, chunk_size)]
    # One task per chunk; the texts (a few kB) travel with each.
    threads = 1 if jobs is None else int(jobs)
    if threads < 1:
        raise InvalidInput(f"jobs = {threads} is outside the allowed range: at least 1")
    futures = [client.submit(solve_chunk, payload, s, e, threads, pure=False) for s, e in bounds]
    rows = client.gather(futures)
    return StudyTable(_native.study_header() + "\n" + "".join(rows))


__all__ = ["COLUMNS", "StudyTable", "points", "run", "solve_chunk"]
