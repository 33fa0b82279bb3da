"""Saved XML of every bundled and generated model reloads.

MuJoCo's XML writer (mj_saveLastXML, MjSpec.to_xml) keeps 6 significant
digits. A diagonal inertia with A + B = C exactly (a thin plate) is refused
on reload once C rounds up and A, B down ("inertia must satisfy A + B >=
C"); the generators write inertias that keep the inequality at 6 digits.
The reloaded model is the original to the writer's 6 digits.
"""

from __future__ import annotations

import pathlib
import shutil
from typing import Any

import mujoco
import numpy as np
import pytest

import finwing

MODELS = sorted(pathlib.Path(finwing.models_dir()).glob("*.xml"))
PRESETS = ["text", "appendix", "carangiform", "anguilliform"]

# Arrays of the compiled model that the saved text must keep, to the
# writer's 6 significant digits.
KEY_ARRAYS = [
    "body_pos",
    "body_quat",
    "body_ipos",
    "body_iquat",
    "body_mass",
    "body_inertia",
    "jnt_axis",
    "jnt_pos",
    "jnt_stiffness",
    "dof_damping",
    "geom_size",
    "geom_pos",
    "site_pos",
    "site_quat",
    "actuator_gear",
    "plugin_attr",
]


def per_link(links: int) -> dict[str, Any]:
    """Per-link morphology keys for `links` links, the same on every link."""
    return {
        "beta_b": [0.8],
        "beta": [0.2 / links] * links,
        "beta_f": [0.5] * links,
        "mass_peduncle": [0.75] * links,
        "mass_fin": [1.0] * links,
        "cl": [1.0] + [6.0] * links,
        "cd": [2.0] * (links + 1),
        "cd_linear": [2.0],
        "c_gamma": [1.0],
        "span": [1.0],
        "vortex_span": ["inf"],
        "bd_peduncle": [0.0],
        "bd_fin": [0.0],
    }


def assert_same_model(original: mujoco.MjModel, saved: mujoco.MjModel) -> None:
    assert (saved.nbody, saved.njnt, saved.ngeom, saved.nsite, saved.nu, saved.nplugin) == (
        original.nbody,
        original.njnt,
        original.ngeom,
        original.nsite,
        original.nu,
        original.nplugin,
    )
    assert saved.opt.timestep == original.opt.timestep
    assert saved.opt.integrator == original.opt.integrator
    for name in KEY_ARRAYS:
        a, b = getattr(original, name), getattr(saved, name)
        if name == "plugin_attr":
            assert bytes(a) == bytes(b), name
            continue
        np.testing.assert_allclose(b, a, rtol=5e-6, atol=1e-12, err_msg=name)
    # The triangle inequality, which the reload checks, holds in the original
    # with a margin the rounding keeps.
    inertia = original.body_inertia[1:]
    assert np.all(inertia.sum(axis=1) - 2 * inertia.max(axis=1) >= 0)


def reload_both_ways(model_xml_path: pathlib.Path, tmp_path: pathlib.Path) -> None:
    original = mujoco.MjModel.from_xml_path(str(model_xml_path))
    # MjSpec.to_xml, reloaded beside the meshes the model names.
    spec = mujoco.MjSpec.from_file(str(model_xml_path))
    spec.compile()
    folder = tmp_path / "saved"
    folder.mkdir()
    meshes = model_xml_path.parent / "meshes"
    if meshes.is_dir():
        shutil.copytree(meshes, folder / "meshes")
    spec_file = folder / "spec.xml"
    spec_file.write_text(spec.to_xml())
    assert_same_model(original, mujoco.MjModel.from_xml_path(str(spec_file)))
    # mj_saveLastXML of the model just loaded.
    mujoco.MjModel.from_xml_path(str(model_xml_path))
    last = folder / "last.xml"
    mujoco.mj_saveLastXML(str(last), original)
    assert_same_model(original, mujoco.MjModel.from_xml_path(str(last)))


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_saved_bundled_model_reloads(path: pathlib.Path, tmp_path: pathlib.Path) -> None:
    reload_both_ways(path, tmp_path)


@pytest.mark.parametrize("links", [1, 2, 3, 4])
@pytest.mark.parametrize("preset", PRESETS)
def test_saved_generated_fish_reloads(preset: str, links: int, tmp_path: pathlib.Path) -> None:
    path = tmp_path / "fish.xml"
    path.write_text(finwing.fish(preset, links=links, **per_link(links)))
    reload_both_ways(path, tmp_path)


def test_saved_generated_ornithopter_reloads(tmp_path: pathlib.Path) -> None:
    path = tmp_path / "ornithopter.xml"
    path.write_text(finwing.ornithopter())
    reload_both_ways(path, tmp_path)
