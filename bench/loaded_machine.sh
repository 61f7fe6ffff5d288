#!/bin/bash
# The threads' waiting on a shared machine: one capped compaction (1 000 hexapods alpha = 3,
# 4 000 steps, 2 threads) timed with each way of waiting OpenMP offers, on an idle machine
# and with 1 and 2 competing busy processes (`yes`, one per core taken), side by side in one
# run. Writes CSV rows to stdout: waiting,competitors,repeat,wall_s,user_s,sys_s.
# usage: bash bench/loaded_machine.sh RDEM [repeats] [waitings] > bench/results/<machine>/loaded_machine.csv
#   waitings: space-separated, each rdem (the binary's own choice), passive or spinN
#   (GOMP_SPINCOUNT = N); default "rdem spin300000 passive spin1000 spin10000".
# The binary's own default is the row "rdem"; "spin300000" is libgomp's built-in default
# (GOMP_SPINCOUNT = 300 000 when OMP_WAIT_POLICY is unset), forced by the environment.
set -euo pipefail
rdem=${1:?usage: loaded_machine.sh RDEM [repeats]}
repeats=${2:-2}
waitings=${3:-rdem spin300000 passive spin1000 spin10000}
out=$(mktemp -d)
trap 'rm -rf "$out"; kill $(jobs -p) 2>/dev/null || true' EXIT
echo "waiting,competitors,repeat,wall_s,user_s,sys_s"
for competitors in 0 1 2; do
  pids=()
  for ((c = 0; c < competitors; ++c)); do yes > /dev/null & pids+=($!); done
  sleep 0.5
  for ((r = 1; r <= repeats; ++r)); do
    for waiting in $waitings; do
      case $waiting in
        rdem) env=() ;;
        passive) env=(OMP_WAIT_POLICY=passive) ;;
        spin*) env=(GOMP_SPINCOUNT=${waiting#spin}) ;;
      esac
      times=$( { env "${env[@]}" /usr/bin/time -f "%e,%U,%S" "$rdem" compact --shape hexapod --alpha 3 --np 1000 \
        --max-steps 4000 --threads 2 --quiet --out "$out/c" > /dev/null; } 2>&1 | tail -1)
      echo "$waiting,$competitors,$r,$times"
    done
  done
  for p in "${pids[@]:-}"; do [ -n "$p" ] && kill "$p"; done
  wait 2>/dev/null || true
done
