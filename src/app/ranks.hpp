// The processes a command runs on: one, or the ranks of an MPI launch (`mpirun -n N rdem run
// CASE`). MPI starts only when a launcher started rdem (its environment says so), so a plain
// `rdem ...` never touches it. Over ranks, rank 0 alone prints and writes; the others' standard
// streams are silenced, save for the diagnostic of a failure they see. Two implementations:
// app/ranks_mpi.cpp (built with MPI) and app/ranks_single.cpp (one process).
#pragma once

#include <memory>
#include <string>

#include "run/stepped_system.hpp"

namespace rdem {

/// For main's lifetime: MPI started (and rank 0 made the one that prints) when an MPI
/// launcher started this process, finalised at the end.
class RankSession {
 public:
  RankSession(int& argc, char**& argv);
  ~RankSession();
  RankSession(const RankSession&) = delete;
  RankSession& operator=(const RankSession&) = delete;
};

/// 1 and 0 outside an MPI launch.
int rankCount();
int thisRank();

/// Collective: the largest of the ranks' values (an exit code every rank then returns).
int largestOverRanks(int value);

/// Collective: what the run loop steps. On one rank, `sim` itself; over ranks, the whole
/// system `sim` holds (alike on every rank, initialised or restored) split over them, and
/// `sim` rank 0's view of it. Throws std::invalid_argument for what a run over ranks does
/// not support (distributed/distributed_simulation.hpp), alike on every rank.
std::unique_ptr<SteppedSystem> steppedSystemOf(Simulation& sim);

/// After a failure that this rank saw and the others may not: prints `message` on this
/// rank's standard error and, over ranks, ends every rank with `exitCode` (MPI_Abort).
/// Returns `exitCode` on one rank.
int endEveryRank(int exitCode, const std::string& message);

}  // namespace rdem
