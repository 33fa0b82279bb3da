#!/usr/bin/env python3
"""Gymnasium's and dm_control's swimmers with finwing's foils against the
same gait servo under the model's own MuJoCo fluid model (docs/attach.md).

  .venv/bin/python scripts/attach_swimmers.py [--finwing build/bin/finwing]

Writes each model with `finwing attach`, steps it with plain mujoco.mj_step
and prints the mean forward speed over the last periods.
"""

import argparse
import pathlib
import subprocess
import sys
import tempfile

import mujoco
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
CASES = {
    "gymnasium": ("attach_gymnasium_swimmer.toml", "torso", np.array([1, 0, 0])),
    "dm_control": ("attach_dm_control_swimmer.toml", "head", np.array([0, -1, 0])),
}


def source_model(name, folder):
    """The input MJCF of a case, written into `folder` when generated."""
    if name == "gymnasium":
        import gymnasium

        return pathlib.Path(gymnasium.__file__).parent / "envs/mujoco/assets/swimmer.xml"
    from dm_control.suite import swimmer

    xml, assets = swimmer.get_model_and_assets(6)
    for path, data in assets.items():
        target = folder / path
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    out = folder / "dm_control_swimmer.xml"
    out.write_bytes(xml if isinstance(xml, bytes) else xml.encode())
    return out


def builtin_spec(spec_path, folder):
    """The same gait, no foils, the model's own fluid model kept."""
    text = spec_path.read_text().replace('bodies = "all"', "bodies = []")
    text = text.replace('preset = "water"', 'preset = "water"\nmujoco_fluid = "keep"')
    out = folder / ("builtin_" + spec_path.name)
    out.write_text(text)
    return out


def attach(finwing, model, spec, out):
    subprocess.run(
        [finwing, "attach", str(model), "--spec", str(spec), "--out", str(out)],
        check=True,
        capture_output=True,
        text=True,
    )
    return out


def forward_speed(path, root, forward, periods=10, skip=3, omega_hz=1.0):
    """Mean speed of the root body along `forward` over periods skip..periods."""
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    b = m.body(root).id
    steps = int(round(1 / (omega_hz * m.opt.timestep)))
    positions = []
    for period in range(periods + 1):
        mujoco.mj_forward(m, d)
        positions.append(d.xpos[b].copy())
        for _ in range(steps):
            mujoco.mj_step(m, d)
    positions = np.array(positions)
    if not np.all(np.isfinite(positions)):
        return float("nan"), positions
    shift = (positions[periods] - positions[skip]) @ forward
    return shift / ((periods - skip) / omega_hz), positions


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--finwing", default=str(ROOT / "build/bin/finwing"))
    args = parser.parse_args()
    library = subprocess.run(
        [args.finwing, "--plugin-library"], check=True, capture_output=True, text=True
    ).stdout.strip()
    mujoco.mj_loadPluginLibrary(library)
    print("| model | gait | finwing foils (m/s) | MuJoCo's fluid model (m/s) |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp)
        for name, (spec_name, root, forward) in CASES.items():
            spec = ROOT / "experiments" / spec_name
            model = source_model(name, folder)
            ours = attach(args.finwing, model, spec, folder / f"{name}_finwing.xml")
            theirs = attach(
                args.finwing, model, builtin_spec(spec, folder), folder / f"{name}_builtin.xml"
            )
            v_ours, _ = forward_speed(ours, root, forward)
            v_theirs, _ = forward_speed(theirs, root, forward)
            gait = [
                l
                for l in spec.read_text().splitlines()
                if l.split("=")[0].strip() in ("omega_hz", "amp_deg", "wave_deg")
            ]
            print(
                f"| {name} | {', '.join(g.replace(' ', '') for g in gait)} "
                f"| {v_ours:.4f} | {v_theirs:.4f} |"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
