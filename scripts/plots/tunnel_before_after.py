#!/usr/bin/python3
"""Two `finwing tunnel` runs of the same grid overlaid: C_L and C_D against
alpha per Reynolds number, one colour per flapping frequency, the first run
dashed ("before"), the second solid ("after").

usage: tunnel_before_after.py BEFORE_DIR AFTER_DIR OUT.png [BEFORE AFTER]
"""

import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

Key = tuple[float, float, float]  # alpha_deg, re, freq_hz


def read(run: str) -> dict[Key, tuple[float, float]]:
    """(C_L, C_D) of the run's ok points by (alpha, Re, f)."""
    path = os.path.join(run, "tunnel.csv")
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    if not rows:
        sys.exit(f"tunnel_before_after.py: {path}: no ok points")
    return {
        (float(r["alpha_deg"]), float(r["re"]), float(r["freq_hz"])): (
            float(r["CL"]),
            float(r["CD"]),
        )
        for r in rows
    }


def main() -> None:
    if len(sys.argv) not in (4, 6):
        sys.exit(__doc__)
    before, after = read(sys.argv[1]), read(sys.argv[2])
    names = sys.argv[4:6] if len(sys.argv) == 6 else ["before", "after"]
    if before.keys() != after.keys():
        sys.exit("tunnel_before_after.py: the runs have different grids")
    res = sorted({k[1] for k in before})
    freqs = sorted({k[2] for k in before})
    alphas = sorted({k[0] for k in before})
    cmap = plt.get_cmap("plasma")
    fig, axes = plt.subplots(
        2, len(res), figsize=(4.2 * len(res), 6.4), squeeze=False, constrained_layout=True
    )
    for column, re in enumerate(res):
        for row, label in enumerate(("C_L", "C_D")):
            ax = axes[row][column]
            for i, f in enumerate(freqs):
                colour = cmap(i / max(1, len(freqs) - 1) * 0.85)
                for run, style, name in ((before, "--", names[0]), (after, "-", names[1])):
                    ax.plot(
                        alphas,
                        [run[(a, re, f)][row] for a in alphas],
                        style,
                        color=colour,
                        lw=1.1,
                        marker="o",
                        ms=2,
                        label=f"{f:g} Hz, {name}",
                    )
            ax.axhline(0, color="0.6", lw=0.5)
            ax.grid(alpha=0.3)
            ax.set_xlabel("alpha [deg]")
            ax.set_ylabel(label)
            ax.set_title(f"Re = {re:g}", fontsize=9)
    axes[1][0].legend(fontsize=6, ncol=2)
    fig.savefig(sys.argv[3], dpi=90)


if __name__ == "__main__":
    main()
