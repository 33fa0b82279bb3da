#!/usr/bin/python3
"""Plots `finwing compare` trajectories: nose path and heading of the plugin
model, the analytic model and (if present) the MuJoCo ellipsoid reference.

usage: compare.py TRAJECTORIES.csv OUT.png [TITLE]
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"compare.py: {path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    data = read(sys.argv[1])
    title = sys.argv[3] if len(sys.argv) > 3 else "finwing compare"
    models = [("plugin", "C0", "-"), ("analytic", "C3", "--")]
    if "x_reference" in data:
        models.append(("reference", "C2", ":"))
    fig, (ax_path, ax_head, ax_err) = plt.subplots(3, 1, figsize=(8, 10), constrained_layout=True)
    for name, color, style in models:
        ax_path.plot(data["x_" + name], data["y_" + name], style, color=color, label=name)
        ax_head.plot(data["t"], data["theta_" + name], style, color=color, label=name)
    ax_path.set_xlabel("x [m]")
    ax_path.set_ylabel("y [m]")
    ax_path.set_title(f"{title}: nose path")
    ax_path.legend()
    ax_path.axis("equal")
    ax_head.set_xlabel("t [s]")
    ax_head.set_ylabel("heading theta_b [rad]")
    ax_head.legend()
    dist = [
        ((xp - xa) ** 2 + (yp - ya) ** 2) ** 0.5
        for xp, yp, xa, ya in zip(
            data["x_plugin"], data["y_plugin"], data["x_analytic"], data["y_analytic"]
        )
    ]
    ax_err.semilogy(data["t"], [max(d, 1e-16) for d in dist], color="C1")
    ax_err.set_xlabel("t [s]")
    ax_err.set_ylabel("|nose plugin - nose analytic| [m]")
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
