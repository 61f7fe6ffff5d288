// Cost of one time step for jammed hexapods (alpha = 3) at N = 1 000 and 10 000:
// grain-steps per second and the share of time in each stage of the step. The second
// argument 1 stores the grains in Morton (Z-curve) order of their positions instead of
// the order the packing was made in, to measure what space order would gain (memory
// locality of the partner grains in the pair loop).
//   ./build/bench_step --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "analysis/contact_counts.hpp"
#include "geometry/morton_order.hpp"
#include "jammed_hexapods.hpp"
#include "timed_steps.hpp"

namespace {

void sortInSpace(std::vector<rdem::GrainPlacement>& grains) {
  std::vector<rdem::Vec3> positions;
  for (const auto& g : grains) positions.push_back(g.position);
  std::vector<rdem::GrainPlacement> sorted;
  for (int k : rdem::mortonOrder(positions)) sorted.push_back(grains[k]);
  grains.swap(sorted);
}

void BM_JammedHexapodStep(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const std::string path = rdem::bench::jammedHexapods(count, RDEM_BENCH_CACHE);
  rdem::CaseDescription c = rdem::readCaseFile(path);
  if (state.range(1) == 1) sortInSpace(c.grains);
  rdem::Simulation sim;
  rdem::bench::timeSteps(state, c, sim);
  state.counters["feature_pairs_per_grain"] = double(sim.featurePairs()) / count;
  state.counters["rebuilds"] = double(sim.neighborListBuilds());
}

}  // namespace

BENCHMARK(BM_JammedHexapodStep)
    ->ArgsProduct({{1000, 10000}, {0, 1}})
    ->ArgNames({"N", "space_order"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK_MAIN();
