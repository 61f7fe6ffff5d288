#!/bin/bash
# Per-step wall time of two rdem binaries on the same saved states, alternating, so that
# both see the same machine: each `rdem run STATE` is timed for 20 steps and for 20 + L,
# and the difference over L is the cost of a step (reading the state and the first list
# build cancel out). Pause other work on the machine first (kill -STOP), or the figures
# measure it too.
#   bench/side_by_side.sh BEFORE_BINARY AFTER_BINARY [STATE STEPS]...
#   e.g. bench/side_by_side.sh old/rdem build/rdem bench_cache/jammed_hexapods_a3_8385.toml 1000
# Environment: THREADS (default "1 2"), REPEATS (default 2).
set -euo pipefail
if [ $# -lt 4 ] || [ $(( ($# - 2) % 2 )) -ne 0 ]; then
  echo "usage: $0 BEFORE AFTER STATE STEPS [STATE STEPS ...]" >&2
  exit 2
fi
before=$1 after=$2
shift 2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
seconds() {  # binary state threads steps
  local start end
  start=$(date +%s.%N)
  OMP_NUM_THREADS=$3 "$1" run "$2" --threads "$3" --max-steps "$4" --quiet --out "$out/run" >/dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}
echo "repeat state threads binary ms_per_step"
for repeat in $(seq "${REPEATS:-2}"); do
  for threads in ${THREADS:-1 2}; do
    args=("$@")
    for ((k = 0; k < ${#args[@]}; k += 2)); do
      state=${args[k]} steps=${args[k + 1]}
      for binary in "$before" "$after"; do
        short=$(seconds "$binary" "$state" "$threads" 20)
        long=$(seconds "$binary" "$state" "$threads" $((steps + 20)))
        printf '%s %s %s %s %.3f\n' "$repeat" "$(basename "$state")" "$threads" "$binary" \
          "$(echo "($long - $short) * 1000 / $steps" | bc -l)"
      done
    done
  done
done
