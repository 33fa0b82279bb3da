#!/usr/bin/python3
"""The `dickinson` section law c_l(alpha), c_d(alpha) on (-180, 180] deg:
the published fit extended by the plate's symmetry (lift jumps at 0 and
+-90 deg) against finwing's law, which subtracts the fit's own lift at 0 and
90 deg (docs/physics.md). The formulas are those of
plugins/laws/foil_laws.cc (tested in tests/laws_foil_test.cc).

usage: dickinson_law.py OUT.png
"""

import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fit_lift(a_deg: float) -> float:
    """Dickinson, Lehmann & Sane (1999), 0 <= a_deg <= 90."""
    return 0.225 + 1.58 * math.sin(math.radians(2.13 * a_deg - 7.20))


def fit_drag(a_deg: float) -> float:
    """Dickinson, Lehmann & Sane (1999), 0 <= a_deg <= 90."""
    return 1.92 - 1.55 * math.cos(math.radians(2.04 * a_deg - 9.82))


def corrected_lift(a_deg: float) -> float:
    """The fit minus c_l,fit(0) cos^2 a + c_l,fit(90) sin^2 a: zero at 0 and
    90 deg, the fit's slopes there."""
    a = math.radians(a_deg)
    return fit_lift(a_deg) - fit_lift(0) * math.cos(a) ** 2 - fit_lift(90) * math.sin(a) ** 2


def extended(alpha_deg: float, corrected: bool) -> tuple[float, float]:
    """(c_l, c_d) at any alpha by the thin plate's symmetry: lift odd in
    alpha, flow from the trailing edge (|alpha| > 90) mirrors the plate."""
    a = abs(alpha_deg)
    sign = -1.0 if alpha_deg < 0 else 1.0
    if a > 90:
        a = 180 - a
        sign = -sign
    lift = corrected_lift(a) if corrected else fit_lift(a)
    return sign * lift, fit_drag(a)


def main() -> None:
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    # Points either side of the symmetry lines, so the jumps show as jumps.
    alphas = sorted(
        {x * 0.25 for x in range(-719, 721)}
        | {-180 + 1e-6}
        | {s * 1e-6 for s in (-1, 1)}
        | {s * (90 + e) for s in (-1, 1) for e in (-1e-6, 1e-6)}
    )
    fig, (ax_l, ax_d) = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
    for corrected, style, name in (
        (False, "C3--", "fit, plate-extended (before)"),
        (True, "C0-", "finwing (after)"),
    ):
        cl, cd = zip(*(extended(a, corrected) for a in alphas))
        ax_l.plot(alphas, cl, style, lw=1.2, label=name)
        ax_d.plot(alphas, cd, style, lw=1.2, label=name)
    # Close-ups of the symmetry lines, where the extended fit jumps.
    for box, lo, hi in (([0.70, 0.60, 0.28, 0.34], 85, 95), ([0.52, 0.06, 0.22, 0.34], -3, 3)):
        inset = ax_l.inset_axes(box)
        near = [a for a in alphas if lo <= a <= hi]
        for corrected, style in ((False, "C3--"), (True, "C0-")):
            inset.plot(near, [extended(a, corrected)[0] for a in near], style)
        inset.axhline(0, color="0.6", lw=0.5)
        inset.set_title(f"{lo} to {hi} deg", fontsize=7)
        inset.tick_params(labelsize=6)
    for ax, label in ((ax_l, "c_l"), (ax_d, "c_d")):
        ax.set_xlabel("alpha [deg]")
        ax.set_ylabel(label)
        ax.set_xticks(range(-180, 181, 45))
        ax.axhline(0, color="0.6", lw=0.5)
        ax.grid(alpha=0.3)
    ax_l.legend(fontsize=7, loc="lower left")
    ax_l.set_title("lift: Dickinson, Lehmann & Sane (1999)", fontsize=9)
    ax_d.set_title("drag: the fit, unchanged", fontsize=9)
    fig.savefig(sys.argv[1], dpi=100)


if __name__ == "__main__":
    main()
