#!/usr/bin/python3
"""Two-hexapod collisions for both codes (issue 4, correctness beside the timing):
hexapods alpha = 3 (arms of length 2 along x, y, z through the centre, rounding radius
0.5, density 1), elastic (e_n = 1 / c_n = 0), frictionless, k_n = 1000, dt = 0.001,
4 000 steps. Grain A rests at the origin; grain B comes at speed 0.5 towards it.
  tip_tip: B at (3.5, 0, 0) moving along -x: tip meets tip head on (vertex-vertex).
  tip_arm: B turned 45 degrees about x, so that one of its tips points along
           -(y + z)/sqrt(2) at A's x arm, 0.8 from A's centre; it comes along that line,
           its tip meets the arm's side (vertex-edge), no other feature within reach.

    python3 make_hexapod_pair.py OUTDIR  ->  OUTDIR/{tip_tip,tip_arm}.{data,toml}
"""
import math
import sys

VOLUME = 4.8689717448167285        # `rdem shape-info --shape hexapod --alpha 3 --d 1`
INERTIA_PER_MASS = 0.5866059574508744
MASS = VOLUME                      # density 1
SPEED = 0.5
H = math.sqrt(0.5)
GAP = 0.3  # initial gap between the surfaces
# (centre, velocity, turned 45 degrees about x?)
CASES = {
    "tip_tip": ((3.0 + GAP, 0.0, 0.0), (-SPEED, 0.0, 0.0), False),
    "tip_arm": ((0.8, (2.0 + GAP) * H, (2.0 + GAP) * H), (0.0, -SPEED * H, -SPEED * H), True),
}
QUARTER_TURN_X = (math.cos(math.pi / 8), math.sin(math.pi / 8), 0.0, 0.0)  # w, x, y, z: 45 degrees about x


def turned(v):
    """v turned 45 degrees about x."""
    return (v[0], H * v[1] - H * v[2], H * v[1] + H * v[2])
VERTICES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
EDGES = [(0, 1), (2, 3), (4, 5)]


def main(out):
    for name, (position, velocity, turn) in CASES.items():
        grains = [((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), False), (position, velocity, turn)]
        with open(f"{out}/{name}.data", "w") as f:
            f.write(f"rdem bench/lammps two hexapods: {name}\n\n2 atoms\n2 bodies\n1 atom types\n")
            for axis in "xyz":
                f.write(f"-10 10 {axis}lo {axis}hi\n")
            f.write("\nAtoms\n\n")
            for n, (x, _, _) in enumerate(grains, 1):
                f.write(f"{n} 1 1 {MASS} {x[0]} {x[1]} {x[2]}\n")
            f.write("\nVelocities\n\n")
            for n, (_, v, _) in enumerate(grains, 1):
                f.write(f"{n} {v[0]} {v[1]} {v[2]} 0 0 0\n")
            f.write("\nBodies\n\n")
            inertia = INERTIA_PER_MASS * MASS
            # LAMMPS takes the vertices in the space frame (the inertia is isotropic).
            for n, (_, _, turn) in enumerate(grains, 1):
                f.write(f"{n} 3 31\n6 3 0\n{inertia} {inertia} {inertia} 0 0 0\n")
                for v in VERTICES:
                    v = turned(v) if turn else v
                    f.write(" ".join(str(float(c)) for c in v) + "\n")
                for e in EDGES:
                    f.write(f"{e[0]} {e[1]}\n")
                f.write("1.0\n")
        with open(f"{out}/{name}.toml", "w") as f:
            f.write(f"# two hexapods: {name} (written by make_hexapod_pair.py)\n")
            f.write("[simulation]\nduration = 4.0\ntime_step = 0.001\ngravity = [0.0, 0.0, 0.0]\n\n")
            f.write("[material]\ndensity = 1.0\nlaw = \"linear_spring_dashpot\"\nkn = 1000.0\nen = 1.0\nmu = 0.0\n\n")
            f.write("[[shape]]\nname = \"hexapod\"\nkind = \"explicit\"\nradius = 0.5\n")
            f.write(f"vertices = {[list(map(float, v)) for v in VERTICES]}\nedges = {[list(e) for e in EDGES]}\n\n")
            for x, v, turn in grains:
                f.write(f"[[grain]]\nshape = \"hexapod\"\nposition = {list(x)}\nvelocity = {list(v)}\n")
                if turn:
                    f.write(f"orientation = {list(QUARTER_TURN_X)}\n")
                f.write("\n")
            f.write("[output]\nevery = 50\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
