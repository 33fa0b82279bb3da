"""finwing's models: the bundled MJCF files and the two generators."""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

from ._library import MODELS_DIR, _finwing
from ._requests import documented as _documented
from ._requests import key_texts as _key_texts
from ._values import key_values


def models_dir() -> str:
    """The folder of the bundled models (``tuna.xml``, ``ornithopter.xml``, ...)."""
    return str(MODELS_DIR)


def model_path(name: str) -> str:
    """The path of a bundled model, by file name with or without ``.xml``.

    Raises ValueError naming the bundled models when there is no such model,
    or when ``name`` is a path (has a ``/``): a bundled model has a bare name.
    """
    if "/" in name or os.sep in name:
        raise ValueError(f"'{name}' is a path, not the name of a bundled model")
    file = name if name.endswith(".xml") else name + ".xml"
    path = MODELS_DIR / file
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in MODELS_DIR.glob("*.xml")))
        raise ValueError(f"no bundled model '{name}'; bundled: {known}")
    return str(path)


@_documented("fish", skip=("out", "meshes", "morphology"))
def fish(
    preset: str | None = None,
    *,
    gait: Mapping[str, Any] | None = None,
    added_mass: bool | None = None,
    downwash: bool | None = None,
    foil_sensors: bool | None = None,
    name: str | None = None,
    timestep: float | None = None,
    integrator: str | None = None,
    **morphology: Any,
) -> str:
    """The MJCF text of a multi-link fish (Sec. 3.2), as ``finwing model fish``.

    Args:
        preset: ``"text"`` (Sec. 3.3), ``"appendix"`` (App. D.2),
            ``"carangiform"`` (L = 2) or ``"anguilliform"`` (L = 4).
        gait: the model's default gait keys (``omega_hz``, ``amp_deg``,
            ``phase_deg``, ...; docs/plugins.md).
        **morphology: morphology keys over the preset's (``links``, ``l0``,
            ``beta``, ``beta_f``, ``mass_fin``, ``cl``, ...; docs/models.md). Lists give one
            value per link.

    The other keywords are the keys of ``finwing model fish`` (below); None
    takes the default. The model loads with finwing's plugins before it is
    returned; it has primitive geoms (``finwing model fish`` writes meshes
    beside a file). Raises ValueError naming the key for a bad morphology or
    gait.
    """
    keys = {
        "preset": preset,
        "added_mass": added_mass,
        "downwash": downwash,
        "foil_sensors": foil_sensors,
        "name": name,
        "timestep": timestep,
        "integrator": integrator,
    }
    return _finwing.fish_mjcf(
        _key_texts("fish", keys),
        key_values(morphology, "fish"),
        key_values(gait or {}, "fish gait"),
    )


def ornithopter(**options: Any) -> str:
    """The MJCF text of the Ch. 5 ornithopter on a sting in a wind tunnel.

    The keyword arguments are the keys of ``finwing model ornithopter``
    (``span``, ``mac``, ``mass``, ``flap_up_deg``, ``law``, ``freq_hz``,
    ``alpha_deg``, ``re``, ...; Table 5.1 defaults) but ``out``:
    ``ornithopter_options()`` lists them, ``request_keys("ornithopter")``
    gives their ranges. Raises ValueError for an unknown key or a bad value,
    with the command's message.
    """
    return _finwing.ornithopter_mjcf(_key_texts("ornithopter", options))


def ornithopter_options() -> list[str]:
    """The keyword arguments ``ornithopter()`` takes."""
    from ._requests import request_keys

    return [k["name"] for k in request_keys("ornithopter") if k["name"] != "out"]


def resolve_model(model: str | os.PathLike[str]) -> tuple[str, bool]:
    """(file path or MJCF text, whether it is text) of a model argument.

    A model is MJCF text (it starts with ``<``), a file, or the bare name of
    a bundled model (``"tuna"``). Text that looks like a path (it has a ``/``
    or ends in ``.xml``) is a file, and the library refuses it when there is
    no such file.
    """
    text = os.fspath(model)
    if text.lstrip().startswith("<"):
        return text, True
    if os.path.isfile(text) or "/" in text or os.sep in text or text.endswith(".xml"):
        return text, False
    return model_path(text), False
