#!/usr/bin/python3
"""Energy balance of a packing made elastic: does the contact force field conserve energy?

Takes a state rdem wrote (a compaction's DIR/state.toml, with its [sphere]), turns every
dissipation off (e_n = 1, mu as it is -- keep it 0 --, the membrane's damping off,
viscous_damping 0) and runs it for a number of its own time steps, at that step and at half
of it, with `rdem run`. Without dissipation
    H = E_kin + E_el + p (4/3) pi R^3 + (1/2) M R'^2          (eq. 6's membrane included)
is a constant of the motion; velocity Verlet keeps it within O(dt^2) without drift when
the forces derive from a potential. A drift of H that does not shrink with dt is energy
the contact model itself injects (force jumps when the set of elementary contacts
changes with a non-zero overlap; before the blended handovers of
contact/narrow_phase.hpp, plates sliding over each other's rims did this).

usage: energy_drift.py [--rdem build/rdem] [--steps 2000] [--keep DIR] STATE.toml
Prints H - H0 at intervals for both time steps, and the drift per unit time."""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile


def elastic_copy(text, time_step, duration):
    def setkey(text, key, value, table):
        pattern = re.compile(r"^%s = .*$" % re.escape(key), re.M)
        if pattern.search(text):
            return pattern.sub("%s = %s" % (key, value), text, count=1)
        return text.replace("[%s]\n" % table, "[%s]\n%s = %s\n" % (table, key, value), 1)

    text = setkey(text, "en", "1", "material")
    text = setkey(text, "terminal_speed", "0", "sphere")
    text = setkey(text, "viscous_damping", "0", "simulation")
    text = setkey(text, "time_step", repr(time_step), "simulation")
    text = setkey(text, "duration", repr(duration), "simulation")
    return text


def number(text, key):
    m = re.search(r"^%s = (\S+)" % re.escape(key), text, re.M)
    if not m:
        sys.exit("energy_drift.py: the state has no '%s'" % key)
    return float(m.group(1))


def hamiltonian(row, mass, pressure):
    radius = float(row["sphere_radius"])
    speed = float(row["sphere_velocity"])
    return (float(row["kinetic_energy"]) + float(row["elastic_energy"])
            + pressure * 4.0 / 3.0 * math.pi * radius ** 3 + 0.5 * mass * speed ** 2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("state")
    ap.add_argument("--rdem", default="build/rdem")
    ap.add_argument("--steps", type=int, default=2000, help="steps at the state's own time step")
    ap.add_argument("--keep", help="write the runs here instead of a temporary folder")
    a = ap.parse_args()
    text = open(a.state).read()
    if "[sphere]" not in text:
        sys.exit("energy_drift.py: %s has no [sphere] (a compaction's state.toml is needed)" % a.state)
    if number(text, "mu") != 0.0:
        sys.exit("energy_drift.py: mu > 0: friction dissipates; this check is for frictionless states")
    dt = number(text, "time_step")
    mass = number(text, "mass")
    pressure = number(text, "pressure")
    duration = a.steps * dt
    work = a.keep or tempfile.mkdtemp(prefix="rdem_energy_drift_")
    os.makedirs(work, exist_ok=True)
    print("state %s: %d steps of dt = %.6g (t = %.4g), and %d of dt/2" % (a.state, a.steps, dt, duration, 2 * a.steps))
    for label, step in (("dt", dt), ("dt/2", dt / 2)):
        case = os.path.join(work, "elastic_%s.toml" % label.replace("/", "_"))
        out = os.path.join(work, "run_%s" % label.replace("/", "_"))
        with open(case, "w") as f:
            f.write(elastic_copy(text, step, duration))
        subprocess.run([a.rdem, "run", case, "--out", out, "--quiet"], check=True)
        rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
        h0 = hamiltonian(rows[0], mass, pressure)
        every = max(1, len(rows) // 5)
        trace = ", ".join("%.3g" % (hamiltonian(r, mass, pressure) - h0) for r in rows[::every])
        drift = hamiltonian(rows[-1], mass, pressure) - h0
        t = float(rows[-1]["time"]) - float(rows[0]["time"])
        print("  %-4s  H - H0: %s, end %.4g  (%.3g per unit time; E_kin %.4g -> %.4g, E_el %.5g)" % (
            label, trace, drift, drift / t, float(rows[0]["kinetic_energy"]), float(rows[-1]["kinetic_energy"]),
            float(rows[0]["elastic_energy"])))


if __name__ == "__main__":
    main()
