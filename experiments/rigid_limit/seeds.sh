#!/usr/bin/env bash
# Issue 24, the rigid limit over seeds: `rdem compact`'s stiffening phase (the default,
# --stiffen 10 after the soft phase at k_n/(p d) = 1e3) against a run at 1e4 from the start
# (--stiffen 1), on 1 000 hexapods alpha = 1.5, for each seed given. Writes OUT/table.csv.
# usage: bash experiments/rigid_limit/seeds.sh RDEM OUT "1 2 3" [threads]
set -euo pipefail
rdem=$1 out=$2 seeds=$3 threads=${4:-2}
mkdir -p "$out"
common="--shape hexapod --alpha 1.5 --np 1000 --threads $threads --quiet"
for seed in $seeds; do
  [ -f "$out/stiffened_s$seed/summary.json" ] || "$rdem" compact $common --seed "$seed" --out "$out/stiffened_s$seed" > /dev/null
  [ -f "$out/stiff_s$seed/summary.json" ] || "$rdem" compact $common --seed "$seed" --stiffness-level 1e4 --stiffen 1 --out "$out/stiff_s$seed" > /dev/null
done
/usr/bin/python3 - "$out" $seeds <<'PY'
import json, sys, pathlib
out, seeds = pathlib.Path(sys.argv[1]), sys.argv[2:]
rows = ["seed,steps_soft,Zc_soft,phi_core_soft,steps_stiffened,Zc_stiffened,phi_core_stiffened,isostaticity_stiffened,"
        "steps_stiff,Zc_stiff,phi_core_stiff,isostaticity_stiff,wall_stiffened,wall_stiff"]
for seed in seeds:
    a = json.loads((out / f"stiffened_s{seed}" / "summary.json").read_text())
    b = json.loads((out / f"stiff_s{seed}" / "summary.json").read_text())
    rows.append(f"{seed},{a['steps_soft']},{a['Zc_soft']:.4f},{a['phi_core_soft']:.4f},{a['steps']},{a['Zc']:.4f},"
                f"{a['phi_core']:.4f},{a['isostaticity']:.4f},{b['steps']},{b['Zc']:.4f},{b['phi_core']:.4f},"
                f"{b['isostaticity']:.4f},{a['wall_seconds']:.1f},{b['wall_seconds']:.1f}")
(out / "table.csv").write_text("\n".join(rows) + "\n")
print("\n".join(rows))
PY
