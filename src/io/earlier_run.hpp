// An output folder holds one run: before a run that is not resumed writes into a folder, the
// results an earlier run of the same command left there are removed (README, "Output files":
// a new time series must never stand beside an old final state), and a folder holding the
// results of the other command (a compaction's summary beside a run's final state) is
// refused, so that nothing of another kind of run is lost or mixed.
#pragma once

#include <string>

namespace rdem {

/// `command` is "run" or "compact". Returns whether anything was removed. Throws InputError
/// (key `--out`) when the folder holds another command's results, std::runtime_error when
/// a file cannot be removed.
bool clearEarlierRun(const std::string& directory, const std::string& command);

}  // namespace rdem
