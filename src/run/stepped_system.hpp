// What a run loop steps (run/run_loop.hpp), and the Simulation its observers read: one
// process's Simulation (LocalSystem), or one system over MPI ranks whose rank 0 sees it whole
// whenever its observers act (distributed/distributed_run.hpp). Over ranks every process
// runs the same loop; the calls marked collective come at the same steps on every process,
// and what they agree on (observe now; stop, on an observer's request or a signal) holds for all.
#pragma once

#include "simulation/simulation.hpp"

namespace rdem {

class SteppedSystem {
 public:
  /// What ends a run after a step, as a process sees it and as the processes agreed.
  struct Decision {
    bool stop = false;  ///< an observer asked to stop (only the observing process has observers)
    int signal = 0;     ///< a SIGINT/SIGTERM received (0: none); agreed: the largest
  };
  virtual ~SteppedSystem() = default;
  /// Collective: one step of the whole system.
  virtual void step() = 0;
  virtual long stepCount() const = 0;
  /// Whether this process runs the observers (one of the processes does).
  virtual bool observes() const = 0;
  /// Collective: a yes or no of the observing process, on every process (whether the
  /// observers act after this step; whether a compaction's phase ended the run).
  virtual bool fromObservingProcess(bool yes) = 0;
  /// Collective: the whole system as of this step, for the observers (on every process).
  virtual const Simulation& view() = 0;
  /// Collective, after each step and its observers: stop if any process would.
  virtual Decision agree(Decision mine) = 0;
};

/// One process's Simulation: every call is the Simulation's own.
class LocalSystem final : public SteppedSystem {
 public:
  explicit LocalSystem(Simulation& sim) : sim_(sim) {}
  void step() override { sim_.step(); }
  long stepCount() const override { return sim_.stepCount(); }
  bool observes() const override { return true; }
  bool fromObservingProcess(bool yes) override { return yes; }
  const Simulation& view() override { return sim_; }
  Decision agree(Decision mine) override { return mine; }

 private:
  Simulation& sim_;
};

}  // namespace rdem
