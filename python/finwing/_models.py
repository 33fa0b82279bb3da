"""finwing's models: the bundled MJCF files and the two generators."""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

from ._library import MODELS_DIR, _finwing
from ._values import flag, key_values, number, plain, text


def models_dir() -> str:
    """The folder of the bundled models (``tuna.xml``, ``ornithopter.xml``, ...)."""
    return str(MODELS_DIR)


def model_path(name: str) -> str:
    """The path of a bundled model, by file name with or without ``.xml``.

    Raises ValueError naming the bundled models when there is no such model.
    """
    file = name if name.endswith(".xml") else name + ".xml"
    path = MODELS_DIR / file
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in MODELS_DIR.glob("*.xml")))
        raise ValueError(f"no bundled model '{name}'; bundled: {known}")
    return str(path)


def fish(
    preset: str = "text",
    *,
    gait: Mapping[str, Any] | None = None,
    added_mass: bool = True,
    downwash: bool = True,
    name: str = "",
    timestep: float = 1e-3,
    integrator: str = "RK4",
    **morphology: Any,
) -> str:
    """The MJCF text of a multi-link fish (Sec. 3.2), as ``finwing model fish``.

    Args:
        preset: ``"text"`` (Sec. 3.3), ``"appendix"`` (App. D.2),
            ``"carangiform"`` (L = 2) or ``"anguilliform"`` (L = 4).
        gait: the model's default gait keys (``omega_hz``, ``amp_deg``,
            ``phase_deg``, ...; docs/plugins.md).
        added_mass, downwash: the App. D.1 switches.
        name: the model's name (default: the preset's).
        timestep: the model's ``<option timestep>`` [s].
        integrator: ``"RK4"`` or ``"Euler"``.
        **morphology: morphology keys over the preset's (``links``, ``l0``,
            ``beta``, ``beta_f``, ``mass_fin``, ``cl``, ...; docs/models.md). Lists give one
            value per link.

    The model loads with finwing's plugins before it is returned; it has
    primitive geoms (``finwing model fish`` writes meshes beside a file).
    Raises ValueError naming the key for a bad morphology or gait.
    """
    where = "finwing.fish"
    arguments = (
        text("preset", preset, where),
        key_values(morphology, where),
        key_values(gait or {}, "finwing.fish gait"),
        flag("added_mass", added_mass, where),
        flag("downwash", downwash, where),
        text("name", name, where),
        number("timestep", timestep, where),
        text("integrator", integrator, where),
    )
    try:
        return str(_finwing.fish_mjcf(*arguments))
    except ValueError as error:
        # The generator names the command line's options.
        message = str(error).replace("--set: ", "finwing.fish: ", 1)
        raise ValueError(message.replace("--gait: ", "finwing.fish gait: ", 1)) from None


def ornithopter(**options: Any) -> str:
    """The MJCF text of the Ch. 5 ornithopter on a sting in a wind tunnel.

    The keyword arguments are the options of ``finwing model ornithopter``
    without their dashes: ``span``, ``mac``, ``mass``, ``flap_up_deg``,
    ``law``, ``freq_hz``, ``alpha_deg``, ``re``, ... (Table 5.1 defaults;
    ``ornithopter_options()`` lists them). Raises ValueError for an unknown
    option or a bad value.
    """
    for key, value in options.items():
        text(key, value, "finwing.ornithopter", noun="option")  # refuses NaN
    return str(
        _finwing.ornithopter_mjcf(
            {
                key: plain(key, value, "finwing.ornithopter", noun="option")
                for key, value in options.items()
            }
        )
    )


def ornithopter_options() -> list[str]:
    """The keyword arguments ``ornithopter()`` takes."""
    return list(_finwing.ornithopter_options())


def resolve_model(model: str | os.PathLike[str]) -> tuple[str, bool]:
    """(file path or MJCF text, whether it is text) of a model argument.

    A model is MJCF text (it starts with ``<``), a file, or the name of a
    bundled model.
    """
    text = os.fspath(model)
    if text.lstrip().startswith("<"):
        return text, True
    if os.path.isfile(text):
        return text, False
    return model_path(text), False
