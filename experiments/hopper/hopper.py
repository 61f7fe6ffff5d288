#!/usr/bin/python3
"""Discharge of hexapods from a flat-bottomed silo through a square orifice, against Beverloo's law.

For each orifice side D this script writes the floor (a mesh wall: a square plate with a square
hole, OBJ), a case and runs it with `rdem run`:
  - 4 plane walls make a square silo of side `--width`; the floor at z = 0 has the orifice;
  - the grains are inserted at random above the floor ([[insert]]), fall and fill the silo
    while it already discharges; an inlet tops it up from above (more than the orifice lets
    out), so that the head stays above the orifice;
  - an outlet below the floor takes the grains that went through; its count in the time
    series (removed_mass) gives the mass flow rate W, the slope of a straight-line fit over
    the window [--t0, --t1] of steady discharge.
Beverloo's law for a flat-bottomed silo, W = C rho_b sqrt(g) (D - k s)^(5/2) (Beverloo,
Leniger & van de Velde, Chem. Eng. Sci. 15, 260-269, 1961; s the grain size, rho_b the bulk
density, C ~ 0.58, k ~ 1.5 for spheres), is tested as W^(2/5) linear in D: its slope gives C,
its intercept k. Units: a hexapod's tip-to-tip size s = 1 (alpha = 3, arm diameter 1/3),
rho = 1, g = 1; kn / (m g / s) = 2.9e4. Results: results/D<side>/ and results/flow.csv.

  python3 experiments/hopper/hopper.py --rdem build/rdem --jobs 2
"""
import argparse
import csv
import concurrent.futures
import math
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent / "tools"))
from state_file import grain_positions  # noqa: E402
ARM = 1.0 / 3.0  # arm diameter d; tip to tip alpha d = 1


def floor_obj(half_width, side):
    """A square plate [-w, w]^2 at z = 0 with a square hole [-D/2, D/2]^2: 8 triangles."""
    w, h = half_width, side / 2.0
    outer = [(-w, -w), (w, -w), (w, w), (-w, w)]
    inner = [(-h, -h), (h, -h), (h, h), (-h, h)]
    lines = ["# silo floor with a square orifice (written by hopper.py)"]
    lines += [f"v {x} {y} 0" for x, y in outer + inner]
    for k in range(4):  # the band between outer edge k and inner edge k, normals up (+z)
        a, b = 1 + k, 1 + (k + 1) % 4
        lines += [f"f {a} {b} {b + 4}", f"f {a} {b + 4} {a + 4}"]
    return "\n".join(lines) + "\n"


def case_toml(args, side):
    w = args.width / 2.0
    walls = "".join(f"\n[[wall]]\npoint = [{px}, {py}, 0]\nnormal = [{nx}, {ny}, 0]\n"
                    for px, py, nx, ny in [(-w, 0, 1, 0), (w, 0, -1, 0), (0, -w, 0, 1), (0, w, 0, -1)])
    return f"""# Discharge through a square orifice of side {side} (written by hopper.py)
[simulation]
duration = {args.duration}
gravity = [0, 0, -1]
seed = {args.seed}

[material]
density = 1.0
kn = {args.kn}
en = 0.3
mu = 0.5

[[shape]]
name = "hexapod"
kind = "hexapod"
alpha = 3.0
d = {ARM}

[[insert]]
shape = "hexapod"
count = {args.grains}
box_min = [{-w}, {-w}, 0.6]
box_max = [{w}, {w}, {args.fill_top}]
{walls}
[[mesh_wall]]
file = "floor.obj"
radius = 0.05

[[inlet]]
shape = "hexapod"
box_min = [{-w}, {-w}, {args.inlet_bottom}]
box_max = [{w}, {w}, {args.inlet_bottom + 2.0}]
batch = {args.batch}
interval = 1.0
start = 10.0

[[outlet]]
box_min = [{-w - 5}, {-w - 5}, -50]
box_max = [{w + 5}, {w + 5}, -2]

[output]
every = 2000
"""


def run_side(args, side):
    out = HERE / "results" / f"D{side:g}"
    out.mkdir(parents=True, exist_ok=True)
    (out / "floor.obj").write_text(floor_obj(args.width / 2.0, side))
    (out / "case.toml").write_text(case_toml(args, side))
    cmd = [str(args.rdem), "run", str(out / "case.toml"), "--out", str(out), "--threads", "1", "--quiet"]
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)
    return side, flow_rate(out / "timeseries.csv", args.t0, args.t1)


def bulk_density(folder, half_width, low=2.0, high=6.0, margin=1.0):
    """The bulk density in the silo at the end: the mass of the grains centred in the box
    [-w + margin, w - margin]^2 x [low, high] (away from the walls, the orifice and the free
    surface) over its volume; a grain's mass from the outlet's count."""
    series = list(csv.DictReader(open(folder / "timeseries.csv")))
    mass = float(series[-1]["removed_mass"]) / float(series[-1]["removed"])
    w = half_width - margin
    n = sum(1 for x, y, z in grain_positions(folder / "final_state.toml")
            if abs(x) <= w and abs(y) <= w and low <= z <= high)
    return n * mass / ((2 * w) ** 2 * (high - low))


def collect(args):
    """flow.csv from the runs' time series (also after the runs: --collect)."""
    results = [(s, flow_rate(HERE / "results" / f"D{s:g}" / "timeseries.csv", args.t0, args.t1)) for s in args.sides]
    return sorted(results)


def write_flow(args, results):
    with open(HERE / "results" / "flow.csv", "w") as f:
        f.write("side,mass_flow_rate,standard_error,grains_in_silo_at_least,bulk_density\n")
        for side, (w, error, grains) in results:
            rho_b = bulk_density(HERE / "results" / f"D{side:g}", args.width / 2.0)
            f.write(f"{side},{w},{error},{grains},{rho_b}\n")
            print(f"D = {side}: W = {w:.4f} +- {error:.2g}, >= {grains} grains in the silo, rho_b = {rho_b:.4f}")


def slope_of(t, m):
    n = len(t)
    tm, mm = sum(t) / n, sum(m) / n
    return sum((a - tm) * (b - mm) for a, b in zip(t, m)) / sum((a - tm) ** 2 for a in t)


def flow_rate(path, t0, t1, parts=5):
    """Least-squares slope of removed_mass(t) over [t0, t1]; the standard error of that rate
    from the scatter of the slopes over `parts` equal sub-windows (the flow is intermittent);
    and the fewest grains in the silo over the window."""
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if t0 <= float(r["time"]) <= t1]
    t = [float(r["time"]) for r in rows]
    m = [float(r["removed_mass"]) for r in rows]
    slope = slope_of(t, m)
    size = len(t) // parts
    pieces = [slope_of(t[k * size:(k + 1) * size + 1], m[k * size:(k + 1) * size + 1]) for k in range(parts)]
    mean = sum(pieces) / parts
    error = math.sqrt(sum((p - mean) ** 2 for p in pieces) / (parts - 1) / parts)
    grains = min(int(float(r["grains"])) for r in rows)
    return slope, error, grains


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rdem", default="build/rdem")
    p.add_argument("--sides", type=float, nargs="+", default=[5.0, 5.75, 6.5])
    p.add_argument("--width", type=float, default=16.0, help="silo side")
    p.add_argument("--grains", type=int, default=5600)
    p.add_argument("--fill-top", type=float, default=25.0)
    p.add_argument("--inlet-bottom", type=float, default=13.0)
    p.add_argument("--batch", type=int, default=120, help="inlet grains per unit time")
    p.add_argument("--kn", type=float, default=5e3)
    p.add_argument("--duration", type=float, default=30.0)
    p.add_argument("--t0", type=float, default=16.0)
    p.add_argument("--t1", type=float, default=30.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--collect", action="store_true", help="only gather flow.csv from runs already made")
    args = p.parse_args()
    args.rdem = pathlib.Path(args.rdem).resolve()
    if args.collect:
        results = collect(args)
    else:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            results = sorted(pool.map(lambda s: run_side(args, s), args.sides))
    write_flow(args, results)


if __name__ == "__main__":
    main()
