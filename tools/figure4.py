#!/usr/bin/python3
"""Figure 4 of the paper from rdem sweep.csv files: packing fraction Phi(eta) with the fit
Phi = Phi0 + a eta^2 - b eta^3 (eq. 7), and the coordination numbers Z(eta), Zc(eta),
eta = 1 - 1/alpha. One column of panels per shape found in the CSV files; rows with the
same shape and alpha (several seeds) are averaged, with their standard deviation as error
bars. The sphere (alpha = 1) row is shared by every shape's curve.

usage: figure4.py [--out figure4.png] [--phi phi|phi_core] [--extra other.csv ...] sweep.csv [more.csv ...]
--extra draws the points of other sweeps (the paper's Np = 8 385, say) as open markers,
one series per Np, without fitting them. The paper's own fit of eq. 7 for hexapods
(Phi0 = 0.62, a = 0.85, b = 1.5) is drawn dashed for comparison; it gives none for plates.
Prints the fitted coefficients for each shape."""
import argparse
import csv
import sys
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


PAPER_HEXAPOD_FIT = (0.62, 0.85, 1.5)  # the paper's section 4.1, quoted in issue 3


def read_rows(paths):
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            rows.extend(csv.DictReader(f))
    return rows


def grouped(rows, shape, key):
    """(eta, mean, std, count) per alpha for one shape, spheres (alpha = 1) included."""
    by_alpha = defaultdict(list)
    for r in rows:
        alpha = float(r["alpha"])
        if r["shape"] == shape or (alpha == 1.0 and r["shape"] in ("sphere", shape)):
            by_alpha[alpha].append(float(r[key]))
    out = []
    for alpha in sorted(by_alpha):
        v = np.array(by_alpha[alpha])
        out.append((1.0 - 1.0 / alpha, v.mean(), v.std(ddof=1) if len(v) > 1 else 0.0, len(v)))
    return np.array(out) if out else np.zeros((0, 4))


def fit_eq7(eta, phi):
    """Least squares Phi = Phi0 + a eta^2 - b eta^3; returns (Phi0, a, b)."""
    A = np.column_stack([np.ones_like(eta), eta**2, -(eta**3)])
    coef, *_ = np.linalg.lstsq(A, phi, rcond=None)
    return coef


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--out", default="figure4.png")
    parser.add_argument("--phi", default="phi", choices=["phi", "phi_core"])
    parser.add_argument("--extra", action="append", default=[], help="sweep.csv drawn as open markers, not fitted")
    args = parser.parse_args()
    rows = read_rows(args.csv)
    extra = read_rows(args.extra)
    # One series per (Np, at rest or not): a point stopped by max_steps is drawn apart.
    extra_series = []
    for n in sorted({int(r["np"]) for r in extra}):
        for at_rest in (True, False):
            subset = [r for r in extra if int(r["np"]) == n and (r["stopped_by"] == "energy") == at_rest]
            if subset:
                extra_series.append((n, at_rest, subset))
    main_sizes = ", ".join(str(n) for n in sorted({int(r["np"]) for r in rows}))
    shapes = sorted({r["shape"] for r in rows if r["shape"] != "sphere"}) or ["sphere"]
    fig, axes = plt.subplots(2, len(shapes), figsize=(5.2 * len(shapes), 8), squeeze=False)
    for col, shape in enumerate(shapes):
        phi = grouped(rows, shape, args.phi)
        ax = axes[0][col]
        ax.errorbar(phi[:, 0], phi[:, 1], yerr=phi[:, 2], fmt="o", capsize=3, label=f"rdem, Np = {main_sizes}")
        if len(phi) >= 3:
            phi0, a, b = fit_eq7(phi[:, 0], phi[:, 1])
            eta = np.linspace(0, max(phi[:, 0]) * 1.02, 200)
            ax.plot(eta, phi0 + a * eta**2 - b * eta**3, "-",
                    label=f"eq. 7: $\\Phi_0$={phi0:.3f}, a={a:.2f}, b={b:.2f}")
            print(f"{shape}: Phi0 = {phi0:.4f}, a = {a:.4f}, b = {b:.4f} ({args.phi}, {len(phi)} points)")
        if shape == "hexapod" and args.phi == "phi":
            eta = np.linspace(0, 0.9, 200)
            ax.plot(eta, PAPER_HEXAPOD_FIT[0] + PAPER_HEXAPOD_FIT[1] * eta**2 - PAPER_HEXAPOD_FIT[2] * eta**3,
                    "--", color="gray", label="paper's eq. 7: $\\Phi_0$=0.62, a=0.85, b=1.5")
        for n, at_rest, subset in extra_series:
            more = grouped(subset, shape, args.phi)
            if len(more):
                ax.plot(more[:, 0], more[:, 1], "D" if at_rest else "x", mfc="none",
                        label=f"rdem, Np = {n}" + ("" if at_rest else ", at max_steps"))
        ax.set_xlabel(r"$\eta = 1 - 1/\alpha$")
        ax.set_ylabel(r"$\Phi$" + (" (core)" if args.phi == "phi_core" else ""))
        ax.set_title(f"({'ab'[col % 2]}) {shape}s")
        ax.legend(fontsize=8)
        ax = axes[1][col]
        for key, marker, label in (("Zc", "s", "$Z_c$"), ("Z", "o", "$Z$")):
            z = grouped(rows, shape, key)
            line = ax.errorbar(z[:, 0], z[:, 1], yerr=z[:, 2], fmt=marker, capsize=3,
                               label=f"{label}, Np = {main_sizes}")
            for n, at_rest, subset in extra_series:
                more = grouped(subset, shape, key)
                if len(more):
                    ax.plot(more[:, 0], more[:, 1], marker if at_rest else "x", mfc="none",
                            color=line[0].get_color(),
                            label=f"{label}, Np = {n}" + ("" if at_rest else ", at max_steps"))
        ax.set_xlabel(r"$\eta = 1 - 1/\alpha$")
        ax.set_ylabel("coordination")
        ax.set_title(f"({'cd'[col % 2]}) {shape}s")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
