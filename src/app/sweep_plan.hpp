// rdem sweep --plan FILE: the sweep as one shell command per point, for a scheduler to run
// (GNU parallel: `parallel -j 4 < FILE`; a Slurm job array: line $SLURM_ARRAY_TASK_ID, see
// examples/cluster/). Each line is the point's own `rdem compact ... --continue`: into its
// own folder, checkpointed, resumed from its checkpoint when run again, skipped when done;
// `rdem sweep ... --collect` then gathers sweep.csv and the figure.
#pragma once

#include <string>
#include <vector>

#include "run/compaction_options.hpp"

namespace rdem {

/// The arguments after `rdem compact` that run `point` (one point's options, as a sweep
/// saves them): the options that differ from the defaults, with alpha, seed, the folder and
/// the checkpoint cadence always given, then --continue. Checked by parsing them back:
/// throws std::logic_error when they would not give the same options.
std::vector<std::string> compactArguments(const CompactionOptions& point);

/// One line per point: `RDEM compact ARGS`, each argument quoted for the shell where it
/// needs it. checkpointEvery: the points' cadence (the sweep's --checkpoint-every, or 10 000
/// when it is 0, so that every point can be resumed).
std::string sweepPlan(const std::string& rdem, const std::vector<CompactionOptions>& points, long checkpointEvery);

/// The running rdem binary's absolute path (/proc/self/exe), for the plan's lines.
std::string thisExecutable();

}  // namespace rdem
