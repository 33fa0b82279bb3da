"""finwing.foil_sensor read from mujoco.MjData.sensordata under mujoco.mj_step.

The bundled tuna carries one foil sensor per foil (16 values each, world
frame: lift, drag, added-mass force, couple, downwash, power to the fluid;
docs/plugins.md). Their wrenches make up qfrc_passive, so their power is
minus the power of the passive forces. FINWING names the finwing program.
"""

from __future__ import annotations

import os
import pathlib
import subprocess

import mujoco
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FINWING = os.environ.get("FINWING", str(ROOT / "build" / "bin" / "finwing"))
DIM = 16
LIFT, DRAG, DOWNWASH, POWER = slice(0, 3), slice(3, 6), slice(12, 15), 15


@pytest.fixture(scope="module")
def tuna() -> tuple[mujoco.MjModel, mujoco.MjData]:
    path = subprocess.run(
        [FINWING, "--plugin-library"], check=True, capture_output=True, text=True
    ).stdout.strip()
    mujoco.mj_loadPluginLibrary(path)
    model = mujoco.MjModel.from_xml_path(str(ROOT / "models" / "tuna.xml"))
    return model, mujoco.MjData(model)


def foil_sensors(model: mujoco.MjModel) -> list[str]:
    return [
        model.sensor(i).name
        for i in range(model.nsensor)
        if model.sensor_type[i] == mujoco.mjtSensor.mjSENS_PLUGIN
    ]


def test_the_tuna_reads_its_foil_sensors_under_mj_step(tuna) -> None:
    model, data = tuna
    assert foil_sensors(model) == ["body_forces", "fin1_forces"]
    for name in foil_sensors(model):
        assert model.sensor(name).dim[0] == DIM
    mujoco.mj_resetData(model, data)
    data.qvel[0] = 0.3
    for _ in range(200):
        mujoco.mj_step(model, data)
        # mj_step evaluates the sensors at the state it steps from; the
        # forward pass at the new state puts them beside qfrc_passive.
        mujoco.mj_forward(model, data)
        values = {n: data.sensor(n).data.copy() for n in foil_sensors(model)}
        power = sum(v[POWER] for v in values.values())
        passive_power = float(data.qvel @ data.qfrc_passive)
        assert power == pytest.approx(-passive_power, rel=1e-9, abs=1e-9)
    fin = values["fin1_forces"]
    assert np.all(np.isfinite(fin))
    assert np.linalg.norm(fin[LIFT]) > 0 and np.linalg.norm(fin[DRAG]) > 0
    assert np.linalg.norm(fin[DOWNWASH]) > 0  # the body's wake
    assert np.linalg.norm(values["body_forces"][DOWNWASH]) == 0
