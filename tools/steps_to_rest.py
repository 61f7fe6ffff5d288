#!/usr/bin/env python3
"""Where a compaction's steps go: from its time series (rdem compact's timeseries.csv), the
step after which the packing fraction stays within a relative tolerance of its final value,
and the first step at which E_kin / E_el falls below each threshold (the stop criterion asks
1e-4). Prints a markdown table.

    tools/steps_to_rest.py DIR/timeseries.csv [more.csv ...]
"""
import csv
import sys

PHI_TOLERANCES = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
ENERGY_RATIOS = (1e-2, 1e-3, 3e-4, 1e-4)


def settled_from(rows, final, tolerance):
    """The first step from which every later row's phi is within tolerance * final."""
    step = int(rows[-1]["step"])
    for r in reversed(rows):
        if abs(float(r["packing_fraction"]) - final) > tolerance * final:
            break
        step = int(r["step"])
    return step


def first_below(rows, ratio):
    for r in rows:
        elastic = float(r["elastic_energy"])
        if elastic > 0 and float(r["kinetic_energy"]) < ratio * elastic:
            return int(r["step"])
    return None


def main(paths):
    if not paths:
        sys.exit(__doc__)
    print("| series | last step | " + " | ".join(f"phi within {t:g}" for t in PHI_TOLERANCES) + " | " +
          " | ".join(f"E_kin/E_el < {e:g}" for e in ENERGY_RATIOS) + " |")
    print("|---" * (2 + len(PHI_TOLERANCES) + len(ENERGY_RATIOS)) + "|")
    for path in paths:
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if not rows or "packing_fraction" not in rows[0]:
            sys.exit(f"{path}: not a compaction's time series (no packing_fraction column)")
        last = int(rows[-1]["step"])
        final = float(rows[-1]["packing_fraction"])
        cells = [f"{settled_from(rows, final, t)} ({100 * settled_from(rows, final, t) / last:.0f} %)"
                 for t in PHI_TOLERANCES]
        for e in ENERGY_RATIOS:
            s = first_below(rows, e)
            cells.append("never" if s is None else f"{s} ({100 * s / last:.0f} %)")
        print(f"| {path} | {last} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
