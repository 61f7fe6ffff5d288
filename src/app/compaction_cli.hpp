// A compaction's options on the command line, shared by `rdem compact` and `rdem sweep`, with
// their defaults shown by --help; run/compaction_options.hpp checks them.
#pragma once

#include <CLI/CLI.hpp>

#include "run/compaction_options.hpp"

namespace rdem {

/// withAlphaList: --alpha takes a comma-separated list and --seeds appears (sweep).
void addCompactionOptions(CLI::App& command, CompactionOptions& options, bool withAlphaList);

}  // namespace rdem
