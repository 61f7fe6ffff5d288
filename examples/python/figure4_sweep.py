#!/usr/bin/python3
"""A small Figure 4 of the paper from Python: hexapods compacted under a constant pressure at
several aspect ratios alpha (and seeds) by rdem.sweep, in a pressure-controlled periodic cell
(a small sample has no bulk inside the paper's membrane: its core would hold a few grains;
--membrane compacts in the membrane), then Phi, Z and Zc (eq. 8) against
eta = 1 - 1/alpha, each point the mean over the seeds with their standard deviation, and the
fit Phi = Phi0 + a eta^2 - b eta^3 of eq. 7 drawn beside the paper's (0.62, 0.85, 1.5).

usage: PYTHONPATH=build/python python3 examples/python/figure4_sweep.py [--np 200]
       [--alphas 1,1.5,2,3] [--seeds 1,2] [--threads 2] [--membrane] [--out figure4_python]
Writes OUT/sweep.csv (one row per point, as `rdem sweep`), OUT/figure4.png and prints the
table. Run again, it reads back the points already done instead of computing them again.
"""
import argparse
import pathlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import rdem

PAPER_HEXAPOD_FIT = (0.62, 0.85, 1.5)  # Phi0, a, b of eq. 7 for hexapods (paper, section 4.1)


def numbers(text, kind):
    return [kind(v) for v in text.split(",")]


def by_alpha(rows, key):
    """(eta, mean, standard deviation) per aspect ratio, over the seeds."""
    alphas = sorted({r["alpha"] for r in rows})
    values = [[r[key] for r in rows if r["alpha"] == a] for a in alphas]
    eta = np.array([1.0 - 1.0 / a for a in alphas])
    return eta, np.array([np.mean(v) for v in values]), np.array([np.std(v) for v in values])


def fit_eq7(eta, phi):
    """Least squares of Phi = Phi0 + a eta^2 - b eta^3 (needs three aspect ratios)."""
    design = np.column_stack([np.ones_like(eta), eta**2, -eta**3])
    return np.linalg.lstsq(design, phi, rcond=None)[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--np", type=int, default=200, help="grains per compaction")
    parser.add_argument("--alphas", default="1,1.5,2,3", help="aspect ratios, comma-separated")
    parser.add_argument("--seeds", default="1,2", help="seeds, comma-separated")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--membrane", action="store_true", help="the paper's membrane instead of a periodic cell")
    parser.add_argument("--out", default="figure4_python")
    args = parser.parse_args()

    rows = rdem.sweep(numbers(args.alphas, float), seeds=numbers(args.seeds, int), out=args.out, shape="hexapod",
                      np=args.np, threads=args.threads, periodic=not args.membrane)
    print(f"{'alpha':>6} {'seed':>5} {'phi':>7} {'Z':>6} {'Zc':>6} {'steps':>8}")
    for r in rows:
        print(f"{r['alpha']:6.2f} {r['seed']:5d} {r['phi']:7.4f} {r['Z']:6.3f} {r['Zc']:6.3f} {r['steps']:8d}")

    figure, (left, right) = plt.subplots(1, 2, figsize=(9, 3.6))
    eta, phi, phi_std = by_alpha(rows, "phi")
    left.errorbar(eta, phi, yerr=phi_std, fmt="o", capsize=3, label=f"rdem, Np = {args.np}")
    curve = np.linspace(0.0, max(eta.max(), 0.7), 100)
    paper = PAPER_HEXAPOD_FIT
    left.plot(curve, paper[0] + paper[1] * curve**2 - paper[2] * curve**3, "k--", label="paper's fit (eq. 7)")
    if len(eta) >= 3:
        phi0, a, b = fit_eq7(eta, phi)
        left.plot(curve, phi0 + a * curve**2 - b * curve**3, "C0-",
                  label=f"fit: {phi0:.3f} + {a:.2f} eta^2 - {b:.2f} eta^3")
        print(f"eq. 7 fitted: Phi0 = {phi0:.3f}, a = {a:.3f}, b = {b:.3f}")
    left.set_xlabel("eta = 1 - 1/alpha")
    left.set_ylabel("Phi")
    left.legend(fontsize=8)
    for key, marker in (("Z", "s"), ("Zc", "^")):
        eta, z, z_std = by_alpha(rows, key)
        right.errorbar(eta, z, yerr=z_std, fmt=marker, capsize=3, label=key + (" (eq. 8)" if key == "Zc" else ""))
    right.set_xlabel("eta = 1 - 1/alpha")
    right.set_ylabel("coordination")
    right.legend(fontsize=8)
    where = "the membrane" if args.membrane else "a periodic cell"
    figure.suptitle(f"Hexapods under a constant pressure in {where}: {len(rows)} compactions by rdem.sweep")
    figure.tight_layout()
    png = pathlib.Path(args.out) / "figure4.png"
    figure.savefig(png, dpi=120)
    print(f"wrote {pathlib.Path(args.out) / 'sweep.csv'} and {png}")


if __name__ == "__main__":
    main()
