// Cost of one time step against the number of grains: jammed hexapods (alpha = 3) from
// the cached 1 000-grain packing tiled 1, 8, 64, 250 and 1 000 times (10^6 grains: about
// 5 GB), plus the directly prepared
// 8 385-grain packing (the paper's Np; prepared on first use, which takes minutes). Reports grain-steps per second and
// the resident memory per grain (peak RSS of the process / N: run one size per process for it).
//   for n in 1000 8000 8385 64000 250000 1000000; do
//     ./build/bench_scaling --benchmark_filter="/$n/" --benchmark_counters_tabular=true; done
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "jammed_hexapods.hpp"

namespace {

void BM_ScalingStep(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  rdem::CaseDescription c;
  if (count == 8385) {
    c = rdem::readCaseFile(rdem::bench::jammedHexapods(8385, RDEM_BENCH_CACHE));
  } else {
    const int tiles = count / 1000;
    const int nx = tiles == 250 ? 5 : static_cast<int>(std::lround(std::cbrt(tiles)));
    const int nz = tiles / (nx * nx);
    c = rdem::bench::tiledJammedHexapods(1000, nx, nx, nz, RDEM_BENCH_CACHE);
  }
  rdem::Simulation sim;
  rdem::setUpSimulation(c, sim);
  sim.initialize();
  for (int k = 0; k < 10; ++k) sim.step();
  const rdem::StageTimes before = sim.stageTimes();
  long steps = 0;
  for (auto _ : state) {
    sim.step();
    ++steps;
  }
  const rdem::StageTimes& after = sim.stageTimes();
  const double total = after.total() - before.total();
  state.counters["narrow_%"] = 100.0 * (after.narrowPhase - before.narrowPhase) / total;
  state.counters["forces_%"] = 100.0 * (after.forces - before.forces) / total;
  state.counters["integrate_%"] = 100.0 * (after.integration - before.integration + after.pose - before.pose) / total;
  state.counters["broad_%"] = 100.0 * (after.broadPhase - before.broadPhase) / total;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["grains"] = sim.grains().size();
  state.counters["grain_steps_per_s"] =
      benchmark::Counter(double(sim.grains().size()) * steps, benchmark::Counter::kIsRate);
  state.counters["contacts_per_grain"] = double(sim.grainContacts().size()) / sim.grains().size();
  state.counters["candidates_per_grain"] = double(sim.featurePairs()) / sim.grains().size();
  state.counters["pairs_per_grain"] = double(sim.neighborPairs()) / sim.grains().size();
  state.counters["peak_rss_bytes_per_grain"] = 1024.0 * usage.ru_maxrss / sim.grains().size();
}

}  // namespace

// A fixed, short run per size: the tiled packings relax at their seams (where walls held
// them), so they are timed over their first 40 steps, while they still hold about as
// many contacts per grain as the prepared ones (reported).
BENCHMARK(BM_ScalingStep)->Arg(1000)->Iterations(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalingStep)->Arg(8000)->Arg(8385)->Arg(64000)->Arg(250000)->Iterations(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScalingStep)->Arg(1000000)->Iterations(10)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
