"""finwing.sweep and finwing.tunnel: the resumable parallel grids of
``finwing sweep`` and ``finwing tunnel``, read back as NumPy structured
arrays (one field per CSV column)."""

from __future__ import annotations

import csv
import json
import os
import pathlib
import tempfile
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from ._library import _finwing
from ._models import resolve_model
from ._requests import documented, key_texts
from ._values import flag


def read_table(path: pathlib.Path) -> npt.NDArray[np.void]:
    """A CSV file of finwing's as a structured array: float64 fields for
    numeric columns, str fields for the others (``status``)."""
    with open(path, newline="", encoding="utf-8") as file:
        rows = list(csv.reader(file))
    header, body = rows[0], rows[1:]
    columns = list(zip(*body, strict=True)) if body else [() for _ in header]
    fields: list[tuple[str, Any]] = []
    values: list[Any] = []
    for name, column in zip(header, columns, strict=True):
        kind, array = _column(column)
        fields.append((name, kind))
        values.append(array)
    table = np.empty(len(body), dtype=fields)
    for (name, _), column_values in zip(fields, values, strict=True):
        table[name] = column_values
    return table


def _column(column: tuple[str, ...]) -> tuple[Any, npt.NDArray[Any]]:
    """int64 for whole numbers, float64 (NaN for empty cells) for numbers,
    str otherwise."""
    present = [v for v in column if v != ""]
    if present and all(v.lstrip("-").isdigit() for v in column):
        return np.int64, np.array([int(v) for v in column], dtype=np.int64)
    try:
        if present:
            return np.float64, np.array([float(v) if v else np.nan for v in column])
    except ValueError:
        pass
    width = max((len(v) for v in column), default=1) or 1
    return f"U{width}", np.array(column, dtype=f"U{width}")


def _frame(table: npt.NDArray[np.void]) -> Any:
    try:
        import pandas
    except ImportError as error:
        raise ImportError("as_frame=True needs pandas (pip install pandas)") from error
    return pandas.DataFrame.from_records(table)


@documented("sweep")
def sweep(
    experiment: str | os.PathLike[str],
    *,
    out: str | os.PathLike[str] | None = None,
    threads: int | None = None,
    shard: str | None = None,
    fixed_horizon: bool | None = None,
    progress: bool = False,
    as_frame: bool = False,
) -> Any:
    """Runs an experiment's gait sweep (docs/sweeps.md), as ``finwing sweep``.

    Args:
        experiment: the experiment TOML file.
        out: the output folder (journal.tsv, grid.csv, sweep.json); a run
            into a folder that holds part of the same sweep resumes it.
            None: a temporary folder, removed afterwards.
        progress: a progress bar with ETA on stderr.
        as_frame: a pandas DataFrame instead of the structured array.

    The other keywords are the keys of ``finwing sweep`` (below); None takes
    the default.

    Returns grid.csv: one row per grid point, the swept keys, then the
    result columns (``mean_speed``, ``turn_rate``, ``cost_energy``, ...,
    ``status``). Raises ValueError for a bad experiment.
    """
    with _folder(out) as folder:
        keys = {
            "experiment": os.fspath(experiment),
            "out": folder,
            "threads": threads,
            "shard": shard,
            "fixed_horizon": fixed_horizon,
        }
        _finwing.sweep(key_texts("sweep", keys), out is None, flag("progress", progress, "sweep"))
        table = read_table(pathlib.Path(folder) / "grid.csv")
    return _frame(table) if flag("as_frame", as_frame, "sweep") else table


@dataclass(frozen=True)
class Tunnel:
    """The result of ``finwing.tunnel``.

    Attributes:
        points: tunnel.csv, one row per point (alpha_deg, re, u, freq_hz,
            k, CL, CD, ...).
        fits: fits.json, the linear model (5.1) per angle and Reynolds
            number with its intervals.
        report: the run's counts and times.
    """

    points: npt.NDArray[np.void] = field(repr=False)
    fits: dict[str, Any]
    report: dict[str, Any]


@documented("tunnel")
def tunnel(
    model: str | os.PathLike[str] = "ornithopter",
    *,
    alpha_deg: str | None = None,
    re: str | None = None,
    freq_hz: str | None = None,
    out: str | os.PathLike[str] | None = None,
    threads: int | None = None,
    settle_periods: int | None = None,
    periods: int | None = None,
    steps_per_period: int | None = None,
    hold_period: float | None = None,
    progress: bool = False,
) -> Tunnel:
    """The ornithopter's wind-tunnel campaign (Sec. 5.2), as ``finwing tunnel``.

    ``alpha_deg``, ``re`` and ``freq_hz`` are lists (``"0,7,12"``) or ranges
    (``"start:stop:count"``), as on the command line. ``out`` as in
    ``sweep``. The keys are those of ``finwing tunnel`` (below); bad values
    raise ValueError with its message.
    """
    source, is_xml = resolve_model(model)
    with _folder(out) as folder, tempfile.TemporaryDirectory(prefix="finwing-") as scratch:
        if is_xml:
            source_file = pathlib.Path(scratch) / "model.xml"
            source_file.write_text(source, encoding="utf-8")
            source = str(source_file)
        keys = {
            "model": source,
            "alpha_deg": alpha_deg,
            "re": re,
            "freq_hz": freq_hz,
            "out": folder,
            "threads": threads,
            "settle_periods": settle_periods,
            "periods": periods,
            "steps_per_period": steps_per_period,
            "hold_period": hold_period,
        }
        report = _finwing.tunnel(
            key_texts("tunnel", keys), out is None, flag("progress", progress, "tunnel")
        )
        points = read_table(pathlib.Path(folder) / "tunnel.csv")
        fits = json.loads((pathlib.Path(folder) / "fits.json").read_text(encoding="utf-8"))
    return Tunnel(points, fits, json.loads(report))


class _folder:
    """The given output folder as given (the library refuses an empty one),
    or a temporary one removed on exit."""

    def __init__(self, out: str | os.PathLike[str] | None) -> None:
        self._out = out
        self._temporary: tempfile.TemporaryDirectory[str] | None = None

    def __enter__(self) -> str:
        if self._out is not None:
            return os.fspath(self._out)
        self._temporary = tempfile.TemporaryDirectory(prefix="finwing-")
        return self._temporary.name

    def __exit__(self, *exc: object) -> None:
        if self._temporary is not None:
            self._temporary.cleanup()
