"""Loads finwing's extension module into the user's MuJoCo.

``import mujoco`` comes first: it loads the wheel's ``libmujoco``, and the
module and its plugin library (``libfinwing.so``, beside it) then bind to
that same library. The plugins register themselves with MuJoCo as the
library loads, so every model MuJoCo loads afterwards can use them.
"""

from __future__ import annotations

import ctypes
import os
import pathlib

import mujoco

PACKAGE_DIR = pathlib.Path(__file__).resolve().parent


def _registered_elsewhere() -> bool:
    """Whether MuJoCo already knows finwing's plugins from another copy of
    the plugin library (loaded with mj_loadPluginLibrary before this
    import). A second copy would register the same names again, which
    MuJoCo refuses with a fatal error."""
    library = pathlib.Path(mujoco.__file__).parent / f"libmujoco.so.{mujoco.__version__}"
    if not library.is_file():
        return False
    get_plugin = ctypes.CDLL(str(library)).mjp_getPlugin
    get_plugin.restype = ctypes.c_void_p
    get_plugin.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
    return get_plugin(b"finwing.foil", None) is not None


if _registered_elsewhere():
    raise ImportError(
        "finwing's plugins are already registered in this process by another "
        "copy of libfinwing.so (loaded with mujoco.mj_loadPluginLibrary); "
        "import finwing first, and load finwing.plugin_library() if a "
        "program needs the path"
    )

try:
    from . import _finwing as _finwing
except ImportError as error:  # a libmujoco of another version
    raise ImportError(
        f"finwing could not load its extension module with mujoco "
        f"{mujoco.__version__} ({error}); finwing is built for one MuJoCo "
        f"version: install the mujoco version finwing was built with, or "
        f"rebuild finwing against this one"
    ) from error

# The package's version, its libmujoco's and the build's pin must be one.
if {mujoco.__version__, _finwing.mujoco_loaded_version()} != {_finwing.MUJOCO_VERSION}:
    raise ImportError(
        f"finwing is built for MuJoCo {_finwing.MUJOCO_VERSION}, but this "
        f"process runs mujoco {mujoco.__version__} (libmujoco "
        f"{_finwing.mujoco_loaded_version()}); install mujoco=="
        f"{_finwing.MUJOCO_VERSION} or rebuild finwing"
    )

MODELS_DIR = PACKAGE_DIR / "models"
# finwing's libraries find the bundled models here (experiments name them).
os.environ.setdefault("FINWING_MODELS", str(MODELS_DIR))


def plugin_library() -> str:
    """The absolute path of the plugin library ``libfinwing.so`` in use.

    ``import finwing`` has loaded it already; other programs (MuJoCo's
    ``simulate``, C code) load this file with ``mj_loadPluginLibrary``.
    """
    return _finwing.plugin_library()
