"""The gait servo of a model stepped with plain ``mujoco.mj_step``.

finwing's plugins need no companion to ``mj_step``: the forces, the added
mass and the servo all run inside MuJoCo's own step. These functions only
reach the servo's gait on a live ``mujoco.MjData``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import mujoco

from ._library import _finwing
from ._runs import gait_pairs


def _addresses(model: mujoco.MjModel, data: mujoco.MjData) -> tuple[int, int]:
    if not isinstance(model, mujoco.MjModel) or not isinstance(data, mujoco.MjData):
        raise TypeError("expected a mujoco.MjModel and its mujoco.MjData")
    return model._address, data._address


def set_gait(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    gait: Mapping[str, Any],
    *,
    instance: str = "",
) -> None:
    """Sets gait keys of the model's ``finwing.gait_servo`` on ``data``.

    The keys (``omega_hz``, ``amp_deg``, ``phase_deg``, ...) are merged over
    the servo's current gait on ``data`` and parsed strictly. The live gait
    is part of ``data``'s state (``plugin_state``): ``mj_resetData`` puts
    the model's gait back, ``mj_getState``/``mj_setState`` with
    ``mjSTATE_FULLPHYSICS``, ``mj_copyData`` and ``copy.deepcopy`` carry it
    (docs/plugins.md). ``instance`` names the servo when the model has
    several.
    Raises ValueError for a bad key or value.
    """
    _finwing.servo_set_gait(*_addresses(model, data), gait_pairs(gait, "gait"), instance)


def gait(model: mujoco.MjModel, data: mujoco.MjData, *, instance: str = "") -> str:
    """The servo's current gait on ``data`` as ``key=value`` text."""
    return _finwing.servo_gait(*_addresses(model, data), instance)


def start_on_path(model: mujoco.MjModel, data: mujoco.MjData, *, instance: str = "") -> None:
    """Puts the servo's joints on their gait paths at ``data.time`` (qpos
    and qvel), as ``finwing run`` starts a run; call ``mj_forward`` after."""
    _finwing.servo_start_on_path(*_addresses(model, data), instance)
