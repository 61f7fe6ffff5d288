// Checkpoints as an observer: one every `every` steps (0: none), one when a run that took
// steps completes (unless this step's is written), and always one when a signal interrupts
// the run, so that `--resume` continues it. Before writing, every observer flushes its
// output (RunControl::flushOutputs), so that the files agree with the checkpoint's step.
// What a checkpoint holds besides the simulation (the command, its options, a stop
// criterion's window, the wall time so far) comes from the command's `make` function.
#pragma once

#include <functional>
#include <string>

#include "io/checkpoint.hpp"
#include "run/observer.hpp"

namespace rdem {

class CheckpointObserver final : public Observer {
 public:
  using Make = std::function<Checkpoint(const Simulation&)>;
  CheckpointObserver(std::string path, long every, Make make)
      : Observer(every > 0 ? Trigger::everySteps(every) : Trigger()),
        path_(std::move(path)),
        every_(every),
        make_(std::move(make)) {}

  void observe(const Simulation& sim, RunControl& run) override { write(sim, run); }
  void end(const Simulation& sim, RunEnd how, RunControl& run) override {
    const bool completedWithSteps = how == RunEnd::Completed && every_ > 0 && sim.stepCount() > run.firstStep();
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
  long lastWritten_ = -1;
};

}  // namespace rdem
