#!/usr/bin/python3
"""Sets rdem's Figure 4 numbers beside the paper's, point by point, as a Markdown table.

usage: compare.py sweep.csv [more.csv ...]
Rows with the same shape, alpha and np are averaged over their seeds (the spread is the
sample standard deviation; '-' for a single seed)."""
import csv
import sys
from collections import defaultdict
from statistics import mean, stdev

# The paper's values (section 4, text and Figure 4), by (shape, alpha): phi, Z, Zc.
PAPER = {
    ("sphere", 1.0): {"phi": 0.62, "Zc": 6.0},
    ("hexapod", 1.5): {"phi": 0.68, "Z": 7.0, "Zc": 12.0},
    ("hexapod", 2.0): {"Z": 7.0, "Zc": 12.0},
    ("hexapod", 9.0): {"phi": 0.25, "Z": 8.5, "Zc": 12.0},
    ("pentagon", 2.0): {"phi": 0.72, "Zc": 12.0},
    ("pentagon", 11.0): {"phi": 0.69, "Zc": 12.0},
}


def main(paths):
    # The sphere (alpha = 1) point is in every shape's sweep, the same run for the same
    # seed: keep one row per seed.
    by_seed = defaultdict(dict)
    for path in paths:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                shape = "sphere" if float(r["alpha"]) == 1.0 else r["shape"]
                by_seed[(shape, float(r["alpha"]), int(r["np"]))].setdefault(r["seed"], r)
    groups = {key: list(rows.values()) for key, rows in by_seed.items()}
    print("| shape | α | η | Np | seeds | Φ | Φ core | Z | Zc | isostaticity | stopped by | paper Φ | paper Z | paper Zc |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (shape, alpha, np_), rows in sorted(groups.items()):
        def stat(key):
            v = [float(r[key]) for r in rows]
            return f"{mean(v):.3f} ± {stdev(v):.3f}" if len(v) > 1 else f"{v[0]:.3f}"
        paper = PAPER.get((shape, alpha), {})
        stops = ",".join(sorted({r["stopped_by"] for r in rows}))
        print(f"| {shape} | {alpha:g} | {1 - 1 / alpha:.3f} | {np_} | {len(rows)} | {stat('phi')} | {stat('phi_core')} | "
              f"{stat('Z')} | {stat('Zc')} | {stat('isostaticity')} | {stops} | {paper.get('phi', '')} | "
              f"{paper.get('Z', '')} | {paper.get('Zc', '')} |")


if __name__ == "__main__":
    main(sys.argv[1:])
