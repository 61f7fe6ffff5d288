#!/bin/bash
# A sweep on a Slurm cluster: one task of a job array per line of the plan that
# `rdem sweep --plan` wrote (each line a point's own `rdem compact ... --continue`).
#
#   rdem sweep --shape hexapod --alpha 1.5,3,5,9 --seeds 1,2,3 --np 8385 --threads 4 \
#       --checkpoint-every 20000 --out fig4 --plan fig4/plan.txt
#   sbatch --array=1-$(wc -l < fig4/plan.txt) --cpus-per-task=4 examples/cluster/sweep_array.sbatch fig4/plan.txt
#   # when every task has ended (squeue shows none):
#   rdem sweep --shape hexapod --alpha 1.5,3,5,9 --seeds 1,2,3 --np 8385 --threads 4 \
#       --checkpoint-every 20000 --out fig4 --collect
#
# A task that hits the time limit: Slurm sends SIGTERM 5 minutes before (--signal), rdem saves
# its point's checkpoint and exits; submitting the same array again resumes the interrupted
# points and skips the finished ones (a point's folder is locked while a task works in it, so a
# point given to two tasks runs once). Give --cpus-per-task the sweep's --threads.
#SBATCH --job-name=rdem-sweep
#SBATCH --ntasks=1
#SBATCH --time=24:00:00
#SBATCH --signal=TERM@300
#SBATCH --output=rdem-sweep-%A_%a.log
set -euo pipefail
plan=${1:?usage: sbatch --array=1-N sweep_array.sbatch PLAN}
task=${SLURM_ARRAY_TASK_ID:?not a task of a job array (sbatch --array=1-N)}
line=$(sed -n "${task}p" "$plan")
if [ -z "$line" ]; then
  echo "sweep_array.sbatch: $plan has no line $task" >&2
  exit 2
fi
# exec: the signal Slurm sends reaches rdem itself.
exec bash -c "exec $line"
