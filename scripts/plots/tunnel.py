"""Figs. 5.6-5.11 from a `finwing tunnel` run: tunnel.csv and fits.json.

Usage: tunnel.py RUN_DIR   (writes the PNG files into RUN_DIR)
"""

import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    for r in rows:
        for key in ("alpha_deg", "re", "freq_hz", "k", "CL", "CD"):
            r[key] = float(r[key])
    return rows


def values(rows, key):
    return sorted({r[key] for r in rows})


def colours(n, name="viridis"):
    cmap = plt.get_cmap(name)
    return [cmap(i / max(1, n - 1)) for i in range(n)]


def versus_k(rows, fits, quantity, slope, intercept, title, out):
    """Figs. 5.6 / 5.7: coefficient against k per Re, fitted lines per alpha."""
    res = values(rows, "re")
    alphas = values(rows, "alpha_deg")
    fig, axes = plt.subplots(1, len(res), figsize=(5 * len(res), 4.2), squeeze=False)
    cols = colours(len(alphas))
    for ax, re in zip(axes[0], res):
        for colour, alpha in zip(cols, alphas):
            pts = sorted(
                (r["k"], r[quantity]) for r in rows if r["re"] == re and r["alpha_deg"] == alpha
            )
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", color=colour, ms=4)
            fit = next((f for f in fits if f["re"] == re and f["alpha_deg"] == alpha), None)
            if fit and fit[slope[0]][slope[1]] is not None:
                k = [fit["k_min"], fit["k_max"]]
                line = fit[slope[0]]
                ax.plot(
                    k,
                    [line[slope[1]] * x + line[intercept] for x in k],
                    "-",
                    color=colour,
                    label=f"{alpha:g}",
                )
        ax.set_title(f"Re = {re:g}")
        ax.set_xlabel("reduced frequency k = pi f c / U")
        ax.set_ylabel(title)
        ax.axhline(0, color="0.6", lw=0.5)
        ax.grid(alpha=0.3)
    axes[0][-1].legend(title="alpha [deg]", fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def coefficients(fits, out):
    """Fig. 5.8: C_L,k, C_L,k0, C_D,k, C_D,k0 against alpha, 3-sigma bars."""
    res = sorted({f["re"] for f in fits})
    panels = [
        ("lift", "CL_k", "(a) C_L,k"),
        ("lift", "CL_k0", "(b) C_L,k0"),
        ("drag", "CD_k", "(c) C_D,k"),
        ("drag", "CD_k0", "(d) C_D,k0"),
    ]
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    for ax, (part, key, title) in zip(axes.flat, panels):
        for colour, re in zip(colours(len(res), "plasma"), res):
            sel = sorted(
                (f for f in fits if f["re"] == re and f[part][key] is not None),
                key=lambda f: f["alpha_deg"],
            )
            err = [f[part][key + "_3sigma"] or 0.0 for f in sel]
            ax.errorbar(
                [f["alpha_deg"] for f in sel],
                [f[part][key] for f in sel],
                yerr=err,
                color=colour,
                marker="o",
                ms=3,
                capsize=2,
                label=f"Re = {re:g}",
            )
        ax.set_title(title)
        ax.set_xlabel("alpha [deg]")
        ax.axhline(0, color="0.6", lw=0.5)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def versus_alpha(rows, quantity, label, out, reference=None, note=None):
    """Figs. 5.9-5.11: top row by Re (lines per f), bottom row by f."""
    res = values(rows, "re")
    freqs = values(rows, "freq_hz")
    n = max(len(res), len(freqs))
    fig, axes = plt.subplots(2, n, figsize=(4.2 * n, 7.5), squeeze=False)
    groups = [
        (res, "re", freqs, "freq_hz", "Re = {:g}", "f = {:g} Hz"),
        (freqs, "freq_hz", res, "re", "f = {:g} Hz", "Re = {:g}"),
    ]
    for row_axes, (outer, okey, inner, ikey, otitle, ilabel) in zip(axes, groups):
        for ax in row_axes[len(outer) :]:
            ax.axis("off")
        for ax, o in zip(row_axes, outer):
            for colour, i in zip(colours(len(inner), "plasma"), inner):
                pts = sorted(
                    (r["alpha_deg"], quantity(r)) for r in rows if r[okey] == o and r[ikey] == i
                )
                ax.plot(
                    [p[0] for p in pts],
                    [p[1] for p in pts],
                    "o-",
                    color=colour,
                    ms=3,
                    label=ilabel.format(i),
                )
            if reference:
                a = [x * 0.5 for x in range(0, 181)]
                ax.plot(a, [reference(x) for x in a], "k--", lw=0.8, label="pi sin 2 alpha")
            ax.set_title(otitle.format(o))
            ax.set_xlabel("alpha [deg]")
            ax.set_ylabel(label)
            ax.axhline(0, color="0.6", lw=0.5)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
    if note:
        fig.text(0.99, 0.005, note, ha="right", va="bottom", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


# Sec. 5.2: the drag-to-lift ratio spikes where the lift is small; points
# with |C_L| below this are left out of Fig. 5.11.
SMALL_LIFT = 0.05


def main(run):
    rows = read_rows(os.path.join(run, "tunnel.csv"))
    with open(os.path.join(run, "fits.json")) as f:
        fits = json.load(f)["fits"]
    if not rows:
        sys.exit("tunnel.py: no ok points in " + run)
    versus_k(
        rows, fits, "CL", ("lift", "CL_k"), "CL_k0", "C_L", os.path.join(run, "fig5_6_cl_vs_k.png")
    )
    versus_k(
        rows, fits, "CD", ("drag", "CD_k"), "CD_k0", "C_D", os.path.join(run, "fig5_7_cd_vs_k.png")
    )
    coefficients(fits, os.path.join(run, "fig5_8_coefficients.png"))
    versus_alpha(
        rows,
        lambda r: r["CL"],
        "C_L",
        os.path.join(run, "fig5_9_cl_vs_alpha.png"),
        reference=lambda a: math.pi * math.sin(math.radians(2 * a)),
    )
    versus_alpha(rows, lambda r: r["CD"], "C_D", os.path.join(run, "fig5_10_cd_vs_alpha.png"))
    versus_alpha(
        rows,
        lambda r: r["CD"] / abs(r["CL"]) if abs(r["CL"]) > SMALL_LIFT else math.nan,
        "C_D / |C_L|",
        os.path.join(run, "fig5_11_drag_to_lift.png"),
        note=f"points with |C_L| < {SMALL_LIFT} left out (the spike at small lift, Sec. 5.2)",
    )


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
