"""``finwing/Tuna-v0``: the bundled tuna as a Gymnasium environment.

The fish is finwing's tuna model (the text set of Sec. 3.3: body, peduncle
and caudal fin; lift, drag, downwash and added mass) in still water,
stepped with plain ``mujoco.mj_step`` at the model's 1 ms RK4 step. All the
physics is in finwing's MuJoCo plugins; this module only chooses inputs and
reads outputs.

Actions (``action=``):
    ``"gait"``: (omega_hz, amp_deg, phase_deg), the tail-beat rate Omega/2pi
        [Hz], the stroke amplitude of both coordinates [deg] and the fin's
        phase psi_f [deg] (3.63); finwing's gait servo holds the shape on
        that gait. A new gait takes effect at once; the servo's correction
        (rate w, docs/plugins.md) brings the shape onto the new path.
    ``"torque"``: the torques on the peduncle and fin hinges [N m]; the
        gait servo is replaced by two motors.

Observation (float64, 9 values): the nose velocity in the body frame
(u forward, v to the left) [m/s], the yaw rate [rad/s], cos and sin of the
heading theta_b, the two shape angles phi_p, phi_f (body-relative, (3.2))
[rad] and their rates [rad/s].

Reward per step: forward progress minus a J_E-style input-energy cost,
    r = dx / l0 - energy_weight * sum_substeps dt * (phi_p_ddot^2 + phi_f_ddot^2),
dx the nose's displacement along the world x axis (the initial heading)
[m], l0 the body length [m]. Over a gait period the cost is
energy_weight * T * J_E^2, J_E the T-averaged 2-norm of the shape
accelerations (4.5). The default weight 1e-8 s^3/rad^2 makes it 7.7 % of the
progress at the default gait (15 Hz, 30 deg, psi_f = 90 deg).

Episodes end by time (truncation at ``duration`` seconds), or when MuJoCo
finds the state unstable (its BADQACC, BADQPOS or BADQVEL warning, after
which it resets the state itself, or non-finite accelerations): that step
returns ``terminated=True``, a reward of 0 and ``info["diverged"]``, the
reason; stepping on before ``reset`` raises RuntimeError. ``reset``
with a seed perturbs the initial forward speed (0.3 m/s, App. D.2) and the
heading by up to ``reset_noise_scale`` (relative and in rad); the same seed
gives the same episode. ``reset(options={"gait": (omega_hz,
amp_deg, phase_deg)})`` starts the shape on that gait's path instead of
the model's own (15 Hz, 30 deg, psi_f = 90 deg); a slow gait started from
another gait's path carries that start's kick for tens of seconds.

``info`` holds the time, the nose position and its mean speed over the
step, the step's energy cost, and the foil sensors' outputs (lift, drag,
added-mass force, downwash, fluid power per foil; docs/plugins.md) when the
model has them.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium
import mujoco
import numpy as np
import numpy.typing as npt
from gymnasium import spaces

from .._library import _finwing
from .._live import gait, set_gait, start_on_path
from .._models import model_path
from .._values import integer, number

GAIT_LOW = np.array([0.5, 0.0, -180.0])
GAIT_HIGH = np.array([40.0, 55.0, 180.0])
FOIL_SENSOR = "finwing.foil_sensor"
# MuJoCo's warnings for a state it had to reset (mj_checkAcc/Pos/Vel).
UNSTABLE = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
)

Observation = npt.NDArray[np.float64]


def torque_model(path: str, torque_limit: float) -> mujoco.MjModel:
    """The model with its gait servo replaced by motors on the same joints."""
    spec = mujoco.MjSpec.from_file(path)
    joints = [actuator.target for actuator in spec.actuators]
    names = [actuator.name for actuator in spec.actuators]
    for actuator in list(spec.actuators):
        spec.delete(actuator)
    for plugin in list(spec.plugins):
        if plugin.plugin_name == "finwing.gait_servo":
            spec.delete(plugin)
    for name, joint in zip(names, joints, strict=True):
        spec.add_actuator(
            name=name,
            target=joint,
            trntype=mujoco.mjtTrn.mjTRN_JOINT,
            ctrlrange=[-torque_limit, torque_limit],
            ctrllimited=True,
        )
    return spec.compile()


def _check(name: str, value: float, valid: bool, expected: str) -> None:
    if not (math.isfinite(value) and valid):
        raise ValueError(f"finwing/Tuna-v0: {name} = {value}; expected {expected}")


class TunaEnv(gymnasium.Env[Observation, npt.NDArray[np.float64]]):
    """The tuna swimming forward; see the module's documentation."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        action: str = "gait",
        *,
        duration: float = 10.0,
        frame_skip: int = 10,
        energy_weight: float = 1e-8,
        torque_limit: float = 20.0,
        reset_noise_scale: float = 0.01,
        initial_speed: float = 0.3,
    ) -> None:
        if action not in ("gait", "torque"):
            raise ValueError(f"finwing/Tuna-v0: action = '{action}'; expected 'gait' or 'torque'")
        where = "finwing/Tuna-v0"
        duration = number("duration", duration, where)
        frame_skip = integer("frame_skip", frame_skip, where)
        energy_weight = number("energy_weight", energy_weight, where)
        torque_limit = number("torque_limit", torque_limit, where)
        reset_noise_scale = number("reset_noise_scale", reset_noise_scale, where)
        initial_speed = number("initial_speed", initial_speed, where)
        _check("duration", duration, duration > 0, "> 0 s")
        _check("energy_weight", energy_weight, energy_weight >= 0, ">= 0 s^3/rad^2")
        _check("torque_limit", torque_limit, torque_limit > 0, "> 0 N m")
        _check("reset_noise_scale", reset_noise_scale, 0 <= reset_noise_scale < 1, "in [0, 1)")
        _check("initial_speed", initial_speed, True, "finite [m/s]")
        if frame_skip < 1:
            raise ValueError(
                f"finwing/Tuna-v0: frame_skip = {frame_skip}; expected an integer >= 1"
            )
        path = model_path("tuna")
        self.action_kind = action
        self.model = (
            mujoco.MjModel.from_xml_path(path)
            if action == "gait"
            else torque_model(path, torque_limit)
        )
        self.data = mujoco.MjData(self.model)
        self.duration = duration
        self.frame_skip = frame_skip
        self.energy_weight = energy_weight
        self.reset_noise_scale = reset_noise_scale
        self.initial_speed = initial_speed
        self._diverged = ""  # why the episode ended unstable, until reset
        self.dt = self.model.opt.timestep * self.frame_skip
        m = self.model
        self._x, self._y, self._theta = (m.joint(n).dofadr[0] for n in ("x", "y", "theta"))
        self._ped, self._fin = (m.joint(n).dofadr[0] for n in ("ped1", "fin1"))
        self._qped, self._qfin = (m.joint(n).qposadr[0] for n in ("ped1", "fin1"))
        self._qx, self._qy, self._qtheta = (m.joint(n).qposadr[0] for n in ("x", "y", "theta"))
        self.body_length = float(
            dict(p.split("=") for p in self._morphology().split()).get("l0", 1.0)
        )
        self._sensors = self._foil_sensors()
        self._gait: tuple[float, ...] | None = None
        self._model_gait: dict[str, str] = {}
        if action == "gait":
            self._model_gait = dict(p.split("=", 1) for p in gait(self.model, self.data).split())
        if action == "gait":
            self.action_space = spaces.Box(GAIT_LOW, GAIT_HIGH, dtype=np.float64)
        else:
            self.action_space = spaces.Box(
                -torque_limit, torque_limit, shape=(2,), dtype=np.float64
            )
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(9,), dtype=np.float64)

    def _morphology(self) -> str:
        text_id = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_TEXT, "finwing:morphology")
        if text_id < 0:
            return ""
        start = self.model.text_adr[text_id]
        return str(self.model.text_data[start : start + self.model.text_size[text_id] - 1].decode())

    def _foil_sensors(self) -> dict[str, slice]:
        sensors = {}
        m = self.model
        for i in range(m.nsensor):
            if m.sensor_type[i] != mujoco.mjtSensor.mjSENS_PLUGIN:
                continue
            plugin = m.sensor_plugin[i]
            slot = m.plugin[plugin]
            if _finwing.plugin_name(int(slot)) == FOIL_SENSOR:
                adr = m.sensor_adr[i]
                sensors[m.sensor(i).name] = slice(adr, adr + m.sensor_dim[i])
        return sensors

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        super().reset(seed=seed)
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        self._gait = None
        self._diverged = ""
        if self.action_kind == "gait":
            set_gait(m, d, self._model_gait)  # whatever the last episode set
            start = (options or {}).get("gait")
            if start is not None:
                self._apply_gait(self._action_values(start))
            start_on_path(m, d)
        noise = self.reset_noise_scale
        heading = self.np_random.uniform(-noise, noise)
        speed = self.initial_speed * (1 + self.np_random.uniform(-noise, noise))
        d.qpos[self._qtheta] = heading
        d.qvel[self._x] = speed * math.cos(heading)
        d.qvel[self._y] = speed * math.sin(heading)
        mujoco.mj_forward(m, d)
        return self._observation(), self._info(0.0, 0.0)

    def step(
        self, action: npt.NDArray[np.float64]
    ) -> tuple[Observation, float, bool, bool, dict[str, Any]]:
        m, d = self.model, self.data
        if self._diverged:
            raise RuntimeError(f"finwing/Tuna-v0: {self._diverged}; call reset() first")
        values = self._action_values(action)
        if self.action_kind == "gait":
            self._apply_gait(values)
        else:
            d.ctrl[0], d.ctrl[1] = values  # MuJoCo clamps to ctrlrange
        x0 = d.qpos[self._qx]
        dt = m.opt.timestep
        energy = speed = 0.0
        ped, fin, vx, vy = self._ped, self._fin, self._x, self._y
        qacc, qvel = d.qacc, d.qvel
        warnings, time_before = [d.warning[w].number for w in UNSTABLE], d.time
        for _ in range(self.frame_skip):
            mujoco.mj_step(m, d)
            a_p = qacc[ped]
            a_f = a_p + qacc[fin]
            energy += dt * (a_p * a_p + a_f * a_f)
            speed += math.hypot(qvel[vx], qvel[vy])
        diverged = self._instability(warnings, time_before, energy)
        if diverged:
            self._diverged = diverged
            info = self._info(0.0, 0.0)
            info["diverged"] = diverged
            return self._observation(), 0.0, True, False, info
        cost = self.energy_weight * energy
        reward = (d.qpos[self._qx] - x0) / self.body_length - cost
        truncated = d.time >= self.duration - 0.5 * dt
        info = self._info(speed / self.frame_skip, cost)
        return self._observation(), float(reward), False, bool(truncated), info

    def _instability(self, warnings_before: list[int], time_before: float, energy: float) -> str:
        """Why the last steps are not physics ('' if they are): MuJoCo reset
        an unstable state itself (its reset also clears the counts and the
        time), or the accelerations are not finite."""
        d = self.data
        for warning, before in zip(UNSTABLE, warnings_before, strict=True):
            count = d.warning[warning].number
            if count > before or (count > 0 and d.time < time_before):
                name = warning.name.removeprefix("mjWARN_")
                return (
                    "the simulation became unstable within the step from t = "
                    f"{time_before:.6g} s ({name}: MuJoCo reset the state)"
                )
        # MuJoCo checks qpos and qvel before each step; the energy sums the
        # accelerations of every step.
        if not math.isfinite(energy):
            return f"the accelerations are not finite within the step from t = {time_before:.6g} s"
        return ""

    def _action_values(self, action: npt.NDArray[np.float64]) -> tuple[float, ...]:
        size = 3 if self.action_kind == "gait" else 2
        values = tuple(float(v) for v in np.ravel(action))
        if len(values) != size or not all(math.isfinite(v) for v in values):
            raise ValueError(
                f"finwing/Tuna-v0: action: expected {size} finite values, got {action!r}"
            )
        return values

    def _apply_gait(self, values: tuple[float, ...]) -> None:
        if values == self._gait:
            return
        omega, amp, phase = (
            min(max(v, lo), hi) for v, lo, hi in zip(values, GAIT_LOW, GAIT_HIGH, strict=True)
        )
        set_gait(self.model, self.data, {"omega_hz": omega, "amp_deg": amp, "phase_deg": phase})
        self._gait = values

    def _observation(self) -> Observation:
        d = self.data
        theta = d.qpos[self._qtheta]
        c, s = math.cos(theta), math.sin(theta)
        vx, vy = d.qvel[self._x], d.qvel[self._y]
        phi_p = d.qpos[self._qped]
        phi_f = phi_p + d.qpos[self._qfin]
        rate_p = d.qvel[self._ped]
        rate_f = rate_p + d.qvel[self._fin]
        return np.array(
            [
                c * vx + s * vy,
                -s * vx + c * vy,
                d.qvel[self._theta],
                c,
                s,
                phi_p,
                phi_f,
                rate_p,
                rate_f,
            ]
        )

    def _info(self, speed: float, cost: float) -> dict[str, Any]:
        d = self.data
        info: dict[str, Any] = {
            "time": float(d.time),
            "nose": (float(d.qpos[self._qx]), float(d.qpos[self._qy])),
            "speed": speed,
            "energy_cost": cost,
        }
        if self._sensors:
            info["foils"] = {name: d.sensordata[s].copy() for name, s in self._sensors.items()}
        return info
