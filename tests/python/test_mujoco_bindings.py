"""finwing's plugins inside MuJoCo's own Python bindings (the pinned wheel).

The plugin library is loaded with mujoco.mj_loadPluginLibrary, as any
MuJoCo user would; the models are stepped with plain mujoco.mj_step.
FINWING names the finwing program (ctest sets it).
"""

from __future__ import annotations

import math
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ElementTree

import mujoco
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = sorted((ROOT / "models").glob("*.xml"))
FINWING = os.environ.get("FINWING", str(ROOT / "build" / "bin" / "finwing"))


def plugin_library() -> str:
    out = subprocess.run([FINWING, "--plugin-library"], check=True, capture_output=True, text=True)
    return out.stdout.strip()


@pytest.fixture(scope="module", autouse=True)
def loaded_plugins() -> None:
    path = plugin_library()
    assert os.path.isabs(path) and os.path.isfile(path), path
    mujoco.mj_loadPluginLibrary(path)


def test_the_library_registers_every_plugin() -> None:
    # The XML loads only if MuJoCo's registry knows every plugin it names.
    names = {
        "finwing.medium",
        "finwing.foil",
        "finwing.downwash",
        "finwing.added_mass",
        "finwing.foil_sensor",
        "finwing.damper",
        "finwing.balance",
        "finwing.gait_servo",
        "finwing.vibration",
    }
    used = set()
    for path in MODELS:
        for plugin in ElementTree.parse(path).getroot().iter("plugin"):
            if "plugin" in plugin.attrib:
                used.add(plugin.attrib["plugin"])
    assert used <= names
    assert {"finwing.foil", "finwing.gait_servo", "finwing.added_mass"} <= used


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_bundled_model_loads_and_steps(path: pathlib.Path) -> None:
    model = mujoco.MjModel.from_xml_path(str(path))
    assert model.nplugin > 0
    data = mujoco.MjData(model)
    for _ in range(200):
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))


def tuna_run(integrator: int, timestep: float, duration: float = 30.0) -> dict[str, float]:
    """The tuna at its default gait (15 Hz, 30 deg, psi_f 90 deg), as
    finwing run starts it: shape on its path at t = 0, 0.3 m/s forward."""
    model = mujoco.MjModel.from_xml_path(str(ROOT / "models" / "tuna.xml"))
    model.opt.integrator = integrator
    model.opt.timestep = timestep
    data = mujoco.MjData(model)
    omega = 2 * math.pi * 15
    amp = math.radians(30)
    psi = math.radians(90)

    def path(t: float) -> tuple[float, float]:
        # Body-relative angles (3.63): phi = -A cos(W t + psi); the fin's
        # hinge is relative to the peduncle.
        phi_p = -amp * math.cos(omega * t)
        phi_f = -amp * math.cos(omega * t + psi)
        return phi_p, phi_f - phi_p

    ped = model.joint("ped1").qposadr[0]
    fin = model.joint("fin1").qposadr[0]
    data.qpos[ped], data.qpos[fin] = path(0.0)
    data.qvel[model.joint("ped1").dofadr[0]] = 0.0
    data.qvel[model.joint("fin1").dofadr[0]] = amp * omega * math.sin(psi)
    data.qvel[0] = 0.3
    dt = model.opt.timestep
    steps = round(duration / dt)
    speed_integral = 0.0
    max_shape_error = 0.0
    max_torque_mismatch = 0.0
    for i in range(steps):
        mujoco.mj_step(model, data)
        t = data.time
        want = path(t)
        max_shape_error = max(
            max_shape_error,
            abs(data.qpos[ped] - want[0]),
            abs(data.qpos[fin] - want[1]),
        )
        # The servo's torques are MuJoCo's actuator forces.
        tau = data.qfrc_actuator[model.joint("ped1").dofadr[0]]
        max_torque_mismatch = max(max_torque_mismatch, abs(tau - data.actuator_force[0]))
        if t > 10.0 + 1e-9:
            speed_integral += dt * math.hypot(data.qvel[0], data.qvel[1])
    return {
        "speed_bl": speed_integral / (duration - 10.0) / 1.0,
        "shape_error": max_shape_error,
        "torque_mismatch": max_torque_mismatch,
        "torque": float(abs(data.actuator_force).max()),
    }


@pytest.mark.parametrize(
    ("integrator", "timestep"),
    [
        # The model's own RK4 at 1 ms.
        (mujoco.mjtIntegrator.mjINT_RK4, 1e-3),
        # Semi-implicit Euler is first order: 3.7 % fast at 1 ms, 0.27 % at
        # 0.1 ms, 0.03 % at 25 us.
        (mujoco.mjtIntegrator.mjINT_EULER, 2.5e-5),
    ],
    ids=["rk4", "euler"],
)
def test_tuna_swims_under_plain_mj_step(integrator: int, timestep: float) -> None:
    r = tuna_run(integrator, timestep)
    # finwing run: 2.991 BL/s (docs/models.md, Fig. 3.16's psi_f = 90 deg).
    assert r["speed_bl"] == pytest.approx(2.991, rel=1e-3)
    # The shape follows its path; the servo's torques act through MuJoCo's
    # actuators.
    assert r["shape_error"] < math.radians(0.5)
    assert r["torque"] > 1.0
    assert r["torque_mismatch"] < 1e-9


def test_finwing_model_without_the_library_names_it() -> None:
    # In a fresh interpreter the library is not loaded: MuJoCo refuses the
    # plugin and the model's own comment, right above <extension>, names the
    # library to load.
    code = (
        "import mujoco, sys\n"
        "try:\n"
        f"    mujoco.MjModel.from_xml_path({str(ROOT / 'models' / 'tuna.xml')!r})\n"
        "except ValueError as e:\n"
        "    print(e)\n"
        "    sys.exit(0)\n"
        "sys.exit(1)\n"
    )
    out = subprocess.run(
        [os.sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert "finwing.medium" in out.stdout
    line = int(out.stdout.split("line ")[-1].split()[0].strip("'"))
    text = (ROOT / "models" / "tuna.xml").read_text().splitlines()
    above = "\n".join(text[max(0, line - 9) : line])
    assert "mj_loadPluginLibrary" in above and "libfinwing.so" in above


def test_bad_key_in_the_bindings_names_the_instance_and_key() -> None:
    # MuJoCo itself only says "plugin->init failed"; finwing's message comes
    # with it, naming the model, the instance, the key and the valid range.
    bad = ROOT / "tests" / "bad_inputs" / "model" / "foil_chord_negative.xml"
    with pytest.raises(ValueError) as error:
        mujoco.MjModel.from_xml_path(str(bad))
    text = str(error.value)
    assert "finwing.foil instance 'wing'" in text
    assert "key 'chord'" in text and "(0, inf) m" in text
