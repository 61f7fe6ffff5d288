#!/usr/bin/python3
"""Figure 4 of the paper from rdem sweep.csv files: packing fraction Phi(eta) with the fit
Phi = Phi0 + a eta^2 - b eta^3 (eq. 7), and the coordination numbers Z(eta), Zc(eta),
eta = 1 - 1/alpha. One column of panels per shape found in the CSV files; rows with the
same shape and alpha (several seeds) are averaged, with their standard deviation as error
bars. The sphere (alpha = 1) row is shared by every shape's curve.

usage: figure4.py [--out figure4.png] [--phi phi|phi_core] sweep.csv [more.csv ...]
Prints the fitted coefficients for each shape."""
import argparse
import csv
import sys
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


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
    args = parser.parse_args()
    rows = read_rows(args.csv)
    shapes = sorted({r["shape"] for r in rows if r["shape"] != "sphere"}) or ["sphere"]
    fig, axes = plt.subplots(2, len(shapes), figsize=(5.2 * len(shapes), 8), squeeze=False)
    for col, shape in enumerate(shapes):
        phi = grouped(rows, shape, args.phi)
        ax = axes[0][col]
        ax.errorbar(phi[:, 0], phi[:, 1], yerr=phi[:, 2], fmt="o", capsize=3, label="rdem")
        if len(phi) >= 3:
            phi0, a, b = fit_eq7(phi[:, 0], phi[:, 1])
            eta = np.linspace(0, max(phi[:, 0]) * 1.02, 200)
            ax.plot(eta, phi0 + a * eta**2 - b * eta**3, "-",
                    label=f"eq. 7: $\\Phi_0$={phi0:.3f}, a={a:.2f}, b={b:.2f}")
            print(f"{shape}: Phi0 = {phi0:.4f}, a = {a:.4f}, b = {b:.4f} ({args.phi}, {len(phi)} points)")
        ax.set_xlabel(r"$\eta = 1 - 1/\alpha$")
        ax.set_ylabel(r"$\Phi$" + (" (core)" if args.phi == "phi_core" else ""))
        ax.set_title(f"({'ab'[col % 2]}) {shape}s")
        ax.legend(fontsize=8)
        ax = axes[1][col]
        for key, marker, label in (("Zc", "s", "$Z_c$"), ("Z", "o", "$Z$")):
            z = grouped(rows, shape, key)
            ax.errorbar(z[:, 0], z[:, 1], yerr=z[:, 2], fmt=marker, capsize=3, label=label)
        ax.set_xlabel(r"$\eta = 1 - 1/\alpha$")
        ax.set_ylabel("coordination")
        ax.set_title(f"({'cd'[col % 2]}) {shape}s")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
