// The sub-commands of the rdem command line, each registered on the CLI11 app and run
// after parsing. Exit codes: 0 success, 1 the simulation failed (blow-up), 2 bad input
// (then nothing has been written).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "run/thread_limit.hpp"  // kMaxThreads

namespace rdem {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitSimulationFailed = 1;
inline constexpr int kExitBadInput = 2;

/// A sub-command and the action to run when it was the one given.
struct Command {
  CLI::App* command;
  std::function<int()> run;
  bool overRanks = false;  ///< runs on the ranks of an MPI launch (app/ranks.hpp)
};

Command addRunCommand(CLI::App& app);
Command addShapeInfoCommand(CLI::App& app);
Command addCompactCommand(CLI::App& app);
Command addSweepCommand(CLI::App& app);
Command addExportRockableCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);

}  // namespace rdem
