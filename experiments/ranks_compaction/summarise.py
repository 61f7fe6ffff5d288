"""Phi, Z, Zc of the periodic compactions of run.sh, per rank count: the mean and the
seed-to-seed standard deviation over the seeds, and how far the mean on 2 and 3 ranks lies
from one process's, in standard errors of that difference (Welch: sqrt(s1^2/n + s2^2/n)).
In a periodic cell a run over ranks differs from one process at rounding level, then as
another seed would (README "Across MPI ranks"): the same seed on N ranks is a new draw of the
same distribution, so |t| should stay within about 2. Also the mean |difference| of a seed's
value from its one-process value, against the 1.13 sd that two independent draws give
(sqrt(2) sd x sqrt(2/pi))."""
import csv
import math
import statistics
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
by = {(int(r["ranks"]), int(r["seed"])): r for r in rows}
seeds = sorted({s for _, s in by})
n = len(seeds)
for key in ["phi", "Z", "Zc"]:
    values = {ranks: [float(by[(ranks, s)][key]) for s in seeds] for ranks in (1, 2, 3)}
    one = values[1]
    line = f"{key}: 1 process {statistics.mean(one):.4f} sd {statistics.stdev(one):.4f}"
    for ranks in (2, 3):
        v = values[ranks]
        se = math.sqrt((statistics.variance(one) + statistics.variance(v)) / n)
        t = (statistics.mean(v) - statistics.mean(one)) / se
        same_seed = statistics.mean(abs(a - b) for a, b in zip(v, one)) / statistics.stdev(one)
        line += (f"; {ranks} ranks {statistics.mean(v):.4f} sd {statistics.stdev(v):.4f}, t {t:+.2f},"
                 f" same seed |diff| {same_seed:.2f} sd")
    print(f"{line}  ({n} seeds)")
