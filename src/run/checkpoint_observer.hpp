// Checkpoints as an observer: one every `every` steps (0: none), one when a run that took
// steps completes (unless this step's is written), and always one when a signal interrupts
// the run, so that `--resume` continues it. Before writing, every observer flushes its
// output (RunControl::flushOutputs), so that the files agree with the checkpoint's step.
// What a checkpoint holds besides the simulation (the command, its options, a stop
// criterion's window, the wall time so far) comes from the command's `make` function.
// A leg that another phase follows (a compaction's soft phase met its criterion) writes none
// when it completes (lastPhase() false): its last step is the next phase's first, whose
// checkpoints say so.
#pragma once

#include <functional>
#include <string>

#include "io/checkpoint.hpp"
#include "run/observer.hpp"

namespace rdem {

class CheckpointObserver final : public Observer {
 public:
  using Make = std::function<Checkpoint(const Simulation&)>;
  /// lastPhase(): at the run's completion, whether no other phase follows (none given: true).
  CheckpointObserver(std::string path, long every, Make make, std::function<bool()> lastPhase = {})
      : Observer(every > 0 ? Trigger::everySteps(every) : Trigger()),
        path_(std::move(path)),
        every_(every),
        make_(std::move(make)),
        lastPhase_(std::move(lastPhase)) {}

  /// The step at which the run is asked to stop is left to end().
  void observe(const Simulation& sim, RunControl& run) override {
    if (!run.stopping()) write(sim, run);
  }
  void end(const Simulation& sim, RunEnd how, RunControl& run) override {
    const bool completedWithSteps =
        how == RunEnd::Completed && every_ > 0 && sim.stepCount() > run.firstStep() && (!lastPhase_ || lastPhase_());
    if ((completedWithSteps && lastWritten_ != sim.stepCount()) || how == RunEnd::Interrupted) write(sim, run);
  }

 private:
  void write(const Simulation& sim, RunControl& run) {
    run.flushOutputs();
    writeCheckpoint(path_, make_(sim));
    lastWritten_ = sim.stepCount();
  }
  std::string path_;
  long every_;
  Make make_;
  std::function<bool()> lastPhase_;
  long lastWritten_ = -1;
};

}  // namespace rdem
