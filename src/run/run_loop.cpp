#include "run/run_loop.hpp"

#include "run/interrupt.hpp"

namespace rdem {

RunLoop::RunLoop(Simulation& sim, long lastStep)
    : local_(std::make_unique<LocalSystem>(sim)),
      system_(*local_),
      firstStep_(sim.stepCount()),
      lastStep_(lastStep),
      start_(std::chrono::steady_clock::now()) {}

RunLoop::RunLoop(SteppedSystem& system, long lastStep)
    : system_(system), firstStep_(system.stepCount()), lastStep_(lastStep), start_(std::chrono::steady_clock::now()) {}

double RunLoop::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RunLoop::requestStop(const std::string& reason) {
  stopRequested_ = true;
  stopReason_ = reason;
}

void RunLoop::flushOutputs() {
  for (auto& o : observers_) o->flush();
}

void RunLoop::endAll(RunEnd how, const Simulation& view) {
  for (auto& o : observers_) o->end(view, how, *this);
}

bool RunLoop::anyObserverDue(long step) {
  const double elapsed = elapsedSeconds();
  acting_.assign(observers_.size(), 0);
  bool any = false;
  for (size_t k = 0; k < observers_.size(); ++k) {
    acting_[k] = observers_[k]->trigger().fires(step, elapsed) && observers_[k]->due(*this);
    any |= acting_[k] != 0;
  }
  return any;
}

RunOutcome RunLoop::run() {
  start_ = std::chrono::steady_clock::now();
  firstStep_ = system_.stepCount();
  const Simulation* view = &system_.view();
  for (auto& o : observers_) o->begin(*view, *this);
  RunOutcome outcome;
  while (system_.stepCount() < lastStep_ && !stopRequested_) {
    try {
      system_.step();
    } catch (const SimulationError&) {
      endAll(RunEnd::Failed, *view);  // the observers' last view: the failed state is not gathered
      throw;
    }
    const long step = system_.stepCount();
    if (system_.fromObservingProcess(system_.observes() && anyObserverDue(step))) {
      view = &system_.view();
      for (size_t k = 0; k < observers_.size(); ++k)
        if (acting_[k]) observers_[k]->observe(*view, *this);
    }
    const SteppedSystem::Decision agreed =
        system_.agree({stopRequested_, stopRequested_ || step >= lastStep_ ? 0 : pendingInterrupt()});
    stopRequested_ = agreed.stop;
    if (stopRequested_ || step >= lastStep_) continue;
    if (agreed.signal != 0) {
      outcome.end = RunEnd::Interrupted;
      outcome.signal = agreed.signal;
      break;
    }
  }
  outcome.stopReason = stopReason_;
  outcome.steps = system_.stepCount() - firstStep_;
  view = &system_.view();
  endAll(outcome.end, *view);
  return outcome;
}

}  // namespace rdem
