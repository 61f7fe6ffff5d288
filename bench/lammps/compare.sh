#!/bin/bash
# Run rdem and LAMMPS (Debian's `lmp`) on the same case, one after the other in this one
# run, and print grain-steps per second of each and their ratio. Wall time of the whole
# command for both codes (set-up included; a few hundredths of a second for rdem).
#   bash bench/lammps/compare.sh [THREADS]      (from the repository root, after make build)
set -euo pipefail
threads=${1:-1}
here=$(cd "$(dirname "$0")" && pwd)
rdem=${RDEM:-$here/../../build/rdem}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v lmp >/dev/null || { echo "compare.sh: needs Debian's lammps package (apt-get install lammps)" >&2; exit 2; }

cn=$(python3 "$here/make_cubes.py" "$work" | sed -n 's/^c_n = //p')
steps=10000
grains=512

seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >"$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'; }

echo "case (a): $grains rounded cubes, $steps steps, k_n = 1000, e_n = 0.5 (LAMMPS c_n = $cn), dt = 0.001"
t_rdem=$(cd "$work" && OMP_NUM_THREADS=$threads seconds "$rdem" run cubes512.toml --out "$work/rdem" --threads "$threads" --quiet)
t_lmp=$(cd "$work" && OMP_NUM_THREADS=1 seconds lmp -in "$here/in.cubes512" -var data cubes512.data -var cn "$cn" -log none)
grep -E "^Loop time|Neighbor list builds" "$work/log" || true
printf "rdem   (%d thread(s)): %8.2f s  %10.0f grain-steps/s\n" "$threads" "$t_rdem" "$(awk -v t="$t_rdem" "BEGIN { print $grains * $steps / t }")"
printf "LAMMPS (1 process)   : %8.2f s  %10.0f grain-steps/s\n" "$t_lmp" "$(awk -v t="$t_lmp" "BEGIN { print $grains * $steps / t }")"
printf "ratio rdem / LAMMPS  : %8.1f\n" "$(awk -v a="$t_lmp" -v b="$t_rdem" "BEGIN { print a / b }")"
