"""make bench: the step rate of finwing/Tuna-v0 against plain mujoco.mj_step
on the same model, side by side in one process pinned to one core.

Prints, for each action variant and frame_skip, the environment's steps per
second, the physics steps per second through it, and their ratio to a
Python loop of plain ``mujoco.mj_step`` on the same model, each the best of
several repeats.
"""

from __future__ import annotations

import argparse
import os
import time

import mujoco
import numpy as np

import finwing
from finwing.envs.tuna import TunaEnv


def best_rate(run: object, repeats: int) -> float:
    """The best of `repeats` rates [1/s] of run() -> number of steps done."""
    best = 0.0
    for _ in range(repeats):
        start = time.perf_counter()
        steps = run()  # type: ignore[operator]
        best = max(best, steps / (time.perf_counter() - start))
    return best


def plain_rate(model: mujoco.MjModel, steps: int, repeats: int) -> float:
    data = mujoco.MjData(model)

    def run() -> int:
        mujoco.mj_resetData(model, data)
        data.qvel[0] = 0.3
        for _ in range(steps):
            mujoco.mj_step(model, data)
        return steps

    return best_rate(run, repeats)


def env_rate(env: TunaEnv, action: np.ndarray, steps: int, repeats: int) -> float:
    def run() -> int:
        env.reset(seed=0)
        for _ in range(steps):
            env.step(action)
        return steps

    return best_rate(run, repeats)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--physics-steps", type=int, default=20000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    print(f"finwing/Tuna-v0 against plain mujoco.mj_step (mujoco {mujoco.__version__}, one core)")
    print(
        f"{'variant':>8} {'frame_skip':>10} {'env steps/s':>12} {'physics/s':>10} "
        f"{'plain/s':>9} {'ratio':>6}"
    )
    gait = np.array([15.0, 30.0, 90.0])
    for kind, action in (("gait", gait), ("torque", np.array([1.0, -1.0]))):
        for frame_skip in (1, 10):
            env = TunaEnv(kind, frame_skip=frame_skip, duration=1e9)
            plain = plain_rate(env.model, args.physics_steps, args.repeats)
            rate = env_rate(env, action, args.physics_steps // frame_skip, args.repeats)
            physics = rate * frame_skip
            print(
                f"{kind:>8} {frame_skip:>10} {rate:>12.0f} {physics:>10.0f} "
                f"{plain:>9.0f} {physics / plain:>6.2f}"
            )
    print(f"plugin library: {finwing.plugin_library()}")


if __name__ == "__main__":
    main()
