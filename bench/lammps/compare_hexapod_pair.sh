#!/bin/bash
# Two hexapods colliding, in rdem and in LAMMPS (Debian's lmp): kinetic energy before and
# after, B's velocity after, and the smallest centre distance LAMMPS saw (thermo every 100
# steps). Elastic, frictionless: energy must be conserved and B must bounce or stop.
#   bash bench/lammps/compare_hexapod_pair.sh        (from the repository root, after make build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rdem=${RDEM:-$here/../../build/rdem}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$here/make_hexapod_pair.py" "$work"
cd "$work"
for case in tip_tip tip_arm; do
  "$rdem" run "$case.toml" --out "rdem_$case" --quiet
  lmp -in "$here/in.hexapod_pair" -var data "$case.data" -log none > "lammps_$case.log" 2>&1
  python3 - "$case" <<'PY'
import csv, re, sys
case = sys.argv[1]
touching = {"tip_tip": 3.0, "tip_arm": (0.8 ** 2 + 2 * 2.0 ** 2 * 0.5) ** 0.5}  # centre distance at first touch
rows = list(csv.DictReader(open(f"rdem_{case}/timeseries.csv")))
ke0, ke1 = float(rows[0]["kinetic_energy"]), float(rows[-1]["kinetic_energy"])
state = open(f"rdem_{case}/final_state.toml").read()
velocities = re.findall(r"^velocity = \[(.*)\]", state, re.M)
print(f"{case}: rdem   E_kin {ke0:.6f} -> {ke1:.6f} ({100 * (ke1 / ke0 - 1):+.4f} %), B's velocity after [{velocities[1]}]")
thermo = [l.split() for l in open(f"lammps_{case}.log") if re.match(r"^\s+\d+\s", l) and len(l.split()) == 6]
ke = [2 * float(t[1]) for t in thermo]  # LJ units: thermo ke is per atom, two atoms
distance = [float(t[3]) for t in thermo]
print(f"{case}: LAMMPS E_kin {ke[0]:.6f} -> {ke[-1]:.6f} ({100 * (ke[-1] / ke[0] - 1):+.4f} %), B's velocity after "
      f"[{thermo[-1][4]}, ., {thermo[-1][5]}] (x, z), smallest centre distance {min(distance):.3f} "
      f"(the surfaces touch at {touching[case]:.3f})")
PY
done
