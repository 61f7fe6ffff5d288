#!/usr/bin/python3
"""Case (b) of the LAMMPS comparison from a jammed rdem sphere packing: reads the
state.toml of `rdem compact --shape sphere` (spheres of diameter 1 held by the pressure
sphere) and writes, for the same grains, positions and velocities:
  spheres.data / spheres.vars  for LAMMPS (atom_style sphere, pair gran/hooke/history,
                               the membrane as a fixed spherical granular wall),
  spheres.toml                 for rdem (the state itself, run for STEPS more steps).
    python3 make_spheres.py STATE.toml OUTDIR STEPS
"""
import math
import sys
import tomllib


def main(state_path, out, steps):
    with open(state_path, "rb") as f:
        state = tomllib.load(f)
    text = open(state_path).read()
    material, sphere, simulation = state["material"], state["sphere"], state["simulation"]
    shape = state["shape"][0]
    radius = shape["radius"]
    density = material["density"]
    mass = density * shape["volume"]
    kn, en, dt = material["kn"], material["en"], simulation["time_step"]
    l = math.log(en)
    xi = -l / math.sqrt(l * l + math.pi * math.pi)
    # LAMMPS damps with m_eff * gamma_n; rdem with 2 xi sqrt(k_n m_eff) (eq. 2):
    # gamma_n = 2 xi sqrt(k_n / m_eff), m_eff = m / 2 between grains, m against the wall.
    gamma_pair = 2.0 * xi * math.sqrt(kn / (0.5 * mass))
    gamma_wall = 2.0 * xi * math.sqrt(kn / mass)
    grains = state["grain"]
    half = sphere["radius"] + 2.0
    with open(f"{out}/spheres.data", "w") as f:
        f.write(f"rdem bench/lammps case (b): {len(grains)} spheres from {state_path}\n\n")
        f.write(f"{len(grains)} atoms\n1 atom types\n")
        for axis in "xyz":
            f.write(f"{-half} {half} {axis}lo {axis}hi\n")
        f.write("\nAtoms # sphere\n\n")
        for n, g in enumerate(grains, 1):
            x = g["position"]
            f.write(f"{n} 1 {2 * radius} {mass / (4 / 3 * math.pi * radius ** 3)} {x[0]} {x[1]} {x[2]}\n")
        f.write("\nVelocities\n\n")
        for n, g in enumerate(grains, 1):
            v, w = g.get("velocity", [0, 0, 0]), g.get("angular_velocity", [0, 0, 0])
            f.write(f"{n} {v[0]} {v[1]} {v[2]} {w[0]} {w[1]} {w[2]}\n")
    with open(f"{out}/spheres.vars", "w") as f:
        f.write(f"-var kn {kn} -var gpair {gamma_pair} -var gwall {gamma_wall} -var dt {dt} "
                f"-var membrane {sphere['radius']} -var steps {steps}\n")
    # [simulation] duration is the length of the run (from start_time).
    lines = text.splitlines(keepends=True)
    first = next(k for k, line in enumerate(lines) if line.startswith("duration = "))
    lines[first] = f"duration = {steps * dt!r}\n"
    with open(f"{out}/spheres.toml", "w") as f:
        f.write("".join(lines))
    print(len(grains))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]))
