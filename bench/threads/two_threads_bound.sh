#!/bin/bash
# What bounds rdem on two threads: (1) the cost of an OpenMP region and of a barrier
# (omp_region_cost.cpp, compiled here), (2) the sphere step of bench_spheres on one thread
# alone, on one thread each in two processes at once (does the machine give two cores?), and
# on two threads. Prints CSV rows.
# Usage: bash bench/threads/two_threads_bound.sh [BUILD=build-native] [STATE=bench_cache/jammed_spheres_8385.toml]
set -euo pipefail
build=${1:-build-native}
state=$(realpath "${2:-bench_cache/jammed_spheres_8385.toml}")
here=$(dirname "$0")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
g++ -O2 -fopenmp "$here/omp_region_cost.cpp" -o "$scratch/omp_region_cost"
echo "threads,loop,us_per_region,us_per_barrier"
for t in 1 2; do OMP_NUM_THREADS=$t "$scratch/omp_region_cost"; done
step() {  # ms per step of bench_spheres on $1 threads
  RDEM_SPHERE_STATE=$state OMP_NUM_THREADS=$1 "$build/bench_spheres" --benchmark_filter='BM_JammedSphereStep/' \
    --benchmark_min_time=3 2>/dev/null | awk '/^BM_/ {print $2}'
}
echo "case,ms_per_step"
echo "one thread alone,$(step 1)"
step 1 > "$scratch/a" & step 1 > "$scratch/b" & wait
echo "one thread in each of two processes at once,$(cat "$scratch/a") and $(cat "$scratch/b")"
echo "two threads,$(step 2)"
