#!/usr/bin/python3
"""Figures of a gait optimization (Ch. 4): `finwing plot DIR` runs this.

DIR is the --out folder of `finwing optimize` (its linear_fits.json names the
sweep), or a sweep folder alone (speed contours only). PNGs go to --out
(default DIR/plots):
  fig4_6_contours.png        speed and cost contours, optimal line per gamma
  fig4_4_optimal_gaits.png   cost, stroke amplitude, phi_f,1,0, beat rate vs speed
  fig4_7_pareto.png          Pareto fronts (J_E, J_SL) and in the gait plane
  fig4_8_cost_speed.png      cost vs speed of every gait, coloured by amplitude
  fig4_9_11_morphology.png   optimal rate, amplitude, phi_f,1,0 per beta_f
  fig4_12_13_laws.png        coefficients of (4.10) and amplitude limits
  fig4_14_strouhal.png       Strouhal numbers of the optimal gaits
  fig4_15_adaptive.png       points run by the adaptive contour search
  turn_contours.png          turn-rate and cost contours, optimal turning gaits
                             (with --turn-rates)
  turn_optimal_gaits.png     cost, amplitude, beat rate, speed vs turn rate
  morphology_optimum.png     optimal cost vs the morphology axis per speed:
                             slice optima, spline, best value (a beta_f sweep)
Runs that ended not_steady are drawn hollow (kept in the surfaces, flagged);
diverged runs are left out.
"""

import argparse
import csv
import json
import math
import os
import shutil
import sys

# Imported by plot_all, so that a bad input fails before the slow import.
plt = np = None

# The contours of a cost over its largest value (Fig. 4.3).
COST_LEVELS = [0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85, 0.95]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def num(row, key):
    v = row.get(key, "nan")
    try:
        return float(v)
    except ValueError:
        return math.nan


def slice_keys(rows, exclude):
    if not rows:
        return []
    return [k for k in rows[0].keys() if k not in exclude]


def fail(message):
    sys.exit("finwing plot: " + message)


def read_json(path):
    """The JSON of path; a missing or malformed file ends with its name."""
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        fail("%s: cannot read the file (%s)" % (path, e.strerror))
    except ValueError as e:
        fail("%s: not valid JSON (%s)" % (path, e))


class Sweep:
    def __init__(self, folder):
        self.meta = read_json(os.path.join(folder, "sweep.json"))
        self.rows = read_csv(os.path.join(folder, "grid.csv"))
        self.axes = [a["key"] for a in self.meta["axes"]]
        self.others = [a for a in self.axes if a not in ("amp_deg", "omega_hz")]

    def slices(self):
        groups = {}
        for r in self.rows:
            key = tuple(num(r, a) for a in self.others)
            groups.setdefault(key, []).append(r)
        return groups

    @staticmethod
    def arrays(rows, field):
        """Nodes of the usable runs (ok, not_steady); NaN elsewhere."""
        amps = sorted({num(r, "amp_deg") for r in rows})
        rates = sorted({num(r, "omega_hz") for r in rows})
        z = np.full((len(rates), len(amps)), np.nan)
        for r in rows:
            if not usable(r):
                continue
            z[rates.index(num(r, "omega_hz")), amps.index(num(r, "amp_deg"))] = field(r)
        return np.array(amps), np.array(rates), z


def usable(row):
    """A run kept in the surfaces: ok, or not_steady (flagged, drawn hollow)."""
    return row["status"] in ("ok", "not_steady")


def not_steady(row):
    return row.get("status") == "not_steady" or row.get("not_steady") == "1"


def mark_not_steady(ax, rows):
    """Hollow circles at the grid's not_steady runs."""
    pts = [r for r in rows if r["status"] == "not_steady"]
    if pts:
        ax.plot(
            [num(r, "amp_deg") for r in pts],
            [num(r, "omega_hz") for r in pts],
            "o",
            mfc="none",
            mec="0.35",
            ms=5,
            label="not steady (kept)",
        )


def speed_of(fits):
    """The contours' speed [BL/s] of a grid row (fits' speed_metric) and its label."""
    if fits and fits.get("speed_metric") == "progress":

        def progress(r):
            u = num(r, "mean_speed")
            return num(r, "progress_speed") * num(r, "mean_speed_bl") / u if u else math.nan

        return progress, "progress speed [BL/s]"
    return (lambda r: num(r, "mean_speed_bl")), "mean nose speed [BL/s]"


def label_of(keys, values):
    return ", ".join("%s = %g" % (k, v) for k, v in zip(keys, values))


def base_slice(groups, others):
    """The slice nearest beta_f = 0.5 (Sec. 4.2.2), else the first."""
    keys = sorted(groups)
    if "beta_f" in others:
        i = others.index("beta_f")
        return min(keys, key=lambda k: abs(k[i] - 0.5))
    return keys[0]


def gamma_colors(gammas):
    cmap = plt.get_cmap("viridis")
    return {g: cmap(i / max(1, len(gammas) - 1)) for i, g in enumerate(gammas)}


def plot_contours(sweep, fits, optimal, out):
    groups = sweep.slices()
    key = base_slice(groups, sweep.others)
    rows = groups[key]
    speed_field, speed_label = speed_of(fits)
    amps, rates, speed = Sweep.arrays(rows, speed_field)
    speeds = fits["speeds_bl"] if fits else None
    gammas = fits["gammas"] if fits else [None]
    k1 = fits["k1"] if fits else 0
    n = len(gammas)
    cols = int(math.ceil(n / 2)) if n > 1 else 1
    fig, axes = plt.subplots(
        2 if n > 1 else 1, cols, figsize=(4.2 * cols, 7.5 if n > 1 else 4), squeeze=False
    )
    for ax, gamma in zip(axes.flat, gammas):
        cs = ax.contour(amps, rates, speed, levels=speeds or 8, colors="r", linewidths=1)
        ax.clabel(cs, fmt="%g", fontsize=7)
        if gamma is not None:
            _, _, cost = Sweep.arrays(
                rows, lambda r: num(r, "cost_energy") + gamma * k1 * num(r, "stroke_length")
            )
            norm = cost / np.nanmax(cost)
            ax.contour(
                amps,
                rates,
                norm,
                levels=COST_LEVELS,
                colors="b",
                linestyles="dashed",
                linewidths=0.7,
            )
            pts = [
                o
                for o in optimal
                if float(o["gamma"]) == gamma and tuple(num(o, a) for a in sweep.others) == key
            ]
            pts.sort(key=lambda o: num(o, "speed_bl"))
            ax.plot([num(o, "amp_deg") for o in pts], [num(o, "omega_hz") for o in pts], "kx-")
            ax.set_title("$\\gamma$ = %g" % gamma)
        mark_not_steady(ax, rows)
        ax.set_xlabel("stroke amplitude [deg]")
        ax.set_ylabel("tail-beat rate [Hz]")
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(
        speed_label.replace(" [BL/s]", "").capitalize() + " (red, BL/s) and normalised "
        "cost (blue) contours, optimal gaits (black), not steady hollow"
        + ("; " + label_of(sweep.others, key) if sweep.others else "")
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_6_contours.png"), dpi=110)
    plt.close(fig)


def interior(rows):
    return [r for r in rows if r["at_boundary"] == "0"]


def plot_points(ax, pts, x, y, color, label=None, line=True):
    """Optima (along a line): filled, hollow circles where from not_steady runs,
    hollow squares at the grid's edge (left out of the fits)."""
    inner = interior(pts)
    if line:
        ax.plot(
            [num(o, x) for o in inner], [num(o, y) for o in inner], "-", color=color, label=label
        )
    steady = [o for o in inner if not not_steady(o)]
    ax.plot([num(o, x) for o in steady], [num(o, y) for o in steady], "o", color=color, ms=4)
    loose = [o for o in inner if not_steady(o)]
    ax.plot(
        [num(o, x) for o in loose], [num(o, y) for o in loose], "o", mfc="none", color=color, ms=5
    )
    edge = [o for o in pts if o["at_boundary"] == "1"]
    ax.plot(
        [num(o, x) for o in edge], [num(o, y) for o in edge], "s", mfc="none", color=color, ms=5
    )


def plot_optimal_gaits(sweep, fits, optimal, out):
    groups = sweep.slices()
    key = base_slice(groups, sweep.others)
    sel = [o for o in optimal if tuple(num(o, a) for a in sweep.others) == key]
    colors = gamma_colors(fits["gammas"])
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    panels = [
        ("cost", "cost J (4.9)"),
        ("amp_deg", "stroke amplitude [deg]"),
        ("phi0", "$\\phi_{f,1,0}$ [rad/s]"),
        ("omega_hz", "beat rate [Hz]"),
    ]
    for ax, (field, label) in zip(axes.flat, panels):
        for g in fits["gammas"]:
            pts = sorted(
                [o for o in sel if float(o["gamma"]) == g], key=lambda o: num(o, "speed_bl")
            )
            plot_points(ax, pts, "speed_bl", field, colors[g], "$\\gamma$ = %g" % g)
        ax.set_xlabel(speed_of(fits)[1])
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(
        "Optimal gaits (hollow circles: from not steady runs; hollow squares: at the "
        "grid's edge, left out)"
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_4_optimal_gaits.png"), dpi=110)
    plt.close(fig)


def plot_pareto(sweep, fits, optimal, pareto, out):
    groups = sweep.slices()
    key = base_slice(groups, sweep.others)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    cmap = plt.get_cmap("plasma")
    speeds = fits["speeds_bl"]
    for i, v in enumerate(speeds):
        c = cmap(i / max(1, len(speeds) - 1))
        pts = [
            p
            for p in pareto
            if num(p, "speed_bl") == v and tuple(num(p, k) for k in sweep.others) == key
        ]
        pts.sort(key=lambda p: num(p, "cost_energy"))
        a.plot(
            [num(p, "cost_energy") for p in pts],
            [num(p, "stroke_length") for p in pts],
            "-",
            color=c,
            label="%g BL/s" % v,
        )
        b.plot([num(p, "amp_deg") for p in pts], [num(p, "omega_hz") for p in pts], "-", color=c)
        opt = [
            o
            for o in optimal
            if num(o, "speed_bl") == v and tuple(num(o, k) for k in sweep.others) == key
        ]
        a.plot([num(o, "cost_energy") for o in opt], [num(o, "stroke_length") for o in opt], "k.")
        b.plot([num(o, "amp_deg") for o in opt], [num(o, "omega_hz") for o in opt], "k.")
    a.set_xlabel("$J_E$ [rad/s$^2$]")
    a.set_ylabel("$J_{SL}$ [m]")
    a.set_xscale("log")
    a.legend(fontsize=7)
    a.set_title("(a) Pareto fronts; dots: optima for the $\\gamma$ values")
    b.set_xlabel("stroke amplitude [deg]")
    b.set_ylabel("tail-beat rate [Hz]")
    b.set_title("(b) the same fronts in the gait plane")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_7_pareto.png"), dpi=110)
    plt.close(fig)


def plot_cost_speed(sweep, fits, out):
    groups = sweep.slices()
    rows = [r for r in groups[base_slice(groups, sweep.others)] if usable(r)]
    speed_field, speed_label = speed_of(fits)
    shown = [g for g in fits["gammas"] if g in (0, 20)] or fits["gammas"][:2]
    fig, axes = plt.subplots(1, len(shown), figsize=(5.5 * len(shown), 4.3), squeeze=False)
    for ax, g in zip(axes.flat, shown):
        cost = [num(r, "cost_energy") + g * fits["k1"] * num(r, "stroke_length") for r in rows]
        steady = [k for k, r in enumerate(rows) if r["status"] == "ok"]
        loose = [k for k, r in enumerate(rows) if r["status"] != "ok"]
        sc = ax.scatter(
            [speed_field(rows[k]) for k in steady],
            [cost[k] for k in steady],
            c=[num(rows[k], "amp_deg") for k in steady],
            s=6,
            cmap="jet",
        )
        if loose:
            ax.scatter(
                [speed_field(rows[k]) for k in loose],
                [cost[k] for k in loose],
                facecolors="none",
                edgecolors=sc.cmap(sc.norm([num(rows[k], "amp_deg") for k in loose])),
                s=14,
                label="not steady (kept)",
            )
            ax.legend(fontsize=7)
        ax.set_xlabel(speed_label)
        ax.set_ylabel("cost J")
        ax.set_title("$\\gamma$ = %g" % g)
        ax.set_xlim(0, max(fits["speeds_bl"]) * 1.2)
        ax.set_ylim(0, np.percentile(cost, 60))
        fig.colorbar(sc, ax=ax, label="stroke amplitude [deg]")
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_8_cost_speed.png"), dpi=110)
    plt.close(fig)


def plot_morphology(sweep, fits, optimal, out):
    if "beta_f" not in sweep.others:
        return False
    gammas = fits["gammas"]
    betas = sorted({num(o, "beta_f") for o in optimal})
    cmap = plt.get_cmap("coolwarm")
    fig, axes = plt.subplots(3, len(gammas), figsize=(2.6 * len(gammas), 8), squeeze=False)
    for col, g in enumerate(gammas):
        for i, beta in enumerate(betas):
            pts = sorted(
                interior(
                    [o for o in optimal if float(o["gamma"]) == g and num(o, "beta_f") == beta]
                ),
                key=lambda o: num(o, "speed_bl"),
            )
            c = cmap(i / max(1, len(betas) - 1))
            for row, field in enumerate(("omega_hz", "amp_deg", "phi0")):
                axes[row, col].plot(
                    [num(o, "speed_bl") for o in pts],
                    [num(o, field) for o in pts],
                    ".-",
                    color=c,
                    label="$\\beta_f$ = %g" % beta,
                )
        axes[0, col].set_title("$\\gamma$ = %g" % g)
        axes[2, col].set_xlabel(speed_of(fits)[1])
    for row, label in enumerate(
        ("beat rate [Hz] (4.9)", "stroke amplitude [deg] (4.10)", "$\\phi_{f,1,0}$ [rad/s] (4.11)")
    ):
        axes[row, 0].set_ylabel(label)
    axes[0, 0].legend(fontsize=6)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    fig.suptitle("Optimal gaits per morphology (Fig. 4.9-4.11)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_9_11_morphology.png"), dpi=100)
    plt.close(fig)
    return True


def plot_laws(sweep, fits, out):
    laws = fits["laws"]
    key = "beta_f" if "beta_f" in sweep.others else None
    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    gammas = fits["gammas"]
    colors = gamma_colors(gammas)
    panels = [
        (0, 0, lambda l: l["phi0_vs_speed"]["slope"], "$m_{\\phi}$"),
        (0, 1, lambda l: l["phi0_vs_speed"]["intercept"], "$b_{\\phi}$"),
        (0, 2, lambda l: l["omega_vs_speed"]["slope"], "$m_{\\Omega}$"),
        (1, 0, lambda l: l["omega_vs_speed"]["intercept"], "$b_{\\Omega}$"),
        (1, 1, lambda l: l["amp_high_speed_deg"], "$m_\\phi/m_\\Omega$ (high speed) [deg]"),
        (1, 2, lambda l: l["amp_low_speed_deg"], "$b_\\phi/b_\\Omega$ (low speed) [deg]"),
    ]
    for r, c, get, label in panels:
        ax = axes[r, c]
        if key:
            for g in gammas:
                ls = sorted([l for l in laws if l["gamma"] == g], key=lambda l: l["slice"][key])
                ax.plot(
                    [l["slice"][key] for l in ls],
                    [get(l) if get(l) is not None else np.nan for l in ls],
                    "o-",
                    color=colors[g],
                    label="$\\gamma$ = %g" % g,
                    ms=3,
                )
            ax.set_xlabel("$\\beta_f$")
        else:
            ls = sorted(laws, key=lambda l: l["gamma"])
            ax.plot(
                [l["gamma"] for l in ls],
                [get(l) if get(l) is not None else np.nan for l in ls],
                "o-",
            )
            ax.set_xlabel("$\\gamma$")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    if key:
        axes[0, 0].legend(fontsize=6)
    fig.suptitle(
        "Linear gait laws (4.10): coefficients (Fig. 4.12) and amplitude limits (Fig. 4.13)"
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_12_13_laws.png"), dpi=100)
    plt.close(fig)


def plot_strouhal(sweep, fits, optimal, out):
    groups = sweep.slices()
    key = base_slice(groups, sweep.others)
    colors = gamma_colors(fits["gammas"])
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.3))
    for g in fits["gammas"]:
        pts = sorted(
            interior(
                [
                    o
                    for o in optimal
                    if float(o["gamma"]) == g and tuple(num(o, k) for k in sweep.others) == key
                ]
            ),
            key=lambda o: num(o, "speed_bl"),
        )
        a.plot(
            [num(o, "speed_bl") for o in pts],
            [num(o, "strouhal") for o in pts],
            "o-",
            color=colors[g],
            label="$\\gamma$ = %g" % g,
            ms=3,
        )
    a.axhspan(0.2, 0.4, color="g", alpha=0.1)
    a.set_xlabel(speed_of(fits)[1])
    a.set_ylabel("St = f $J_{SL}$ / U (peak-to-peak)")
    a.secondary_yaxis("right", functions=(lambda v: v / 2, lambda v: 2 * v)).set_ylabel(
        "St = f ($J_{SL}$/2) / U (Sec. 4.2.5)"
    )
    a.set_title(
        "(a) optimal gaits" + (" (" + label_of(sweep.others, key) + ")" if sweep.others else "")
    )
    a.legend(fontsize=7)
    if "beta_f" in sweep.others:
        for g in fits["gammas"]:
            ls = sorted(
                [l for l in fits["laws"] if l["gamma"] == g], key=lambda l: l["slice"]["beta_f"]
            )
            b.plot(
                [l["slice"]["beta_f"] for l in ls],
                [
                    l["strouhal_at_top_speed"] if l["strouhal_at_top_speed"] is not None else np.nan
                    for l in ls
                ],
                "o-",
                color=colors[g],
                ms=3,
            )
        b.set_xlabel("$\\beta_f$")
    else:
        ls = sorted(fits["laws"], key=lambda l: l["gamma"])
        b.plot(
            [l["gamma"] for l in ls],
            [
                l["strouhal_at_top_speed"] if l["strouhal_at_top_speed"] is not None else np.nan
                for l in ls
            ],
            "o-",
        )
        b.set_xlabel("$\\gamma$")
    b.axhspan(0.2, 0.4, color="g", alpha=0.1)
    b.set_ylabel("St (peak-to-peak) at the highest speed")
    b.secondary_yaxis("right", functions=(lambda v: v / 2, lambda v: 2 * v)).set_ylabel(
        "St = f ($J_{SL}$/2) / U"
    )
    b.set_title("(b) St at the highest speed reached")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_14_strouhal.png"), dpi=110)
    plt.close(fig)


def plot_adaptive(sweep, fits, folder, out):
    path = os.path.join(folder, "adaptive_points.csv")
    if not os.path.exists(path):
        return False
    pts = read_csv(path)
    groups = sweep.slices()
    key = base_slice(groups, sweep.others)
    amps, rates, speed = Sweep.arrays(groups[key], speed_of(fits)[0])
    speeds = sorted({num(p, "speed_bl") for p in pts})
    fig, axes = plt.subplots(1, len(speeds), figsize=(3.6 * len(speeds), 3.8), squeeze=False)
    for ax, v in zip(axes.flat, speeds):
        sel = [
            p
            for p in pts
            if num(p, "speed_bl") == v and tuple(num(p, k) for k in sweep.others) == key
        ]
        ax.scatter(
            [num(p, "amp_deg") for p in sel],
            [num(p, "omega_hz") for p in sel],
            c=[num(p, "order") for p in sel],
            cmap="viridis",
            s=8,
        )
        ax.contour(amps, rates, speed, levels=[v], colors="r")
        ax.set_title("%g BL/s: %d of %d runs" % (v, len(sel), speed.size), fontsize=9)
        ax.set_xlabel("amplitude [deg]")
        ax.set_ylabel("rate [Hz]")
    fig.suptitle(
        "Adaptive contour search (Sec. 4.3): points run (colour: order), full-grid contour (red)"
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_15_adaptive.png"), dpi=100)
    plt.close(fig)
    return True


def turn_base_slice(sweep, turns):
    """The slice with the most optimal turning gaits inside the grid."""
    groups = sweep.slices()
    counts = {k: 0 for k in groups}
    for o in interior(turns):
        k = tuple(num(o, a) for a in sweep.others)
        if k in counts:
            counts[k] += 1
    return max(sorted(counts), key=lambda k: counts[k])


def plot_turn_contours(sweep, fits, turns, tj, out):
    key = turn_base_slice(sweep, turns)
    rows = sweep.slices()[key]
    amps, rates, turn = Sweep.arrays(rows, lambda r: abs(num(r, "turn_rate")))
    gammas = tj["gammas"]
    n = len(gammas)
    cols = int(math.ceil(n / 2)) if n > 1 else 1
    fig, axes = plt.subplots(
        2 if n > 1 else 1, cols, figsize=(4.2 * cols, 7.5 if n > 1 else 4), squeeze=False
    )
    for ax, gamma in zip(axes.flat, gammas):
        cs = ax.contour(
            amps, rates, turn, levels=sorted(tj["turn_rates"]), colors="r", linewidths=1
        )
        ax.clabel(cs, fmt="%g", fontsize=7)
        _, _, cost = Sweep.arrays(
            rows, lambda r: num(r, "cost_energy") + gamma * tj["k1"] * num(r, "stroke_length")
        )
        ax.contour(
            amps,
            rates,
            cost / np.nanmax(cost),
            levels=COST_LEVELS,
            colors="b",
            linestyles="dashed",
            linewidths=0.7,
        )
        pts = sorted(
            [
                o
                for o in turns
                if float(o["gamma"]) == gamma and tuple(num(o, a) for a in sweep.others) == key
            ],
            key=lambda o: num(o, "turn_rate_target"),
        )
        plot_points(ax, pts, "amp_deg", "omega_hz", "k", line=False)
        for o in pts:
            ax.annotate(
                "%g" % num(o, "turn_rate_target"),
                (num(o, "amp_deg"), num(o, "omega_hz")),
                textcoords="offset points",
                xytext=(4, 4),
                fontsize=7,
            )
        mark_not_steady(ax, rows)
        ax.set_title("$\\gamma$ = %g" % gamma)
        ax.set_xlabel("stroke amplitude [deg]")
        ax.set_ylabel("tail-beat rate [Hz]")
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(
        "Turn-rate |R| (red, rad/s) and normalised cost (blue) contours"
        + (", " + label_of(sweep.others, key) if sweep.others else "")
        + "\noptimal turning gaits (black, labelled with |R|; hollow: from not steady "
        "runs; squares: at the grid's edge)",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "turn_contours.png"), dpi=110)
    plt.close(fig)
    return key


def plot_turn_gaits(sweep, fits, turns, tj, key, out):
    sel = [o for o in turns if tuple(num(o, a) for a in sweep.others) == key]
    colors = gamma_colors(tj["gammas"])
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    panels = [
        ("cost", "cost J (4.9)"),
        ("amp_deg", "stroke amplitude [deg]"),
        ("omega_hz", "beat rate [Hz]"),
        ("speed_bl", speed_of(fits)[1]),
    ]
    for ax, (field, label) in zip(axes.flat, panels):
        for g in tj["gammas"]:
            pts = sorted(
                [o for o in sel if float(o["gamma"]) == g], key=lambda o: num(o, "turn_rate_target")
            )
            plot_points(ax, pts, "turn_rate_target", field, colors[g], "$\\gamma$ = %g" % g)
        ax.set_xlabel("turn rate |R| [rad/s]")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(
        "Optimal turning gaits" + (" (" + label_of(sweep.others, key) + ")" if sweep.others else "")
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "turn_optimal_gaits.png"), dpi=110)
    plt.close(fig)


def plot_turns(sweep, fits, folder, out):
    path = os.path.join(folder, "turn_optimal.csv")
    if not os.path.exists(path):
        return False
    tj = read_json(os.path.join(folder, "turn_optimal.json"))
    turns = read_csv(path)
    key = plot_turn_contours(sweep, fits, turns, tj, out)
    plot_turn_gaits(sweep, fits, turns, tj, key, out)
    return True


def plot_morphology_optimum(fits, folder, out):
    path = os.path.join(folder, "morphology.json")
    if not os.path.exists(path):
        return False
    mj = read_json(path)
    axis = mj["axis"]
    results = mj["results"]
    groups = sorted({json.dumps(r["fixed"], sort_keys=True) for r in results})
    results = [r for r in results if json.dumps(r["fixed"], sort_keys=True) == groups[0]]
    gammas = sorted({r["gamma"] for r in results})
    speeds = sorted({r["speed_bl"] for r in results})
    n = len(gammas)
    cols = int(math.ceil(n / 2)) if n > 1 else 1
    fig, axes = plt.subplots(
        2 if n > 1 else 1, cols, figsize=(4.2 * cols, 7.5 if n > 1 else 4), squeeze=False
    )
    cmap = plt.get_cmap("plasma")
    for ax, g in zip(axes.flat, gammas):
        for i, v in enumerate(speeds):
            c = cmap(i / max(1, len(speeds) - 1))
            r = next(r for r in results if r["gamma"] == g and r["speed_bl"] == v)
            pts = [p for p in r["slices"] if p["found"]]
            used = [p for p in pts if p["used"] and not p["not_steady"]]
            loose = [p for p in pts if p["used"] and p["not_steady"]]
            unused = [p for p in pts if not p["used"]]
            ax.plot([p["value"] for p in used], [p["cost"] for p in used], "o", color=c, ms=4)
            ax.plot(
                [p["value"] for p in loose],
                [p["cost"] for p in loose],
                "o",
                mfc="none",
                color=c,
                ms=5,
            )
            ax.plot(
                [p["value"] for p in unused],
                [p["cost"] for p in unused],
                "s",
                mfc="none",
                color=c,
                ms=4,
            )
            if r["curve"]:
                ax.plot(
                    [q[0] for q in r["curve"]],
                    [q[1] for q in r["curve"]],
                    "-",
                    color=c,
                    lw=1,
                    label="%g BL/s" % v,
                )
            if r["found"]:
                ax.plot(
                    [r["value"]],
                    [r["cost"]],
                    "*",
                    color="k" if not r["at_end"] else "0.6",
                    ms=10,
                    mec="k",
                )
        ax.set_yscale("log")
        ax.set_title("$\\gamma$ = %g" % g)
        ax.set_xlabel(axis)
        ax.set_ylabel("optimal cost J (4.9)")
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=6)
    fig.suptitle(
        "Best %s per speed: slice optima (dots; hollow: not steady; squares: not used), "
        "not-a-knot spline, minimum (star; grey: at the end of the slices used)"
        % axis
        + (
            "; " + ", ".join("%s = %g" % kv for kv in sorted(results[0]["fixed"].items()))
            if results[0]["fixed"]
            else ""
        ),
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(os.path.join(out, "morphology_optimum.png"), dpi=100)
    plt.close(fig)
    return True


def main():
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("dir", help="finwing optimize --out folder (or a sweep folder)")
    p.add_argument("--sweep", help="the sweep folder (default: from linear_fits.json)")
    p.add_argument("--out", help="folder for the PNGs (default DIR/plots)")
    a = p.parse_args()
    fits_path = os.path.join(a.dir, "linear_fits.json")
    fits = read_json(fits_path) if os.path.exists(fits_path) else None
    if fits is not None and not (isinstance(fits, dict) and isinstance(fits.get("sweep"), str)):
        fail("%s: not a linear_fits.json of finwing optimize (no key 'sweep')" % fits_path)
    sweep_dir = a.sweep or (fits["sweep"] if fits else a.dir)
    if fits and not a.sweep and not os.path.isabs(sweep_dir) and not os.path.exists(sweep_dir):
        sweep_dir = os.path.join(a.dir, sweep_dir)
    for f in ("grid.csv", "sweep.json"):
        if not os.path.exists(os.path.join(sweep_dir, f)):
            sys.exit(
                "finwing plot: %s: no %s; give the folder of finwing optimize "
                "(or --sweep DIR)" % (sweep_dir, f)
            )
    if fits:
        for f in ("optimal.csv", "pareto.csv"):
            if not os.path.exists(os.path.join(a.dir, f)):
                fail("%s: no %s; give the --out folder of a finished finwing optimize" % (a.dir, f))
    sweep = Sweep(sweep_dir)
    out = a.out or os.path.join(a.dir, "plots")
    # The outermost folder this run creates, removed again if it fails.
    created = None
    path = os.path.abspath(out)
    while not os.path.exists(path):
        created, path = path, os.path.dirname(path)
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        fail("%s: cannot create the folder for the figures (%s)" % (out, e.strerror))
    try:
        plot_all(a, fits, sweep, out)
    except BaseException:
        if created:
            shutil.rmtree(created, ignore_errors=True)
        raise


def plot_all(a, fits, sweep, out):
    global plt, np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    made = ["fig4_6_contours.png"]
    if not fits:
        plot_contours(sweep, None, [], out)
    else:
        optimal = read_csv(os.path.join(a.dir, "optimal.csv"))
        pareto = read_csv(os.path.join(a.dir, "pareto.csv"))
        plot_contours(sweep, fits, optimal, out)
        plot_optimal_gaits(sweep, fits, optimal, out)
        plot_pareto(sweep, fits, optimal, pareto, out)
        plot_cost_speed(sweep, fits, out)
        plot_laws(sweep, fits, out)
        plot_strouhal(sweep, fits, optimal, out)
        made += [
            "fig4_4_optimal_gaits.png",
            "fig4_7_pareto.png",
            "fig4_8_cost_speed.png",
            "fig4_12_13_laws.png",
            "fig4_14_strouhal.png",
        ]
        if plot_morphology(sweep, fits, optimal, out):
            made.append("fig4_9_11_morphology.png")
        if plot_adaptive(sweep, fits, a.dir, out):
            made.append("fig4_15_adaptive.png")
        if plot_turns(sweep, fits, a.dir, out):
            made += ["turn_contours.png", "turn_optimal_gaits.png"]
        if plot_morphology_optimum(fits, a.dir, out):
            made.append("morphology_optimum.png")
    print("wrote " + ", ".join(os.path.join(out, m) for m in made))


if __name__ == "__main__":
    main()
