// The cost of a step of a run over MPI ranks (distributed/): jammed hexapods (alpha = 3)
// from the cached 1 000-grain packing (bench/jammed_hexapods.hpp) tiled tx x ty x tz times,
// stepped on every rank of mpirun. Prints one CSV row (rank 0): ranks, threads per rank,
// grains, steps, wall seconds, grain-steps per second, the share of the step in stage 2c
// (the ranks' communication and hand-overs; the slowest rank's), hand-overs, and per rank
// the mean owned and ghost grains and the bytes a ghost refresh sends.
//   mpirun -n 2 ./build/bench_mpi_scaling 2 2 2 2000     (8 000 grains, 2 000 steps)
#include <mpi.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "distributed/distributed_simulation.hpp"
#include "jammed_hexapods.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (argc != 5) {
    if (rank == 0) std::fprintf(stderr, "usage: bench_mpi_scaling TX TY TZ STEPS\n");
    MPI_Finalize();
    return 2;
  }
  const int tx = std::atoi(argv[1]), ty = std::atoi(argv[2]), tz = std::atoi(argv[3]);
  const long steps = std::atol(argv[4]);
  // Rank 0 prepares the cache if it is missing; the others wait for it.
  if (rank == 0) rdem::bench::jammedHexapods(1000, RDEM_BENCH_CACHE);
  MPI_Barrier(MPI_COMM_WORLD);
  const rdem::CaseDescription c = rdem::bench::tiledJammedHexapods(1000, tx, ty, tz, RDEM_BENCH_CACHE);
  rdem::Simulation whole;
  rdem::setUpSimulation(c, whole);
  const int grains = whole.grains().size();
  rdem::DistributedSimulation run(MPI_COMM_WORLD, std::move(whole));
  run.initialize();
  for (int k = 0; k < 10; ++k) run.step();
  const double haloBefore = run.local().stageTimes().halo, totalBefore = run.local().stageTimes().total();
  const long handOversBefore = run.handOvers();
  MPI_Barrier(MPI_COMM_WORLD);
  const auto start = std::chrono::steady_clock::now();
  double owned = 0.0, ghosts = 0.0;
  for (long s = 0; s < steps; ++s) {
    run.step();
    owned += run.ownedCount();
    ghosts += run.ghostCount();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double haloShare = (run.local().stageTimes().halo - haloBefore) / (run.local().stageTimes().total() - totalBefore);
  MPI_Allreduce(MPI_IN_PLACE, &haloShare, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  double perRank[2] = {owned / steps, ghosts / steps};
  MPI_Allreduce(MPI_IN_PLACE, perRank, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  // A refresh sends 5 vectors of doubles per ghost (position, velocity, L, omega; q has 4).
  const double refreshBytes = perRank[1] / ranks * (4 * 3 + 4) * sizeof(double);
  if (rank == 0) {
    std::printf(
        "ranks,threads,grains,steps,seconds,grain_steps_per_s,halo_share,hand_overs,owned_per_rank,"
        "ghosts_per_rank,refresh_bytes_per_rank\n");
    std::printf("%d,%d,%d,%ld,%.3f,%.4g,%.4f,%ld,%.0f,%.0f,%.0f\n", ranks, omp_get_max_threads(), grains, steps,
                seconds, grains * static_cast<double>(steps) / seconds, haloShare, run.handOvers() - handOversBefore,
                perRank[0] / ranks, perRank[1] / ranks, refreshBytes);
  }
  MPI_Finalize();
  return 0;
}
