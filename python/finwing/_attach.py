"""finwing.attach: finwing's fluid forces on an MJCF model written by anyone."""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

from ._library import _finwing
from ._values import tree


def attach(
    model: str | os.PathLike[str],
    spec: Mapping[str, Any] | str | os.PathLike[str],
    *,
    out: str | os.PathLike[str] | None = None,
) -> str:
    """Adds finwing's plugins to an existing MJCF model, as ``finwing attach``.

    Args:
        model: the MJCF file (its includes and assets are resolved from its
            folder).
        spec: what to add, as a TOML file or as a dict with the same keys
            (docs/attach.md): the medium, ``foils`` (bodies, coefficients,
            chords and axes given or measured from the geoms), ``gait`` (the
            gait servo on chosen joints), ``downwash``, ``added_mass`` and
            ``buoyancy``.
        out: also write the result to this file, atomically: a failed
            write leaves the file as it was.

    Returns the new MJCF text, which loads in any MuJoCo program with
    finwing's plugin library (``import finwing`` loads it). Raises
    ValueError naming the body, joint or key for what finwing cannot
    handle (a body without a geom, a degenerate chord, unknown names,
    NaN or out-of-range values).
    """
    path = os.fspath(model)
    if not os.path.isfile(path):
        raise ValueError(f"finwing.attach: model '{path}': no such file")
    out_path = "" if out is None else os.fspath(out)
    if isinstance(spec, Mapping):
        return str(_finwing.attach_dict(path, tree(spec, "spec", "finwing.attach"), out_path))
    return str(_finwing.attach_file(path, os.fspath(spec), out_path))
