"""finwing: fluid forces for bodies that swim and fly, in MuJoCo.

``import finwing`` loads finwing's plugin library into this process's
``mujoco`` (the same ``libmujoco``), so that models with ``finwing.foil``,
``finwing.added_mass``, ``finwing.gait_servo``, ... load and step with
plain ``mujoco.mj_step``. On top of that:

- models: ``fish``, ``ornithopter``, ``model_path``, ``attach``;
- runs: ``run`` (a ``Run``), ``compare``, ``sweep``, ``tunnel``; their keys,
  as the command line declares them: ``request_keys``;
- a live model's servo: ``set_gait``, ``gait``, ``start_on_path``;
- the Gymnasium environment ``finwing/Tuna-v0`` (``finwing.envs``), registered
  by ``import finwing`` when Gymnasium is installed.

Bad input raises ValueError with finwing's message (file, element, key,
valid range); a failed simulation raises RuntimeError. See docs/python.md.
"""

from __future__ import annotations

from ._attach import attach
from ._library import plugin_library
from ._live import gait, set_gait, start_on_path
from ._models import fish, model_path, models_dir, ornithopter, ornithopter_options
from ._requests import request_keys
from ._runs import COMPARE_COLUMNS, Run, compare, run
from ._sweeps import Tunnel, sweep, tunnel

__version__ = "0.1.0"

try:  # registers finwing/Tuna-v0 when Gymnasium is installed
    from . import envs as envs
except ImportError as _error:
    if _error.name != "gymnasium":
        raise

__all__ = [
    "COMPARE_COLUMNS",
    "Run",
    "Tunnel",
    "attach",
    "compare",
    "fish",
    "gait",
    "model_path",
    "models_dir",
    "ornithopter",
    "ornithopter_options",
    "plugin_library",
    "request_keys",
    "run",
    "set_gait",
    "start_on_path",
    "sweep",
    "tunnel",
]
