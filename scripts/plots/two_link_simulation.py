"""Fig. 2.6: actual (MuJoCo) and averaged dynamics with vibrational inputs.

Usage: two_link_simulation.py SIMULATION_CSV AVERAGED_CSV LABEL OUT_PNG
Both CSVs have t, the coordinates and desired_<coordinate> columns.
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    return header, list(zip(*data))


def main(sim_csv, avg_csv, label, out_png):
    header, sim = read(sim_csv)
    _, avg = read(avg_csv)
    names = [h for h in header[1:] if not h.startswith("desired_")]
    fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(8, 2.4 * len(names)))
    for k, name in enumerate(names):
        ax = axes[k]
        ax.plot(sim[0], sim[k + 1], linewidth=0.6, label="actual (MuJoCo)")
        ax.plot(avg[0], avg[k + 1], "--", linewidth=1.6, label="averaged (1.11)")
        desired = sim[header.index("desired_" + name)]
        ax.plot(sim[0], desired, ":", color="k", label="desired")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="best")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Fig. 2.6: two-link cart with vibrational inputs, %s" % label)
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
