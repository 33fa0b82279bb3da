"""Fig. 3.10: cumulative force impulse of the Table 3.2 foil for each pitch
phase, and the net force per period against the phase."""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main(summary_csv, series_csv, out_png):
    summary = read(summary_csv)
    series = read(series_csv)
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    phases = sorted({float(r["phi_deg"]) for r in series})
    cmap = plt.get_cmap("viridis")
    for k, phi in enumerate(phases):
        rows = [r for r in series if float(r["phi_deg"]) == phi]
        t = [float(r["t"]) for r in rows]
        colour = cmap(k / max(1, len(phases) - 1))
        axes[0].plot(t, [float(r["impulse_x"]) for r in rows], color=colour, label=f"{phi:g}")
        axes[1].plot(t, [float(r["impulse_y"]) for r in rows], color=colour)
    axes[0].set_title("(a) net force in x: cumulative impulse")
    axes[1].set_title("(b) net force in y: cumulative impulse")
    for ax in axes[:2]:
        ax.set_xlabel("t")
        ax.set_ylabel("impulse")
        ax.grid(True, alpha=0.3)
    axes[0].legend(title="phi_theta [deg]", fontsize=6, ncol=2)
    phi = [float(r["phi_deg"]) for r in summary]
    fx = [float(r["impulse_x_per_period"]) for r in summary]
    fy = [float(r["impulse_y_per_period"]) for r in summary]
    axes[2].plot(phi, fx, "o-", label="x (thrust > 0 against the stream)")
    axes[2].plot(phi, fy, "s-", label="y")
    axes[2].axhline(0, color="k", lw=0.8)
    axes[2].set_xlabel("phi_theta [deg]")
    axes[2].set_ylabel("impulse per period")
    axes[2].set_title("net impulse per period")
    axes[2].legend(fontsize=8)
    axes[2].grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:4])
