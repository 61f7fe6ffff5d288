// app/ranks.hpp with MPI (Debian's OpenMPI): a launch is recognised by the variables its
// launcher sets (OpenMPI's mpirun, PMI and PMIx launchers such as Slurm's srun).
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <streambuf>

#include "app/ranks.hpp"
#include "distributed/distributed_run.hpp"

namespace rdem {
namespace {

bool launchedByMpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

/// A stream buffer that drops what it is given: the standard streams of ranks other than 0.
struct Discard : std::streambuf {
  int overflow(int c) override { return c; }
};

bool started = false;
int ranks = 1, rank = 0;
Discard discard;
std::streambuf *savedOut = nullptr, *savedErr = nullptr;

}  // namespace

RankSession::RankSession(int& argc, char**& argv) {
  if (!launchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);  // MPI from the main thread only
  started = true;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {
    savedOut = std::cout.rdbuf(&discard);
    savedErr = std::cerr.rdbuf(&discard);
  }
}

RankSession::~RankSession() {
  if (savedOut) std::cout.rdbuf(savedOut);
  if (savedErr) std::cerr.rdbuf(savedErr);
  if (started) MPI_Finalize();
}

int rankCount() { return ranks; }
int thisRank() { return rank; }

int largestOverRanks(int value) {
  if (ranks > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return value;
}

std::unique_ptr<SteppedSystem> steppedSystemOf(Simulation& sim) {
  if (ranks == 1) return std::make_unique<LocalSystem>(sim);
  return std::make_unique<DistributedRun>(MPI_COMM_WORLD, sim, Simulation(sim));
}

int endEveryRank(int exitCode, const std::string& message) {
  std::fprintf(stderr, "%s%s\n", ranks > 1 ? ("[rank " + std::to_string(rank) + "] ").c_str() : "", message.c_str());
  std::fflush(stderr);
  if (ranks > 1) MPI_Abort(MPI_COMM_WORLD, exitCode);
  return exitCode;
}

}  // namespace rdem
