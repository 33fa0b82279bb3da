"""finwing's plugins under MuJoCo's state functions, in plain MuJoCo.

Everything a finwing plugin keeps from one step to the next lives in
mjData.plugin_state (the live gait, the medium's velocity), so that
mj_resetData gives a fresh run, mj_setState(mjSTATE_FULLPHYSICS) of a saved
state the same continuation, and mujoco.rollout on reused MjData the run of
serial stepping: bit for bit, on the ornithopter (its balance) and the tuna
(its gait servo and added mass). copy.deepcopy and pickle give an MjData
that continues the run.
"""

from __future__ import annotations

import copy
import gc
import pickle

import mujoco
import numpy as np
import pytest
from mujoco import rollout

import finwing

FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS
MODELS = ["ornithopter", "tuna"]


def load(name: str) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(finwing.model_path(name))


def run(model: mujoco.MjModel, data: mujoco.MjData, steps: int) -> np.ndarray:
    """The FULLPHYSICS state and the sensors after each of `steps` steps."""
    rows = []
    for _ in range(steps):
        mujoco.mj_step(model, data)
        rows.append(np.concatenate([state_of(model, data), data.sensordata]))
    return np.array(rows)


def fresh(model: mujoco.MjModel, steps: int) -> np.ndarray:
    return run(model, mujoco.MjData(model), steps)


def state_of(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    state = np.empty(mujoco.mj_stateSize(model, FULL))
    mujoco.mj_getState(model, data, state, FULL)
    return state


def under_way(name: str, steps: int) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """A model and its data `steps` steps in, the tuna on a gait set live."""
    model = load(name)
    data = mujoco.MjData(model)
    if name == "tuna":
        finwing.set_gait(model, data, {"omega_hz": 6})
    run(model, data, steps)
    return model, data


def assert_bits_equal(a: np.ndarray, b: np.ndarray) -> None:
    assert a.shape == b.shape
    assert np.all(np.isfinite(a))
    different = np.flatnonzero(a.view(np.uint64) != b.view(np.uint64))
    assert different.size == 0, f"{different.size} values differ, first at {different[0]}"


def test_the_plugin_state_is_declared() -> None:
    # The tuna's servo: its gait number; the medium: v_inf x, y, z.
    model = load("tuna")
    sizes = {
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_PLUGIN, i): int(model.plugin_statenum[i])
        for i in range(model.nplugin)
    }
    assert model.npluginstate == 4
    assert [n for n, s in sizes.items() if s == 1] == ["gait"]
    data = mujoco.MjData(model)
    medium = [i for i in range(model.nplugin) if model.plugin_statenum[i] == 3]
    adr = model.plugin_stateadr[medium[0]]
    assert list(data.plugin_state[adr : adr + 3]) == [0.0, 0.0, 0.0]


def test_reset_data_puts_the_model_gait_back() -> None:
    model = load("tuna")
    expected = fresh(model, 300)
    data = mujoco.MjData(model)
    model_gait = finwing.gait(model, data)
    finwing.set_gait(model, data, {"omega_hz": 5, "amp_deg": 20})
    assert "omega_hz=5" in finwing.gait(model, data)
    run(model, data, 50)
    mujoco.mj_resetData(model, data)
    assert finwing.gait(model, data) == model_gait
    assert_bits_equal(run(model, data, 300), expected)


def test_a_set_gait_is_the_run_of_a_fresh_data_with_that_gait() -> None:
    model = load("tuna")
    first = mujoco.MjData(model)
    finwing.set_gait(model, first, {"omega_hz": 5})
    expected = run(model, first, 200)
    data = mujoco.MjData(model)
    finwing.set_gait(model, data, {"omega_hz": 7})
    run(model, data, 30)
    mujoco.mj_resetData(model, data)
    finwing.set_gait(model, data, {"omega_hz": 5})
    assert_bits_equal(run(model, data, 200), expected)


@pytest.mark.parametrize("name", MODELS)
def test_reset_data_gives_a_fresh_run(name: str) -> None:
    model = load(name)
    expected = fresh(model, 300)
    data = mujoco.MjData(model)
    run(model, data, 137)
    mujoco.mj_resetData(model, data)
    assert_bits_equal(run(model, data, 300), expected)


@pytest.mark.parametrize("name", MODELS)
def test_set_state_reproduces_the_continuation(name: str) -> None:
    model, data = under_way(name, 150)
    saved = state_of(model, data)
    expected = run(model, data, 300)
    # The same MjData further on, and a new one: the state alone decides,
    # the gait included.
    run(model, data, 77)
    other = mujoco.MjData(model)
    for target in (data, other):
        mujoco.mj_setState(model, target, saved, FULL)
        target.xfrc_applied[:] = 0
        assert_bits_equal(run(model, target, 300), expected)


@pytest.mark.parametrize("name", MODELS)
def test_rollout_on_reused_data_matches_serial_stepping(name: str) -> None:
    model = load(name)
    steps = 300
    expected = fresh(model, steps)
    start = state_of(model, mujoco.MjData(model))
    data = mujoco.MjData(model)
    nstate = start.size
    for _ in range(3):  # the same MjData, three times
        state, sensordata = rollout.rollout(model, data, start[None, :], nstep=steps)
        assert_bits_equal(np.concatenate([state[0], sensordata[0]], axis=1), expected)
        assert state.shape[-1] == nstate


def test_a_gait_number_no_gait_has_is_a_clear_error() -> None:
    model = load("tuna")
    data = mujoco.MjData(model)
    gait = [i for i in range(model.nplugin) if model.plugin_statenum[i] == 1][0]
    data.plugin_state[model.plugin_stateadr[gait]] = 1e9
    with pytest.raises(
        mujoco.FatalError, match="gait number 1000000000, which no gait of this process has"
    ):
        mujoco.mj_step(model, data)


@pytest.mark.parametrize("name", MODELS)
def test_deepcopy_and_pickle_continue_the_run(name: str) -> None:
    model, data = under_way(name, 100)
    copies = [copy.deepcopy(data), pickle.loads(pickle.dumps(data))]
    expected = run(model, data, 200)
    for other in copies:
        assert finwing.gait(model, other) == finwing.gait(model, data)
        assert_bits_equal(run(model, other, 200), expected)
    # Each MjData frees its own plugin instances: no double free at exit.
    del copies, data
    gc.collect()
