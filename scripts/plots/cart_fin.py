"""Fig. 3.12: the fin on a cart, actual (solid) and averaged (dashed, a marker
per period) position and speed of the cart.

Usage: cart_fin.py ACTUAL_CSV AVERAGED_CSV OUT_PNG (columns t, x, xdot)
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return list(zip(*[[float(x) for x in r] for r in rows[1:]]))


def main(actual_csv, averaged_csv, out_png):
    t, x, v = read(actual_csv)
    ta, xa, va = read(averaged_csv)
    fig, (ax, bx) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    ax.plot(t, x, linewidth=0.8, label="actual (MuJoCo)")
    ax.plot(ta, xa, "--o", markersize=3, linewidth=1.4, label="averaged")
    ax.set_ylabel("x")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    bx.plot(t, v, linewidth=0.8, label="actual (MuJoCo)")
    bx.plot(ta, va, "--o", markersize=3, linewidth=1.4, label="averaged")
    bx.set_ylabel("dx/dt")
    bx.set_xlabel("t")
    bx.grid(alpha=0.3)
    fig.suptitle("Fig. 3.12: fin on a cart, actual and averaged dynamics")
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
