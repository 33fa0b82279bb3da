"""Every function of the package takes NumPy scalars and 0-d arrays as the
Python numbers they equal: the same results, bit for bit, and a TypeError
naming the key and the type for what is not a number."""

from __future__ import annotations

import pathlib
from collections.abc import Callable
from typing import Any

import gymnasium
import mujoco
import numpy as np
import pytest

import finwing
from finwing.envs.tuna import TunaEnv

# np.array(v) is a 0-d array; each converts v to a NumPy value.
NUMPY_TYPES: dict[str, Callable[[Any], Any]] = {
    "float64": np.float64,
    "float32": np.float32,
    "int64": np.int64,
    "0-d array": np.array,
}


def plain(value: Any) -> Any:
    """The Python number a NumPy value equals."""
    return value.item() if isinstance(value, (np.generic, np.ndarray)) else value


@pytest.fixture(params=list(NUMPY_TYPES), ids=list(NUMPY_TYPES))
def to_numpy(request: pytest.FixtureRequest) -> Callable[[Any], Any]:
    return NUMPY_TYPES[request.param]


def test_run(to_numpy: Callable[[Any], Any]) -> None:
    gait = {"omega_hz": to_numpy(10), "amp_deg": to_numpy(20)}
    settings = {"duration": to_numpy(2), "average_from": to_numpy(1)}
    numpy_run = finwing.run(
        "tuna", gait, initial_speed=to_numpy(1), sample_interval=to_numpy(0), **settings
    )
    plain_run = finwing.run(
        "tuna",
        {k: plain(v) for k, v in gait.items()},
        initial_speed=plain(to_numpy(1)),
        sample_interval=plain(to_numpy(0)),
        **{k: plain(v) for k, v in settings.items()},
    )
    assert "omega_hz=10" in numpy_run.gait and numpy_run.gait == plain_run.gait
    for key in ("mean_speed", "turn_rate", "cost_energy", "stroke_length"):
        assert numpy_run.summary[key] == plain_run.summary[key], key
    np.testing.assert_array_equal(numpy_run.table, plain_run.table)


def test_compare(to_numpy: Callable[[Any], Any]) -> None:
    def result(value: Callable[[Any], Any]) -> dict[str, Any]:
        return finwing.compare(
            "text",
            {"omega_hz": value(10)},
            duration=value(2),
            average_from=value(1),
            initial_speed=value(1),
            diagnose=np.False_ if value is to_numpy else False,  # type: ignore[arg-type]
        )

    numpy_result, plain_result = result(to_numpy), result(lambda v: plain(to_numpy(v)))
    for key in ("mean_speed_plugin", "mean_speed_analytic", "max_position_err_bl"):
        assert numpy_result[key] == plain_result[key], key
    assert "omega_hz=10" in numpy_result["gait"]


def test_fish_and_ornithopter(to_numpy: Callable[[Any], Any]) -> None:
    def fish(value: Callable[[Any], Any], switch: Any) -> str:
        return finwing.fish(
            "text", gait={"omega_hz": value(10)}, l0=value(1), added_mass=switch, downwash=switch
        )

    assert fish(to_numpy, np.True_) == fish(lambda v: plain(to_numpy(v)), True)
    options = {"freq_hz": to_numpy(10), "alpha_deg": to_numpy(20), "re": to_numpy(13000)}
    assert finwing.ornithopter(**options) == finwing.ornithopter(
        **{k: plain(v) for k, v in options.items()}
    )


def test_whole_numbers_and_lists_of_the_ornithopter() -> None:
    numpy_options = {"elements": np.int64(6), "alpha_range_deg": np.array([0.0, 30.0])}
    assert finwing.ornithopter(**numpy_options) == finwing.ornithopter(
        elements=6, alpha_range_deg=[0.0, 30.0]
    )


def test_set_gait(to_numpy: Callable[[Any], Any]) -> None:
    model = mujoco.MjModel.from_xml_path(finwing.model_path("tuna"))
    numpy_data, plain_data = mujoco.MjData(model), mujoco.MjData(model)
    gait = {"omega_hz": to_numpy(10), "amp_deg": to_numpy(20)}
    finwing.set_gait(model, numpy_data, gait)
    finwing.set_gait(model, plain_data, {k: plain(v) for k, v in gait.items()})
    assert finwing.gait(model, numpy_data) == finwing.gait(model, plain_data)
    assert "omega_hz=10 " in finwing.gait(model, numpy_data) + " "


def test_tunnel_and_sweep(tmp_path: pathlib.Path) -> None:
    numpy_args = {
        "alpha_deg": np.float32(5),
        "re": np.int64(13000),
        "freq_hz": np.array([0.0, 12.0]),
        "threads": np.int64(1),
        "settle_periods": np.int64(1),
        "periods": np.int64(1),
        "steps_per_period": np.int64(100),
        "progress": np.False_,
    }
    by_numpy = finwing.tunnel(**numpy_args)  # type: ignore[arg-type]
    by_plain = finwing.tunnel(
        alpha_deg="5.0",
        re="13000",
        freq_hz="0.0,12.0",
        threads=1,
        settle_periods=1,
        periods=1,
        steps_per_period=100,
    )
    for column in ("alpha_deg", "re", "freq_hz", "CL", "CD"):
        np.testing.assert_array_equal(by_numpy.points[column], by_plain.points[column])
    experiment = tmp_path / "e.toml"
    experiment.write_text(
        'name = "numpy"\n[model]\npreset = "appendix"\n[[axis]]\nkey = "omega_hz"\n'
        'values = "4,8"\n[run]\nmode = "fixed"\nduration = 2\naverage_from = 1\n'
    )
    grid = finwing.sweep(experiment, threads=np.int64(1), fixed_horizon=np.False_)  # type: ignore[arg-type]
    np.testing.assert_array_equal(
        grid["mean_speed"], finwing.sweep(experiment, threads=1)["mean_speed"]
    )


def test_attach_spec_values(tmp_path: pathlib.Path) -> None:
    swimmer = pathlib.Path(gymnasium.__file__).parent / "envs/mujoco/assets/swimmer.xml"
    spec = {
        "foils": {"bodies": "all", "cl": np.float32(1), "cd": np.array(2.0)},
        "gait": {
            "joints": np.array(["motor1_rot", "motor2_rot"]),
            "omega_hz": np.int64(1),
            "amp_deg": np.float64(40),
        },
        "forward": np.array([1, 0, 0]),
    }
    plain_spec = {
        "foils": {"bodies": "all", "cl": 1.0, "cd": 2.0},
        "gait": {"joints": ["motor1_rot", "motor2_rot"], "omega_hz": 1, "amp_deg": 40.0},
        "forward": [1, 0, 0],
    }
    assert finwing.attach(swimmer, spec) == finwing.attach(swimmer, plain_spec)
    with pytest.raises(TypeError, match=r"spec key 'spec.foils.cl' has a value of type complex"):
        finwing.attach(swimmer, {"foils": {"bodies": "all", "cl": 1j}})


def test_tuna_env_settings() -> None:
    by_numpy = TunaEnv(duration=np.float64(0.2), frame_skip=np.int64(5))  # type: ignore[arg-type]
    by_plain = TunaEnv(duration=0.2, frame_skip=5)
    for env in (by_numpy, by_plain):
        env.reset(seed=1)
    action = np.array([15.0, 30.0, 90.0], dtype=np.float32)
    numpy_step, plain_step = by_numpy.step(action), by_plain.step([15, 30, 90])  # type: ignore[arg-type]
    np.testing.assert_array_equal(numpy_step[0], plain_step[0])
    assert numpy_step[1:4] == plain_step[1:4]
    assert by_numpy.frame_skip == 5 and type(by_numpy.frame_skip) is int


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (
            lambda: finwing.run("tuna", {"omega_hz": 1j}),
            TypeError,
            "gait: key 'omega_hz' has a value of type complex; expected a number, a bool, "
            "a string or a list of them",
        ),
        (
            lambda: finwing.run("tuna", duration="3 s"),  # type: ignore[arg-type]
            ValueError,
            "run: key 'duration': expected a number in (0, 86400] s, got '3 s'",
        ),
        (
            lambda: finwing.run("tuna", duration=True),
            ValueError,
            "run: key 'duration': expected a number in (0, 86400] s, got 'true'",
        ),
        (
            lambda: finwing.run("tuna", {"omega_hz": np.float64("nan")}),
            ValueError,
            "gait: key 'omega_hz': expected a number in (0, 1000] Hz, got 'nan'",
        ),
        (
            lambda: finwing.fish(beta=np.ones((2, 2))),
            TypeError,
            "fish: key 'beta' is a 2-d array; expected a number or a 1-d list",
        ),
        (
            lambda: finwing.tunnel(threads=np.float64(2.5)),  # type: ignore[arg-type]
            ValueError,
            "tunnel: key 'threads': expected a whole number in [0, 4096], got '2.5'",
        ),
        (
            lambda: finwing.compare(diagnose=1),  # type: ignore[arg-type]
            TypeError,
            "finwing.compare: key 'diagnose' has a value of type int; expected True or False",
        ),
        (
            lambda: finwing.ornithopter(span=np.float32("inf")),
            ValueError,
            "ornithopter: key 'span': expected a number in (0, inf) m, got 'inf'",
        ),
    ],
)
def test_what_is_not_a_number_is_refused_naming_the_key_and_type(
    call: Callable[[], object], error: type[Exception], message: str
) -> None:
    with pytest.raises(error) as raised:
        call()
    assert str(raised.value) == message
