"""finwing.run and finwing.compare: one gait run, and the comparison of the
plugin model with the independent analytic model."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from ._library import _finwing
from ._models import resolve_model
from ._requests import documented, key_texts
from ._values import flag, number, optional_number, text


def gait_pairs(gait: Mapping[str, Any] | None, where: str) -> dict[str, str]:
    """Gait keys as the strict parser takes them (``key=value`` pairs)."""
    return {key: text(key, value, where) for key, value in (gait or {}).items()}


@dataclass(frozen=True)
class Run:
    """The result of ``finwing.run``.

    Attributes:
        summary: the metrics of ``summary.json`` (``mean_speed`` [m/s],
            ``mean_speed_bl`` [l0/s], ``turn_rate`` [rad/s], ``cost_energy``
            J_E (4.5), ``strouhal``, ``timesteps``, ...; docs/cli.md).
        gait: the gait run, as ``key=value`` text.
        columns: the time series' column names (``t`` first).
        table: the time series, one row per sample (float64, rows x columns).
    """

    summary: dict[str, Any]
    gait: str
    columns: tuple[str, ...]
    table: npt.NDArray[np.float64] = field(repr=False)

    def __getitem__(self, column: str) -> npt.NDArray[np.float64]:
        """One column of the time series, e.g. ``run["t"]``."""
        try:
            return self.table[:, self.columns.index(column)]
        except ValueError:
            raise KeyError(f"no column '{column}'; columns: {', '.join(self.columns)}") from None

    @property
    def series(self) -> dict[str, npt.NDArray[np.float64]]:
        """The time series as one NumPy array per column."""
        return {name: self.table[:, i] for i, name in enumerate(self.columns)}


@documented("run", skip=("model", "out"))
def run(
    model: str | os.PathLike[str],
    gait: Mapping[str, Any] | None = None,
    *,
    duration: float | None = None,
    average_from: float | None = None,
    initial_speed: float | None = None,
    sample_interval: float | None = None,
    timestep: float | None = None,
    integrator: str | None = None,
    base_dir: str | os.PathLike[str] = "",
    progress: bool = False,
) -> Run:
    """Runs a model with its gait, as ``finwing run`` does.

    Args:
        model: an MJCF file, MJCF text or a bundled model's name (``"tuna"``).
        gait: gait keys merged over the model's (``omega_hz``, ``amp_deg``,
            ``phase_deg``, ``mean_deg``, ...; docs/plugins.md).
        base_dir: the folder MJCF text's files (meshes) are relative to.
        progress: a progress bar with ETA on stderr.

    The other keywords are the keys of ``finwing run`` (below); None takes
    the default. Raises ValueError for bad input (the message names the key
    and the valid range), RuntimeError when the simulation fails.
    """
    source, is_xml = resolve_model(model)
    keys = {
        "duration": duration,
        "average_from": average_from,
        "initial_speed": initial_speed,
        "sample_interval": sample_interval,
        "timestep": timestep,
        "integrator": integrator,
    }
    summary, gait_text, columns, table = _finwing.run(
        source,
        is_xml,
        os.fspath(base_dir),
        gait_pairs(gait, "gait"),
        key_texts("run", keys),
        flag("progress", progress, "run"),
    )
    return Run(json.loads(summary), gait_text, tuple(columns), table)


COMPARE_COLUMNS = (
    "t",
    "plugin_x",
    "plugin_y",
    "plugin_theta",
    "analytic_x",
    "analytic_y",
    "analytic_theta",
    "reference_x",
    "reference_y",
    "reference_theta",
)


def compare(
    fish: str | os.PathLike[str] = "text",
    gait: Mapping[str, Any] | None = None,
    *,
    duration: float = 30.0,
    average_from: float = 10.0,
    initial_speed: float = 0.3,
    timestep: float | None = None,
    reference: str = "",
    diagnose: bool = True,
) -> dict[str, Any]:
    """The plugin model against the analytic model, as ``finwing compare``.

    Args:
        fish: a generated fish MJCF file, a morphology TOML file or a preset
            name (``"text"``, ``"appendix"``, ``"carangiform"``,
            ``"anguilliform"``).
        gait: gait keys over the fish's default gait.
        reference: ``"mujoco-ellipsoid"`` also runs MuJoCo's own fluid model.
        diagnose: rerun each model more accurately when they disagree.

    Returns the results of ``compare.json`` (``plugin``, ``analytic``,
    ``mean_speed_rel_err``, ``max_position_err_bl``, ``max_heading_err_rad``,
    ``acceptance``, ``verdict``, ...) and ``trajectories``, a structured
    array with the fields of ``COMPARE_COLUMNS`` (x, y [m], theta_b [rad]).
    """
    result_json, table = _finwing.compare(
        os.fspath(fish),
        gait_pairs(gait, "gait"),
        number("duration", duration, "finwing.compare"),
        number("average_from", average_from, "finwing.compare"),
        number("initial_speed", initial_speed, "finwing.compare"),
        optional_number("timestep", timestep, "finwing.compare"),
        text("reference", reference, "finwing.compare"),
        flag("diagnose", diagnose, "finwing.compare"),
    )
    result: dict[str, Any] = json.loads(result_json)
    dtype = np.dtype([(name, np.float64) for name in COMPARE_COLUMNS])
    result["trajectories"] = np.ascontiguousarray(table).view(dtype).reshape(-1)
    return result
