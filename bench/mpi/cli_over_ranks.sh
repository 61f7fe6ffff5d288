#!/bin/sh
# Time to solution of `rdem compact` (the paper's radial compaction, both phases) in one
# process on 1 and 2 threads and over 2 MPI ranks of 1 thread, side by side, REPEATS times
# each; the summaries are checked identical but for their wall times (the run over ranks is
# one process's bit for bit). Prints CSV: configuration,repeat,steps,wall_seconds,grain_steps_per_second
# Usage: sh bench/mpi/cli_over_ranks.sh [BUILD_DIR] [NP] [REPEATS]
set -eu
build=${1:-build}
np=${2:-1000}
repeats=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
args="compact --np $np --shape hexapod --alpha 1.5 --seed 1 --quiet"
echo "configuration,repeat,steps,wall_seconds,grain_steps_per_second"
field() { /usr/bin/python3 -c "import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
for r in $(seq "$repeats"); do
  for config in 1x1 1x2 2x1; do
    out="$work/${config}_$r"
    case $config in
      1x1) OMP_NUM_THREADS=1 "$build/rdem" $args --threads 1 --out "$out" ;;
      1x2) OMP_NUM_THREADS=2 "$build/rdem" $args --threads 2 --out "$out" ;;
      2x1) OMP_NUM_THREADS=1 mpirun -n 2 "$build/rdem" $args --threads 1 --out "$out" ;;
    esac
    echo "$config,$r,$(field "$out/summary.json" steps),$(field "$out/summary.json" wall_seconds),$(field "$out/summary.json" grain_steps_per_second)"
    grep -v 'wall_seconds\|grain_steps_per_second\|"threads"' "$out/summary.json" > "$out/physics"
    cmp -s "$out/physics" "$work/1x1_1/physics" || { echo "cli_over_ranks: $config differs from 1x1" >&2; exit 1; }
  done
done
