// The points of a sweep (one compaction per aspect ratio and seed, each in its own folder
// DIR/<shape>_a<alpha>_s<seed>/) and DIR/sweep.csv: shared by `rdem sweep` and rdem.sweep in
// Python. A point whose summary.json exists is read, not rerun; one interrupted after a
// checkpoint goes on from it, so a sweep run again resumes where it stopped.
#pragma once

#include <string>
#include <vector>

#include "run/compaction_options.hpp"

namespace rdem {

/// "<shape>_a<alpha>_s<seed>": the folder of one point.
std::string sweepPointName(const std::string& shape, double alpha, std::uint64_t seed);

/// One validated run per alpha (options.alphas) and seed (options.seeds), in that order, each
/// into its folder under options.outDirectory. Throws InputError before any work.
std::vector<CompactionRun> sweepPoints(const CompactionOptions& options);

/// The run, continued from DIR/checkpoint.bin when there is one with the same physics
/// (InputError when its physics differs). `log` is called with "running DIR" or "resuming DIR".
CompactionSummary runOrResumeCompaction(const CompactionRun& run, void (*log)(const std::string&) = nullptr);

/// The point's summary: read when the point is done (DIR/summary.json exists: "DIR already
/// done, skipped"), else runOrResumeCompaction.
CompactionSummary runSweepPoint(const CompactionRun& run, void (*log)(const std::string&) = nullptr);

/// The summaries of points run elsewhere (a plan's lines, rdem sweep --plan), each checked as
/// runSweepPoint checks a finished one. Throws InputError (key --collect) naming the points
/// that have no summary.json yet, before reading any.
std::vector<CompactionSummary> collectSweepPoints(const std::vector<CompactionRun>& runs);

/// DIR/sweep.csv with one row per summary (io/compaction_summary.hpp), written atomically;
/// returns its path.
std::string writeSweepTable(const std::string& directory, const std::vector<CompactionSummary>& rows);

}  // namespace rdem
