"""The Python package finwing (pip install ., python/finwing) against the
finwing program: the same library calls must give the same numbers, and bad
input must raise ValueError or RuntimeError with finwing's message.
FINWING names the finwing program (ctest sets it).
"""

from __future__ import annotations

import csv
import json
import math
import os
import pathlib
import subprocess
import sys
from collections.abc import Callable

import gymnasium
import mujoco
import numpy as np
import pytest
import tomllib

import finwing

ROOT = pathlib.Path(__file__).resolve().parents[2]
FINWING = os.environ.get("FINWING", str(ROOT / "build" / "bin" / "finwing"))
BAD = ROOT / "tests" / "bad_inputs"


def cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([FINWING, *args], capture_output=True, text=True, check=True)


def read_csv(path: pathlib.Path) -> tuple[list[str], np.ndarray]:
    """The header and the numbers of a CSV file (NaN for text cells)."""
    with open(path, newline="") as file:
        rows = list(csv.reader(file))

    def number(text: str) -> float:
        try:
            return float(text)
        except ValueError:
            return math.nan

    return rows[0], np.array([[number(v) for v in r] for r in rows[1:]])


def test_import_loads_the_packages_plugin_library_into_mujoco() -> None:
    library = pathlib.Path(finwing.plugin_library())
    assert library.parent == pathlib.Path(finwing.__file__).parent
    model = mujoco.MjModel.from_xml_path(finwing.model_path("tuna"))
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=100)
    # The servo's torques are the forces of MuJoCo's own actuators.
    assert np.all(np.isfinite(data.qpos)) and abs(data.actuator_force).max() > 0


def test_another_mujoco_version_is_a_clear_import_error() -> None:
    code = "import mujoco\nmujoco.__version__ = '9.9.9'\nimport finwing\n"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode != 0
    assert "ImportError" in out.stderr
    assert "MuJoCo 4.1.0" in out.stderr and "9.9.9" in out.stderr


def test_a_second_copy_of_the_plugin_library_is_refused() -> None:
    other = cli("--plugin-library").stdout.strip()
    code = f"import mujoco\nmujoco.mj_loadPluginLibrary({other!r})\nimport finwing\n"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 1 and "already registered" in out.stderr


def test_model_names_are_written_escaped() -> None:
    # MJCF takes any text as the model's name; MuJoCo reads back what was given.
    name = 'a"b<c&d'
    for xml in (finwing.fish(name=name), finwing.ornithopter(name=name)):
        assert '<mujoco model="a&quot;b&lt;c&amp;d">' in xml
        model = mujoco.MjModel.from_xml_string(xml)
        assert model.names.split(b"\0")[0].decode() == name


def test_fish_is_the_generators_model() -> None:
    xml = finwing.fish("carangiform", l0=1.2, mass_fin=[0.5, 0.6], gait={"omega_hz": 8})
    text = cli(
        "model",
        "fish",
        "--preset",
        "carangiform",
        "--set",
        "l0=1.2",
        "mass_fin=0.5,0.6",
        "--gait",
        "omega_hz=8",
        "--no-meshes",
    ).stdout
    # The comments at the top differ (they name the command).
    assert xml[xml.index("<mujoco") :] == text[text.index("<mujoco") :]
    model = mujoco.MjModel.from_xml_string(xml)
    assert model.nu == 4  # two peduncle and two fin hinges, servoed


def test_ornithopter_takes_the_cli_options() -> None:
    xml = finwing.ornithopter(span=0.3, elements=4, law="allen", freq_hz=10)
    model = mujoco.MjModel.from_xml_string(xml)
    assert sum(1 for i in range(model.nbody) if model.body(i).name.startswith("wl")) == 4
    assert "span" in finwing.ornithopter_options()


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: finwing.fish(l0=-1.0), "key 'l0'"),
        (
            lambda: finwing.fish(beta_f=float("nan")),
            "fish: key 'beta_f': expected numbers in (0, 1), got 'nan'",
        ),
        (lambda: finwing.fish(no_such_key=1), "unknown key"),
        (lambda: finwing.fish("no_such_preset"), "no_such_preset"),
        (lambda: finwing.ornithopter(span=-0.3), "span"),
        (
            lambda: finwing.ornithopter(span=math.inf),
            "key 'span': expected a number in (0, inf) m, got 'inf'",
        ),
        (lambda: finwing.ornithopter(wings=3), "ornithopter: key 'wings': unknown key"),
        (
            lambda: finwing.ornithopter(elements="four"),
            "ornithopter: key 'elements': expected a whole number in [1, 100], got 'four'",
        ),
        (
            lambda: finwing.fish(timestep=0),
            "fish: key 'timestep': expected a number in (0, 1] s, got 0",
        ),
        (lambda: finwing.fish(integrator="bogus"), "expected one of {RK4, Euler}, got 'bogus'"),
        (
            lambda: finwing.tunnel(alpha_deg="10", re="6600", freq_hz="7", periods=0),
            "tunnel: key 'periods': expected a whole number in [1, 1000], got 0",
        ),
        (
            lambda: finwing.tunnel(re="1e-30"),
            "tunnel: key 're': a Reynolds number must be in [100, 1e+07]",
        ),
        (lambda: finwing.tunnel(threads=-1), "tunnel: key 'threads'"),
        (
            lambda: finwing.sweep(ROOT / "experiments" / "quick.toml", threads=-1),
            "sweep: key 'threads'",
        ),
        (
            lambda: finwing.sweep(ROOT / "experiments" / "quick.toml", out=""),
            "sweep: key 'out': required",
        ),
        (lambda: finwing.run("tuna", duration=1e300), "run: key 'duration'"),
        (lambda: finwing.run("tuna", sample_interval=-1), "run: key 'sample_interval'"),
        (lambda: finwing.run("tuna", {"omega_hz": -3}), "key 'omega_hz'"),
        (
            lambda: finwing.run("tuna", {"amp_deg": math.nan}),
            "gait: key 'amp_deg': expected numbers in [0, 180] deg, got 'nan'",
        ),
        (lambda: finwing.run("tuna", {"wiggle": 1}), "wiggle"),
        (lambda: finwing.run("no_such_model"), "no bundled model 'no_such_model'"),
        (
            lambda: finwing.run("no_such_model.xml"),
            "no_such_model.xml: cannot read the file: no such file",
        ),
        (
            lambda: finwing.run("/nonexistent/foo.xml"),
            "/nonexistent/foo.xml: cannot read the file: no such file",
        ),
        (
            lambda: finwing.model_path("/nonexistent/foo.xml"),
            "is a path, not the name of a bundled model",
        ),
        (lambda: finwing.run(BAD / "model" / "foil_chord_negative.xml"), "(0, inf) m"),
        (lambda: finwing.run("<mujoco><worldbody/></mujoco>", duration=-1), "duration"),
        (lambda: finwing.compare("no_such_fish"), "no_such_fish"),
        (lambda: finwing.sweep(ROOT / "no_such_experiment.toml"), "no_such_experiment"),
        (lambda: finwing.tunnel(alpha_deg="10", re="-5", freq_hz="0"), "re"),
    ],
)
def test_bad_input_raises_value_error_with_finwings_message(
    call: Callable[[], object], message: str
) -> None:
    with pytest.raises(ValueError) as error:
        call()
    assert message in str(error.value)


def test_a_diverging_simulation_raises_runtime_error() -> None:
    # A gait the servo cannot follow at a fixed 1 ms step (500 Hz, 170 deg).
    with pytest.raises(RuntimeError) as error:
        finwing.run(
            "tuna", {"omega_hz": 500, "amp_deg": 170}, duration=0.05, average_from=0, timestep=1e-3
        )
    assert "t = " in str(error.value) or "time" in str(error.value)


def test_run_agrees_with_the_cli(tmp_path: pathlib.Path) -> None:
    gait = {"omega_hz": 12, "amp_deg": 25, "phase_deg": 80}
    run = finwing.run("tuna", gait, duration=6, average_from=2)
    cli(
        "run",
        str(ROOT / "models" / "tuna.xml"),
        "--duration",
        "6",
        "--average-from",
        "2",
        "--gait",
        "omega_hz=12",
        "amp_deg=25",
        "phase_deg=80",
        "--quiet",
        "--out",
        str(tmp_path),
    )
    summary = json.loads((tmp_path / "summary.json").read_text())
    for key in ("mean_speed", "turn_rate", "cost_energy", "stroke_length", "mean_power"):
        assert run.summary[key] == summary[key], key  # the same code, bit for bit
    columns, table = read_csv(tmp_path / "timeseries.csv")
    assert list(run.columns) == columns
    np.testing.assert_allclose(run.table, table, rtol=1e-9, atol=1e-12)
    assert run["t"][0] == 0 and run.series["x"][-1] == run.table[-1, 1]
    # The foil sensors' columns read the same foil state as the foil columns.
    np.testing.assert_array_equal(run["fin1_forces_lift_x"], run["fin1_lift_x"])
    np.testing.assert_array_equal(run["body_forces_drag_y"], run["body_drag_y"])
    assert "omega_hz=12" in run.gait


def test_run_takes_mjcf_text_and_bundled_names() -> None:
    xml = finwing.fish("text")
    by_text = finwing.run(xml, duration=3, average_from=1)
    by_name = finwing.run("tuna", duration=3, average_from=1)
    # tuna.xml is the text-set fish with meshes, which change only the look.
    assert by_text.summary["mean_speed"] == pytest.approx(by_name.summary["mean_speed"], rel=1e-12)


def test_compare_agrees_with_the_cli(tmp_path: pathlib.Path) -> None:
    result = finwing.compare("text", duration=3, average_from=1)
    cli("compare", "text", "--duration", "3", "--average-from", "1", "--out", str(tmp_path))
    on_file = json.loads((tmp_path / "compare.json").read_text())
    for key in ("mean_speed_plugin", "mean_speed_analytic", "max_position_err_bl", "agree"):
        assert result[key] == on_file[key], key
    t = result["trajectories"]
    assert t.dtype.names == finwing.COMPARE_COLUMNS
    assert np.all(np.isnan(t["reference_x"]))
    assert np.max(np.abs(t["plugin_x"] - t["analytic_x"])) < 0.01  # l0 = 1 m


EXPERIMENT = """name = "python_test"
[model]
preset = "appendix"
[gait]
phase_deg = 90
[[axis]]
key = "omega_hz"
values = "4,8"
[[axis]]
key = "amp_deg"
values = "10,30"
[run]
mode = "fixed"
duration = 3
average_from = 1
"""


def test_sweep_agrees_with_the_cli_and_resumes(tmp_path: pathlib.Path) -> None:
    experiment = tmp_path / "e.toml"
    experiment.write_text(EXPERIMENT)
    grid = finwing.sweep(experiment, out=tmp_path / "py", threads=2)
    cli("sweep", str(experiment), "--out", str(tmp_path / "cli"), "--threads", "2")
    columns, table = read_csv(tmp_path / "cli" / "grid.csv")
    assert list(grid.dtype.names) == columns
    np.testing.assert_array_equal(grid["mean_speed"], table[:, columns.index("mean_speed")])
    assert list(grid["status"]) == ["ok"] * 4 and grid["index"].dtype == np.int64
    # A second call on the same folder reads the journal back.
    again = finwing.sweep(experiment, out=tmp_path / "py")
    np.testing.assert_array_equal(again["mean_speed"], grid["mean_speed"])
    frame = finwing.sweep(experiment, as_frame=True)
    assert list(frame["omega_hz"]) == [4.0, 4.0, 8.0, 8.0]


def test_tunnel_agrees_with_the_cli(tmp_path: pathlib.Path) -> None:
    result = finwing.tunnel(alpha_deg="5,15", re="13000", freq_hz="0,12", threads=2)
    cli(
        "tunnel",
        str(ROOT / "models" / "ornithopter.xml"),
        "--alpha-deg",
        "5,15",
        "--re",
        "13000",
        "--freq-hz",
        "0,12",
        "--threads",
        "2",
        "--out",
        str(tmp_path),
        "--no-plots",
    )
    columns, table = read_csv(tmp_path / "tunnel.csv")
    assert result.points.shape == (4,)
    np.testing.assert_array_equal(result.points["CL"], table[:, columns.index("CL")])
    # More lift at the larger angle of attack, without flapping.
    still = result.points[result.points["freq_hz"] == 0]
    assert still["CL"][1] > still["CL"][0] > 0
    assert result.report["ok"] == 4 and "fits" in result.fits


def test_set_gait_on_a_live_model() -> None:
    model = mujoco.MjModel.from_xml_path(finwing.model_path("tuna"))
    data = mujoco.MjData(model)
    assert "omega_hz=15" in finwing.gait(model, data)
    finwing.set_gait(model, data, {"omega_hz": 5, "amp_deg": 20})
    assert "omega_hz=5" in finwing.gait(model, data)
    finwing.start_on_path(model, data)
    mujoco.mj_forward(model, data)
    # phi_p = -A cos(W t) at t = 0 (3.63).
    assert data.qpos[model.joint("ped1").qposadr[0]] == pytest.approx(-math.radians(20))
    with pytest.raises(ValueError, match="omega_hz"):
        finwing.set_gait(model, data, {"omega_hz": 0})
    plain = mujoco.MjModel.from_xml_string("<mujoco><worldbody/></mujoco>")
    with pytest.raises(ValueError, match="0 finwing.gait_servo"):
        finwing.gait(plain, mujoco.MjData(plain))
    with pytest.raises(TypeError):
        finwing.gait("model", "data")


def test_attach_agrees_with_the_cli(tmp_path: pathlib.Path) -> None:
    swimmer = pathlib.Path(gymnasium.__file__).parent / "envs/mujoco/assets/swimmer.xml"
    spec_file = ROOT / "experiments" / "attach_gymnasium_swimmer.toml"
    xml = finwing.attach(swimmer, tomllib.loads(spec_file.read_text()), out=tmp_path / "a.xml")
    cli("attach", str(swimmer), "--spec", str(spec_file), "--out", str(tmp_path / "b.xml"))
    assert xml == (tmp_path / "a.xml").read_text() == (tmp_path / "b.xml").read_text()
    model = mujoco.MjModel.from_xml_string(xml)
    assert model.opt.density == 0 and model.opt.viscosity == 0  # MuJoCo's fluid off
    with pytest.raises(ValueError, match="tail"):
        finwing.attach(swimmer, {"foils": {"bodies": ["tail"]}})
    with pytest.raises(ValueError, match="foils.cl"):
        finwing.attach(swimmer, {"foils": {"bodies": "all", "cl": math.nan}})
    for huge in (1e30, 10**30):  # an int past int64 too: the range, not a bad cast
        with pytest.raises(ValueError, match=r"key 'foils.cl': expected a number in \[0, 100\]"):
            finwing.attach(swimmer, {"foils": {"bodies": "all", "cl": huge}})
    with pytest.raises(ValueError, match="no such file"):
        finwing.attach(tmp_path / "missing.xml", {})


def test_attach_writes_out_whole_or_not_at_all(tmp_path: pathlib.Path) -> None:
    # A file-size limit of 1 KiB fails the write as a full disk does; the
    # good file that was there stays, and no temporary is left beside it.
    swimmer = pathlib.Path(gymnasium.__file__).parent / "envs/mujoco/assets/swimmer.xml"
    out = tmp_path / "model.xml"
    out.write_text("<mujoco/>\n")
    spec = {"forward": [1, 0, 0], "foils": {"bodies": "all", "cl": 1.0, "cd": 2.0}}
    script = f"""
import resource, signal, finwing
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
resource.setrlimit(resource.RLIMIT_FSIZE, (1024, resource.RLIM_INFINITY))
try:
    finwing.attach({str(swimmer)!r}, {spec!r}, out={str(out)!r})
except RuntimeError as error:
    print(error)
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.stdout == f"out {out}: write failed (disk full?)\n", done.stderr
    assert out.read_text() == "<mujoco/>\n"
    assert [p.name for p in tmp_path.iterdir()] == ["model.xml"]
    xml = finwing.attach(swimmer, spec, out=out)
    assert len(xml) > 1024 and out.read_text() == xml
