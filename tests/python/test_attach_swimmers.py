"""`finwing attach` on two swimmers nobody here wrote: Gymnasium's
swimmer.xml and dm_control's 6-link swimmer, each with its own fluid model
off, finwing's foils on every segment and a travelling wave of the gait
servo on its joints. Stepped with plain mujoco.mj_step, each must swim
forward. FINWING names the finwing program (ctest sets it).
"""

from __future__ import annotations

import importlib.util
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ElementTree

import mujoco
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FINWING = os.environ.get("FINWING", str(ROOT / "build" / "bin" / "finwing"))
_spec = importlib.util.spec_from_file_location(
    "attach_swimmers", ROOT / "scripts" / "attach_swimmers.py"
)
swimmers = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(swimmers)


@pytest.fixture(scope="module", autouse=True)
def loaded_plugins() -> None:
    out = subprocess.run([FINWING, "--plugin-library"], check=True, capture_output=True, text=True)
    mujoco.mj_loadPluginLibrary(out.stdout.strip())


@pytest.mark.parametrize("name", sorted(swimmers.CASES))
def test_swims_forward_with_finwing_foils(name: str, tmp_path) -> None:
    spec_name, root, forward = swimmers.CASES[name]
    model = swimmers.source_model(name, tmp_path)
    out = swimmers.attach(
        FINWING, model, ROOT / "experiments" / spec_name, tmp_path / "attached.xml"
    )
    xml = ElementTree.parse(out).getroot()
    option = xml.find("option")
    assert option is None or float(option.get("density", "0")) == 0
    foils = xml.findall("./extension/plugin[@plugin='finwing.foil']/instance")
    m = mujoco.MjModel.from_xml_path(str(out))
    moving = [b for b in range(1, m.nbody) if m.body_weldid[b] != 0]
    assert len(foils) == len(moving)
    speed, positions = swimmers.forward_speed(out, root, forward)
    assert np.all(np.isfinite(positions))
    assert speed > 0.02, speed
    # Steady: each of the last periods moves it forward.
    steps = np.diff(positions[3:] @ forward)
    assert np.all(steps > 0), steps


def test_refuses_an_unknown_body_and_writes_nothing(tmp_path) -> None:
    spec = tmp_path / "spec.toml"
    spec.write_text('forward = [1, 0, 0]\n[foils]\nbodies = ["tail"]\ncl = 1\ncd = 2\n')
    model = swimmers.source_model("gymnasium", tmp_path)
    out = tmp_path / "out.xml"
    run = subprocess.run(
        [FINWING, "attach", str(model), "--spec", str(spec), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 1
    assert "swimmer.xml" in run.stderr and "tail" in run.stderr
    assert list(tmp_path.glob("out*")) == []
