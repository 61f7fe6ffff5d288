#!/bin/bash
# Time to solution (issue 4, item 4): do the compaction defaults change the packing?
# Runs small compactions with the defaults, with dt halved and doubled, the membrane mass
# doubled and the stop criterion ten times tighter, over several seeds, two at a time, then
# prints one table (bench/time_to_solution_table.py). The figures are in BENCHMARKS.md.
# One phase each (--stiffen 1): the defaults compared are those of the compaction itself.
#
#   [JOBS=2] bash bench/time_to_solution.sh [RDEM] [OUT] [NP]   (defaults: build/rdem, tts, 300)
set -euo pipefail
rdem=${1:-build/rdem}
out=${2:-tts}
np=${3:-300}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"

jobs=()
for seed in 1 2 3 4 5; do
  jobs+=("hexapod 3 $seed default")
  jobs+=("hexapod 3 $seed half_dt --dt-fraction 0.04")
done
jobs+=("hexapod 3 1 double_dt --dt-fraction 0.16")
jobs+=("hexapod 3 1 double_M --membrane-mass 0.2")
jobs+=("hexapod 3 1 tight_stop --ke-ratio 1e-5")
# Pentagons have faces: their automatic step is t_col/25, so "default" is given explicitly.
for seed in 1 2 3; do
  jobs+=("hexapod 9 $seed default")
  jobs+=("hexapod 9 $seed stiff4000 --stiffness-level 4000")
  jobs+=("pentagon 2 $seed default --dt-fraction 0.08")
  jobs+=("pentagon 2 $seed half_dt --dt-fraction 0.04")
done

printf '%s\n' "${jobs[@]}" | xargs -P "${JOBS:-2}" -L 1 sh -c '
  shape=$0; alpha=$1; seed=$2; variant=$3; shift 3
  dir="'"$out"'/${shape}_a${alpha}_${variant}_s${seed}"
  [ -f "$dir/summary.json" ] && exit 0
  "'"$rdem"'" compact --shape "$shape" --alpha "$alpha" --np '"$np"' --seed "$seed" \
      --max-steps 300000 --stiffen 1 --quiet --out "$dir" "$@" || true'

python3 "$here/time_to_solution_table.py" "$out"
