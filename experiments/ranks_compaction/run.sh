#!/bin/sh
# Periodic-cell compactions of 200 hexapods (alpha 1.5) for seeds 1..8, in one process and on
# 2 and 3 MPI ranks, and their Phi, Z, Zc in results.csv (summarised by summarise.py).
# Usage: sh experiments/ranks_compaction/run.sh [BUILD_DIR] [WORK_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
work=${2:-/tmp/rdem_ranks_compaction}
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
args="compact --periodic --np 200 --shape hexapod --alpha 1.5 --quiet"
mkdir -p "$work"
seeds="1 2 3 4 5 6 7 8"
# One process: two at a time on the two cores; over ranks: one run at a time.
parallel -j 2 "$build/rdem $args --seed {} --out $work/r1_s{}" ::: $seeds
for ranks in 2 3; do
  for seed in $seeds; do
    mpirun --oversubscribe -n $ranks "$build/rdem" $args --seed $seed --out "$work/r${ranks}_s$seed"
  done
done
{
  echo "ranks,seed,steps,phi,Z,Zc"
  for ranks in 1 2 3; do
    for seed in $seeds; do
      /usr/bin/python3 -c "import json, sys; s = json.load(open(sys.argv[1])); print(','.join(str(v) for v in [$ranks, $seed, s['steps'], s['phi'], s['Z'], s['Zc']]))" "$work/r${ranks}_s$seed/summary.json"
    done
  done
} > "$here/results.csv"
/usr/bin/python3 "$here/summarise.py" "$here/results.csv"
