#!/usr/bin/python3
"""The dynamic angle of repose against the Froude number: results/angles.csv -> drum.png.

  python3 experiments/drum/plot.py
"""
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent


def main():
    rows = list(csv.DictReader(open(HERE / "results" / "angles.csv")))
    froude = [float(r["froude"]) for r in rows]
    angle = [float(r["angle_deg"]) for r in rows]
    spread = [float(r["spread_deg"]) for r in rows]
    fig, ax = plt.subplots(figsize=(5, 3.8))
    ax.errorbar(froude, angle, yerr=spread, fmt="o-", capsize=3, label="hexapods α = 3, μ = 0.5")
    for r in rows:
        for a in r["angles_deg"].split():
            ax.plot(float(r["froude"]), float(a), ".", color="0.6")
    ax.set_xscale("log")
    ax.set_xlabel("Froude number Fr = ω² R / g")
    ax.set_ylabel("dynamic angle of repose (°)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(HERE / "drum.png", dpi=120)


if __name__ == "__main__":
    main()
