#!/bin/bash
# Case (b): a jammed packing of frictionless spheres in rdem and in LAMMPS (gran/hooke/history),
# one after the other in this run, T threads for rdem against T MPI ranks for LAMMPS (Debian's
# LAMMPS has no OPENMP package); prints grain-steps per second and the ratio. THREADS=T
# (default 1); RDEM=binary (default build/rdem).
# STATE is the state.toml of an rdem sphere compaction, e.g. (about 35 min on 1 thread):
#   build/rdem compact --shape sphere --np 8385 --seed 1 --out /tmp/spheres
#   bash bench/lammps/compare_spheres.sh /tmp/spheres/state.toml [STEPS]
set -euo pipefail
state=$1
steps=${2:-2000}
here=$(cd "$(dirname "$0")" && pwd)
rdem=${RDEM:-$here/../../build/rdem}
threads=${THREADS:-1}
lammps=(lmp)
if [ "$threads" -gt 1 ]; then
  lammps=(env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n "$threads" lmp)
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grains=$(python3 "$here/make_spheres.py" "$state" "$work" "$steps")
cd "$work"
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >log 2>&1 || { cat log >&2; exit 1; }; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'; }
# rdem: subtract its set-up (reading the state, placing the grains), timed by a 1-step run.
python3 "$here/make_spheres.py" "$state" "$work" 1 >/dev/null && mv spheres.toml one_step.toml
python3 "$here/make_spheres.py" "$state" "$work" "$steps" >/dev/null
t_setup=$(OMP_NUM_THREADS=$threads seconds "$rdem" run one_step.toml --out r1 --quiet --threads "$threads")
t_rdem=$(OMP_NUM_THREADS=$threads seconds "$rdem" run spheres.toml --out r --quiet --threads "$threads")
t_lmp=$(OMP_NUM_THREADS=1 seconds "${lammps[@]}" -in "$here/in.spheres" -var data spheres.data $(cat spheres.vars) -log none)
loop=$(sed -n 's/^Loop time of \([0-9.e+-]*\) .*/\1/p' log)
echo "case (b): $grains frictionless spheres, $steps steps, jammed (from $state)"
awk -v g="$grains" -v n="$steps" -v t="$threads" -v r="$t_rdem" -v s="$t_setup" -v l="$loop" -v lt="$t_lmp" 'BEGIN {
  printf "rdem   (%d threads)  : %7.2f s wall, %5.2f s of it set-up -> %10.0f grain-steps/s\n", t, r, s, g * n / (r - s)
  printf "LAMMPS (%d processes): %7.2f s wall, loop %7.2f s    -> %10.0f grain-steps/s\n", t, lt, l, g * n / l
  printf "ratio rdem / LAMMPS: %.2f\n", (g * n / (r - s)) / (g * n / l) }'
