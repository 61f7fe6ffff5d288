"""Phi, Z, Zc of the periodic compactions of run.sh: the seed-to-seed scatter in one process
(mean and standard deviation over the seeds), and how far the same seed lands on 2 and 3 ranks
(the mean and largest |difference| from one process, in units of that standard deviation)."""
import csv
import statistics
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
by = {(int(r["ranks"]), int(r["seed"])): r for r in rows}
seeds = sorted({s for _, s in by})
for key in ["phi", "Z", "Zc"]:
    one = [float(by[(1, s)][key]) for s in seeds]
    sd = statistics.stdev(one)
    line = f"{key}: 1 process {statistics.mean(one):.4f} +- {sd:.4f} (sd over {len(seeds)} seeds)"
    for ranks in (2, 3):
        d = [abs(float(by[(ranks, s)][key]) - float(by[(1, s)][key])) for s in seeds]
        mean_r = statistics.mean(float(by[(ranks, s)][key]) for s in seeds)
        line += f"; {ranks} ranks mean {mean_r:.4f}, |diff| mean {statistics.mean(d) / sd:.2f} sd, max {max(d) / sd:.2f} sd"
    print(line)
