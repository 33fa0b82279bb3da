"""finwing/Tuna-v0: Gymnasium's own checks, rollouts, determinism, and the
fixed gait against finwing.run (the same physics under plain mj_step)."""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterator
from typing import Any

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import finwing
from finwing.envs.tuna import TunaEnv

DEFAULT_GAIT = np.array([15.0, 30.0, 90.0])  # omega_hz, amp_deg, phase_deg


@pytest.mark.parametrize("action", ["gait", "torque"])
def test_passes_gymnasiums_env_checker(action: str) -> None:
    env = gymnasium.make("finwing/Tuna-v0", action=action)
    with warnings.catch_warnings():
        # Gymnasium recommends normalized Box spaces; these are in SI units.
        warnings.simplefilter("ignore", UserWarning)
        check_env(env.unwrapped)


@pytest.mark.parametrize("action", ["gait", "torque"])
def test_random_policy_rollout_is_finite_and_truncated_by_time(action: str) -> None:
    env = TunaEnv(action, duration=0.5)
    env.action_space.seed(7)
    obs, info = env.reset(seed=7)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        steps += 1
        assert np.all(np.isfinite(obs)) and math.isfinite(reward) and not terminated
        if truncated:
            break
    assert steps == 50  # 0.5 s of 10 ms steps
    assert info["time"] == pytest.approx(0.5)


def rollout(env: TunaEnv, seed: int, steps: int) -> np.ndarray:
    env.reset(seed=seed)
    env.action_space.seed(seed)
    return np.array([env.step(env.action_space.sample())[0] for _ in range(steps)])


def test_seeded_episodes_repeat_exactly() -> None:
    a = rollout(TunaEnv(), 3, 40)
    b = rollout(TunaEnv(), 3, 40)
    c = rollout(TunaEnv(), 4, 40)
    np.testing.assert_array_equal(a, b)
    assert np.max(np.abs(a - c)) > 1e-3


def episode(
    env: TunaEnv, action: np.ndarray, start_on_it: bool = False
) -> Iterator[tuple[float, dict[str, Any]]]:
    """(reward, info) of every step of a seed-0 episode under one action,
    started on the model's gait path or on the action's."""
    env.reset(seed=0, options={"gait": action} if start_on_it else None)
    truncated = False
    while not truncated:
        _, reward, _, truncated, info = env.step(action)
        yield float(reward), info


def test_fixed_gait_swims_as_finwing_run() -> None:
    env = TunaEnv(duration=30.0)
    speeds, rewards, costs = [], [], []
    for reward, info in episode(env, DEFAULT_GAIT):
        if info["time"] > 10.0 + 1e-9:  # the whole periods of [10, 30] s
            speeds.append(info["speed"])
            rewards.append(reward)
            costs.append(info["energy_cost"])
    run = finwing.run("tuna", {"omega_hz": 15, "amp_deg": 30, "phase_deg": 90})
    assert np.mean(speeds) == pytest.approx(run.summary["mean_speed"], rel=5e-3)
    # The cost over the window is energy_weight * window * J_E^2 (4.5), J_E of
    # the gait's paths as finwing run computes it.
    j_e = run.summary["cost_energy"]
    assert sum(costs) == pytest.approx(env.energy_weight * 20.0 * j_e**2, rel=1e-2)
    # Progress: the nose's net forward displacement in body lengths.
    progress = sum(rewards) + sum(costs)
    assert progress == pytest.approx(run.summary["progress_speed"] * 20.0, rel=5e-3)


@pytest.mark.parametrize(
    "gait",
    [[1.0, 5.0, 90.0], [1.0, 55.0, 90.0], [40.0, 5.0, 90.0], [40.0, 55.0, 90.0]],
    ids=["1Hz_5deg", "1Hz_55deg", "40Hz_5deg", "40Hz_55deg"],
)
def test_the_action_ranges_corners_swim_as_finwing_run(gait: list[float]) -> None:
    # The environment's plain 1 ms RK4 steps against finwing run's policy
    # steps, each started on the gait's path at 0.3 m/s.
    env = TunaEnv(duration=30.0, reset_noise_scale=0.0)
    steps = episode(env, np.array(gait), start_on_it=True)
    speed = np.mean([info["speed"] for _, info in steps if info["time"] > 10.0 + 1e-9])
    omega_hz, amp_deg, phase_deg = gait
    run = finwing.run("tuna", {"omega_hz": omega_hz, "amp_deg": amp_deg, "phase_deg": phase_deg})
    assert speed == pytest.approx(run.summary["mean_speed"], rel=5e-3)


def test_gait_actions_change_the_speed() -> None:
    def mean_speed(gait: np.ndarray) -> float:
        steps = episode(TunaEnv(duration=6.0), gait)
        return float(np.mean([info["speed"] for _, info in steps if info["time"] > 3.0]))

    # Faster tail beats swim faster (Fig. 4.3's contours).
    assert mean_speed(np.array([20.0, 30.0, 90.0])) > 1.2 * mean_speed(DEFAULT_GAIT)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"action": "fins"}, "'gait' or 'torque'"),
        ({"duration": -1.0}, "duration"),
        ({"frame_skip": 0}, "frame_skip"),
        ({"energy_weight": math.nan}, "energy_weight"),
    ],
)
def test_bad_settings_raise_value_error(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        TunaEnv(**kwargs)  # type: ignore[arg-type]


def test_bad_actions_raise_value_error() -> None:
    env = TunaEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="3 finite values"):
        env.step(np.array([15.0, math.nan, 90.0]))
    with pytest.raises(ValueError, match="3 finite values"):
        env.step(np.array([15.0, 30.0]))


@pytest.mark.parametrize(
    ("action", "clipped"),
    [
        ([41.0, 30, 90], [40.0, 30.0, 90.0]),
        ([0.1, -5, 200], [0.5, 0.0, 180.0]),
        (np.array([15.0, 60.0, -181.0]), [15.0, 55.0, -180.0]),
    ],
)
def test_gait_actions_outside_the_box_are_clipped(action: Any, clipped: list[float]) -> None:
    outside, inside = TunaEnv(), TunaEnv()
    outside.reset(seed=5)
    inside.reset(seed=5)
    for _ in range(3):
        a, b = outside.step(action), inside.step(np.array(clipped))
        np.testing.assert_array_equal(a[0], b[0])
        assert a[1:4] == b[1:4]
    assert finwing.gait(outside.model, outside.data) == finwing.gait(inside.model, inside.data)


def test_torque_actions_outside_the_box_are_clipped() -> None:
    outside, inside = TunaEnv("torque"), TunaEnv("torque")
    outside.reset(seed=5)
    inside.reset(seed=5)
    a, b = outside.step([100.0, -100.0]), inside.step([20.0, -20.0])  # type: ignore[arg-type]
    np.testing.assert_array_equal(a[0], b[0])


def test_an_unstable_state_ends_the_episode_with_the_reason() -> None:
    # MuJoCo resets a state it cannot integrate (BADQACC/BADQPOS/BADQVEL);
    # the step that saw it says so instead of a reward from the reset state.
    env = TunaEnv(initial_speed=1e6)
    env.reset(seed=0)
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step(DEFAULT_GAIT)
        if terminated:
            break
        assert abs(reward) < 1e3 * env.initial_speed * env.dt, reward
    assert terminated and not truncated
    assert reward == 0.0 and np.all(np.isfinite(obs))
    assert "the simulation became unstable within the step from t = " in info["diverged"]
    assert "MuJoCo reset the state" in info["diverged"]
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(DEFAULT_GAIT)
    env.initial_speed = 0.3
    env.reset(seed=0)
    assert not env.step(DEFAULT_GAIT)[2]


def test_info_holds_the_foil_sensors_and_their_power_balances_the_servo() -> None:
    env = TunaEnv(duration=16.0)
    m, d = env.model, env.data
    joints = [m.actuator(i).trnid[0] for i in range(m.nu)]
    fluid, servo = [], []
    for _, info in episode(env, DEFAULT_GAIT):
        foils = info["foils"]
        assert sorted(foils) == ["body_forces", "fin1_forces"]
        for name, values in foils.items():
            adr = m.sensor(name).adr[0]
            np.testing.assert_array_equal(values, d.sensordata[adr : adr + 16])
        if info["time"] > 10.0 + 1e-9:
            fluid.append(sum(v[15] for v in foils.values()))
            servo.append(
                sum(d.actuator_force[k] * d.qvel[m.jnt_dofadr[j]] for k, j in enumerate(joints))
            )
    # In steady swimming the servo's work goes to the fluid (docs/plugins.md).
    assert np.mean(fluid) == pytest.approx(np.mean(servo), rel=2e-2)
    assert np.mean(fluid) > 0
