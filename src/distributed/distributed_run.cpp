#include "distributed/distributed_run.hpp"

namespace rdem {

DistributedRun::DistributedRun(MPI_Comm comm, Simulation& mirror, Simulation whole)
    : distributed_(comm, std::move(whole), Decomposition::balanced()), mirror_(mirror) {
  distributed_.initialize();
  viewStep_ = mirror_.stepCount();  // the mirror is the whole system as given
}

bool DistributedRun::fromObservingProcess(bool yes) {
  int answer = yes ? 1 : 0;
  MPI_Bcast(&answer, 1, MPI_INT, 0, distributed_.communicator());
  return answer != 0;
}

const Simulation& DistributedRun::view() {
  if (viewStep_ == stepCount()) return mirror_;  // alike on every rank: no collective skipped by one
  mirror_.restore(distributed_.restartState());
  viewStep_ = stepCount();
  return mirror_;
}

SteppedSystem::Decision DistributedRun::agree(Decision mine) {
  int wishes[2] = {mine.stop ? 1 : 0, mine.signal};
  MPI_Allreduce(MPI_IN_PLACE, wishes, 2, MPI_INT, MPI_MAX, distributed_.communicator());
  return {wishes[0] != 0, wishes[1]};
}

}  // namespace rdem
