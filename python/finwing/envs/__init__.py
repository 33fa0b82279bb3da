"""finwing's Gymnasium environments.

``finwing/Tuna-v0``: the bundled tuna (``tuna.xml``, Sec. 3.3) swimming in
still water under plain ``mujoco.mj_step``, driven either by its gait
(``action="gait"``, the default: tail-beat rate, amplitude and fin phase) or
by its joint torques (``action="torque"``). ``import finwing`` registers
it; ``gymnasium.make("finwing:finwing/Tuna-v0")`` imports finwing itself.
"""

from __future__ import annotations

import gymnasium

ENV_ID = "finwing/Tuna-v0"


def register_envs() -> None:
    """Registers ``finwing/Tuna-v0`` with Gymnasium (idempotent)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="finwing.envs.tuna:TunaEnv")


register_envs()
