#include "run/run_loop.hpp"

#include "run/interrupt.hpp"

namespace rdem {

RunLoop::RunLoop(Simulation& sim, long lastStep)
    : sim_(sim), firstStep_(sim.stepCount()), lastStep_(lastStep), start_(std::chrono::steady_clock::now()) {}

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

void RunLoop::endAll(RunEnd how) {
  for (auto& o : observers_) o->end(sim_, how, *this);
}

RunOutcome RunLoop::run() {
  start_ = std::chrono::steady_clock::now();
  firstStep_ = sim_.stepCount();
  for (auto& o : observers_) o->begin(sim_, *this);
  RunOutcome outcome;
  while (sim_.stepCount() < lastStep_ && !stopRequested_) {
    try {
      sim_.step();
    } catch (const SimulationError&) {
      endAll(RunEnd::Failed);
      throw;
    }
    const long step = sim_.stepCount();
    const double elapsed = elapsedSeconds();
    for (auto& o : observers_)
      if (o->trigger().fires(step, elapsed)) o->observe(sim_, *this);
    if (stopRequested_ || step >= lastStep_) continue;
    if (const int signal = pendingInterrupt()) {
      outcome.end = RunEnd::Interrupted;
      outcome.signal = signal;
      break;
    }
  }
  outcome.stopReason = stopReason_;
  outcome.steps = sim_.stepCount() - firstStep_;
  endAll(outcome.end);
  return outcome;
}

}  // namespace rdem
