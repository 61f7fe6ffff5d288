// The one run loop: steps a Simulation (or a SteppedSystem: one system over MPI ranks) to a last
// step and calls its observers (run/observer.hpp) after each step, in the order they were added.
// It stops when the last step is taken, when an observer asks (a stop criterion), or at a
// SIGINT/SIGTERM (run/interrupt.hpp: polled after each step that is not the last; over ranks,
// a signal any rank received stops every rank after the same step). Every command that runs a
// simulation chooses its observers and calls run(); see ARCHITECTURE.md, "The run loop".
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "run/observer.hpp"
#include "run/stepped_system.hpp"

namespace rdem {

struct RunOutcome {
  RunEnd end = RunEnd::Completed;
  int signal = 0;          ///< the signal of an Interrupted end
  std::string stopReason;  ///< why an observer stopped the run; empty when the last step was reached
  long steps = 0;          ///< steps taken by this leg
};

class RunLoop final : public RunControl {
 public:
  /// lastStep: the step count at which the run is over (the loop takes no step when the
  /// simulation is already there).
  RunLoop(Simulation& sim, long lastStep);
  /// A system over ranks: every process runs the loop; only the observing one (system.observes())
  /// is given observers, which read system.view().
  RunLoop(SteppedSystem& system, long lastStep);

  /// Adds an observer (owned by the loop) and returns it.
  template <class O, class... Args>
  O& add(Args&&... args) {
    auto owned = std::make_unique<O>(std::forward<Args>(args)...);
    O& observer = *owned;
    observers_.push_back(std::move(owned));
    return observer;
  }

  /// Runs the leg. A SimulationError from a step propagates after every observer's
  /// end(Failed); an exception from an observer propagates as it is.
  RunOutcome run();

  void requestStop(const std::string& reason) override;
  bool stopping() const override { return stopRequested_; }
  void flushOutputs() override;
  long firstStep() const override { return firstStep_; }
  long lastStep() const override { return lastStep_; }
  double elapsedSeconds() const override;

 private:
  void endAll(RunEnd how, const Simulation& view);
  /// Whether some observer acts after `step`; asks each trigger once and remembers which fire.
  bool anyObserverDue(long step);
  std::unique_ptr<LocalSystem> local_;  ///< the system of a one-process loop
  SteppedSystem& system_;
  std::vector<char> acting_;  ///< per observer: its trigger fired at this step and it is due
  long firstStep_, lastStep_;
  std::chrono::steady_clock::time_point start_;
  std::vector<std::unique_ptr<Observer>> observers_;
  bool stopRequested_ = false;
  std::string stopReason_;
};

}  // namespace rdem
