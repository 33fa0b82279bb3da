"""Fig. 2.5: optimal input waveforms v_1, v_2 of the two-link cart.

Usage: two_link_waveforms.py OPTIMAL_WAVEFORMS_CSV OUT_PNG
The CSV has t and COST_FAMILY_v<i> columns (finwing averaging --out).
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, out_png):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    t = [r[0] for r in data]
    columns = {}
    for k, name in enumerate(header[1:], start=1):
        label, _, which = name.rpartition("_v")
        columns.setdefault(label, {})[int(which)] = [r[k] for r in data]
    costs = sorted({label.split("_")[0] for label in columns})
    inputs = sorted({i for c in columns.values() for i in c})
    fig, axes = plt.subplots(
        len(costs), len(inputs), squeeze=False, figsize=(5.5 * len(inputs), 3.6 * len(costs))
    )
    styles = ["-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1))]
    for r, cost in enumerate(costs):
        labels = [lb for lb in columns if lb.split("_")[0] == cost]
        for c, i in enumerate(inputs):
            ax = axes[r][c]
            for k, lb in enumerate(labels):
                ax.plot(
                    t,
                    columns[lb][i],
                    linestyle=styles[k % len(styles)],
                    linewidth=1.5,
                    label=lb.split("_", 1)[1],
                )
            ax.set_title("least %s: v_%d" % (cost, i))
            ax.set_xlabel("t")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    fig.suptitle("Fig. 2.5: optimal input waveforms, two-link mechanism on a cart")
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
