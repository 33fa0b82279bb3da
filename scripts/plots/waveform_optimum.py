"""Fig. 2.1-2.3: optimal input waveforms (left) and normalized costs (right).

Usage: waveform_optimum.py COSTS_JSON WAVEFORMS_CSV COST FIGURE OUT_PNG
COSTS_JSON: the results of `finwing waveform optimize` for one cost;
WAVEFORMS_CSV: t and FAMILY_v<i> columns over one period.
"""

import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(costs_json, waveforms_csv, cost, figure, out_png):
    with open(costs_json) as f:
        results = json.load(f)
    with open(waveforms_csv) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    t = [r[0] for r in data]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [2, 1]})
    styles = ["-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1))]
    for k, name in enumerate(header[1:]):
        ax.plot(
            t,
            [r[k + 1] for r in data],
            linestyle=styles[k % len(styles)],
            linewidth=1.6,
            label=name,
        )
    ax.set_xlabel("t")
    ax.set_ylabel("v(t)")
    ax.set_title("Input waveforms of least %s" % cost)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    names = [r["family"] for r in results]
    values = [r["normalized_cost"] for r in results]
    bars = bx.bar(range(len(names)), values, color="#4a78b5")
    for b, v in zip(bars, values):
        bx.text(b.get_x() + b.get_width() / 2, v, "%.3f" % v, ha="center", va="bottom", fontsize=8)
    bx.set_xticks(range(len(names)))
    bx.set_xticklabels(names, rotation=30)
    bx.set_ylim(0, 1.12)
    bx.set_ylabel("normalized cost")
    bx.set_title("%s (greatest = 1)" % cost)
    fig.suptitle("Fig. %s: input %s minimizing waveforms" % (figure, cost))
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    main(*sys.argv[1:])
