// What a checkpoint of a case's run (`rdem run`, rdem.Simulation.save_checkpoint) keeps
// besides the simulation: the case as it was at the start, written whole (shapes included),
// and the options that shape the run; and the run's last step. Shared by the command line
// and the Python module, so that each resumes the other's checkpoints.
#pragma once

#include <string>

#include "io/checkpoint.hpp"
#include "simulation/case_description.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

struct RunCheckpointOptions {
  std::string caseFile;  ///< the case's file, for messages
  std::string caseText;  ///< the case at its start (io/state_writer.hpp formatState)
  long maxSteps = 0;
  long checkpointEvery = 0;
  double progressInterval = 5.0;
  int threads = 0;
  bool rockable = false;

  std::string toJson() const;
  /// Throws InputError(file, 0, "options", ...) when the saved options cannot be read.
  static RunCheckpointOptions fromJson(const std::string& json, const std::string& file);
};

/// The case of the checkpoint in `file` set up in `sim` and the saved state restored (the
/// case's own grains and insertions left out: the state has the grains). Throws InputError
/// (not a checkpoint of a run, or unreadable options) and std::invalid_argument (a state
/// that does not fit its case).
RunCheckpointOptions restoreRunCheckpoint(const std::string& file, const Checkpoint& checkpoint,
                                          CaseDescription& description, Simulation& sim);

/// The step at which the case's run is over: its duration counts from its start step.
long caseEndStep(const CaseDescription& description, double timeStep);

}  // namespace rdem
