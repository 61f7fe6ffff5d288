#!/usr/bin/python3
"""Table of the time-to-solution runs of bench/time_to_solution.sh.

One row per run (steps, Φ, Z and Zc over all grains, isostaticity, stop reason), then the
mean ± sample standard deviation of each (shape, α, variant) over its seeds. Z and Zc are
taken over all grains, not the core: at Np = 300 the core of α = 3 hexapods holds about
ten grains, too few to compare anything.
"""
import json
import os
import statistics
import sys

FIELDS = ["steps", "phi", "Z_all_grains", "Zc_all_grains", "isostaticity"]


def main(root):
    groups = {}
    print("| run | steps | Φ | Z (all) | Zc (all) | isostaticity | stopped by |")
    print("|---|---|---|---|---|---|---|")
    for name in sorted(os.listdir(root)):
        path = os.path.join(root, name, "summary.json")
        if not os.path.exists(path):
            print(f"| {name} | not finished | | | | | |")
            continue
        with open(path) as f:
            s = json.load(f)
        print(f"| {name} | {s['steps']} | {s['phi']:.4f} | {s['Z_all_grains']:.3f} | "
              f"{s['Zc_all_grains']:.3f} | {s['isostaticity']:.4f} | {s['stopped_by']} |")
        groups.setdefault(name.rsplit("_s", 1)[0], []).append(s)
    print()
    print("| group | runs | steps | Φ | Z (all) | Zc (all) | isostaticity |")
    print("|---|---|---|---|---|---|---|")
    for name, runs in sorted(groups.items()):
        cells = []
        for field in FIELDS:
            values = [r[field] for r in runs]
            mean = statistics.mean(values)
            spread = statistics.stdev(values) if len(values) > 1 else float("nan")
            cells.append(f"{mean:.0f} ± {spread:.0f}" if field == "steps" else f"{mean:.4f} ± {spread:.4f}")
        print(f"| {name} | {len(runs)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tts")
