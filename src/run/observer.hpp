// What watches a run and writes or decides something from it: the time series, VTK frames,
// checkpoints, the progress line, a stop criterion, an end-of-run analysis (HOOMD-blue's
// Analyzer, Jolt's PhysicsStepListener). The run loop (run/run_loop.hpp) calls, in the order
// the observers were added: begin() before the first step, observe() after every step at
// which the observer's trigger fires (and it is due), end() once when the loop stops. An observer reads the
// simulation and never changes its state, so the trajectory does not depend on which
// observers run; it may ask the loop to stop (a stop criterion) through RunControl.
#pragma once

#include <string>

#include "run/trigger.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// How a run ended: its last step was taken (or an observer asked it to stop), a signal
/// interrupted it (the observers save what lets it resume), or the simulation failed.
enum class RunEnd { Completed, Interrupted, Failed };

/// What an observer may ask of the loop and know of the run.
class RunControl {
 public:
  virtual ~RunControl() = default;
  /// Stop after this step (a Completed end); `reason` is reported.
  virtual void requestStop(const std::string& reason) = 0;
  /// Whether an observer asked to stop after this step.
  virtual bool stopping() const = 0;
  /// Push every observer's buffered output to its files (before a checkpoint, so that a
  /// resumed run finds the files as they were at its step).
  virtual void flushOutputs() = 0;
  /// First step of this leg (the step the run started or resumed from) and the last one.
  virtual long firstStep() const = 0;
  virtual long lastStep() const = 0;
  /// Wall time since the loop started this leg.
  virtual double elapsedSeconds() const = 0;
};

class Observer {
 public:
  explicit Observer(Trigger trigger = Trigger()) : trigger_(std::move(trigger)) {}
  virtual ~Observer() = default;
  Trigger& trigger() { return trigger_; }

  virtual void begin(const Simulation&, RunControl&) {}
  /// Asked when the trigger fired: whether observe() has anything to do now (the progress
  /// line: once its interval has passed). A run over ranks gathers the whole system only
  /// for the steps at which some observer is due.
  virtual bool due(const RunControl&) const { return true; }
  virtual void observe(const Simulation& sim, RunControl& run) = 0;
  virtual void flush() {}
  virtual void end(const Simulation&, RunEnd, RunControl&) {}

 private:
  Trigger trigger_;
};

}  // namespace rdem
