#!/usr/bin/python3
"""Write case (a) of the LAMMPS comparison for both codes from the same numbers:
512 rounded cubes (skeleton edge 2, rounding radius 0.5, mass 1) at the lattice sites of
LAMMPS' examples/body/in.cubes (two per 6 x 6 x 6 cell, 8 x 8 x 4 cells; the second at
(4.5, 4.5, 4.5) in the cell, not (4, 4, 4), so that no two cubes overlap at the start), with the same
Gaussian velocities, no rotation, k_n = 1000 (the LAMMPS example has 100: too soft
for these speeds, cubes overlapped by more than R/2), frictionless, damping matched.

    python3 make_cubes.py OUTDIR   ->  OUTDIR/cubes512.data, OUTDIR/cubes512.toml
"""
import math
import random
import sys

KN = 1000.0
EN = 0.5                        # rdem: restitution; LAMMPS: the same dashpot as c_n below
MASS = 1.0
VOLUME = 25.235987755982986     # rounded cube, `rdem shape-info --shape cube --edge 2 --radius 0.5`
INERTIA_PER_MASS = 1.3954412559968512
CELLS = (8, 8, 4)
CELL = 6.0
DT = 0.001


def damping_coefficient():
    """rdem's dashpot 2 xi sqrt(k_n m_eff) (eq. 2) for two cubes, m_eff = m / 2."""
    l = math.log(EN)
    xi = -l / math.sqrt(l * l + math.pi * math.pi)
    return 2.0 * xi * math.sqrt(KN * 0.5 * MASS)


def main(out):
    rng = random.Random(187287)
    sites = []
    for i in range(CELLS[0]):
        for j in range(CELLS[1]):
            for k in range(CELLS[2]):
                for offset in (1.5, 4.5):
                    sites.append(((i * CELL + offset), (j * CELL + offset), (k * CELL + offset)))
    sigma = math.sqrt(1.2 / MASS)
    velocities = [[rng.gauss(0.0, sigma) for _ in range(3)] for _ in sites]
    mean = [sum(v[a] for v in velocities) / len(velocities) for a in range(3)]
    velocities = [[v[a] - mean[a] for a in range(3)] for v in velocities]
    box = [c * CELL for c in CELLS]

    with open(f"{out}/cubes512.data", "w") as f:
        f.write("rdem bench/lammps case (a): 512 rounded cubes\n\n")
        f.write(f"{len(sites)} atoms\n{len(sites)} bodies\n1 atom types\n")
        for axis, length in zip("xyz", box):
            f.write(f"0 {length} {axis}lo {axis}hi\n")
        f.write("\nAtoms\n\n")
        for n, (x, y, z) in enumerate(sites, 1):
            f.write(f"{n} 1 1 {MASS} {x} {y} {z}\n")
        f.write("\nVelocities\n\n")
        for n, v in enumerate(velocities, 1):
            f.write(f"{n} {v[0]} {v[1]} {v[2]} 0 0 0\n")
        f.write("\nBodies\n\n")
        inertia = INERTIA_PER_MASS * MASS
        corners = [(1, 1, 1), (1, -1, 1), (-1, -1, 1), (-1, 1, 1), (1, 1, -1), (1, -1, -1), (-1, -1, -1), (-1, 1, -1)]
        edges = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
        faces = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
        for n in range(1, len(sites) + 1):
            f.write(f"{n} 3 79\n8 12 6\n{inertia} {inertia} {inertia} 0 0 0\n")
            for c in corners:
                f.write(" ".join(str(float(x)) for x in c) + "\n")
            for e in edges:
                f.write(f"{e[0]} {e[1]}\n")
            for fc in faces:
                f.write(" ".join(str(x) for x in fc) + "\n")
            f.write("1.0\n")  # rounding diameter: R = 0.5

    with open(f"{out}/cubes512.toml", "w") as f:
        f.write("# rdem bench/lammps case (a): 512 rounded cubes (written by make_cubes.py)\n")
        f.write(f"[simulation]\nduration = {10000 * DT}\ntime_step = {DT}\ngravity = [0.0, 0.0, 0.0]\nseed = 1\n\n")
        f.write(f"[material]\ndensity = {MASS / VOLUME!r}\nlaw = \"linear_spring_dashpot\"\n")
        f.write(f"kn = {KN}\nen = {EN}\nmu = 0.0\n\n")
        f.write("[[shape]]\nname = \"cube\"\nkind = \"cube\"\nedge = 2.0\nradius = 0.5\n\n")
        for (x, y, z), v in zip(sites, velocities):
            f.write(f"[[grain]]\nshape = \"cube\"\nposition = [{x}, {y}, {z}]\nvelocity = [{v[0]}, {v[1]}, {v[2]}]\n\n")
        for axis in range(3):
            for side in (0, 1):
                point = [0.0, 0.0, 0.0]
                normal = [0.0, 0.0, 0.0]
                point[axis] = box[axis] * side
                normal[axis] = 1.0 if side == 0 else -1.0
                f.write(f"[[wall]]\npoint = {point}\nnormal = {normal}\n\n")
        f.write("[output]\nevery = 1000\n")
    print(f"c_n = {damping_coefficient():.6f}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
