// A DistributedSimulation as what the run loop steps (run/stepped_system.hpp), so that a
// command runs on MPI ranks with its own observers: every rank steps its part of the system,
// and rank 0 runs the observers on `mirror`, a whole Simulation restored (on every rank) from
// the state gathered from every rank at each step at which some observer acts. The observers thus read
// what one process would hold at that step (bit for bit without periodic axes, README "Across
// MPI ranks"), and write what one process writes.
#pragma once

#include <mpi.h>

#include "distributed/distributed_simulation.hpp"
#include "run/stepped_system.hpp"

namespace rdem {

class DistributedRun final : public SteppedSystem {
 public:
  /// Collective. `whole`: the system, alike on every rank of `comm` (initialised, or restored
  /// from a checkpoint); `mirror`: the Simulation view() restores the whole system into (set
  /// up as `whole`, kept alive by the caller), which rank 0's observers read. Throws as
  /// DistributedSimulation.
  DistributedRun(MPI_Comm comm, Simulation& mirror, Simulation whole);

  void step() override { distributed_.step(); }
  long stepCount() const override { return distributed_.local().stepCount(); }
  bool observes() const override { return distributed_.rank() == 0; }
  bool fromObservingProcess(bool yes) override;
  const Simulation& view() override;
  Decision agree(Decision mine) override;

  DistributedSimulation& distributed() { return distributed_; }

 private:
  DistributedSimulation distributed_;
  Simulation& mirror_;
  long viewStep_ = -1;  ///< the step the mirror holds
};

}  // namespace rdem
