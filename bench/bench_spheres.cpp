// Cost of one time step of 8 385 jammed frictionless spheres (LAMMPS case (b)) and the
// share of each stage. The state is an rdem state file: by default
// bench_cache/jammed_spheres_8385.toml, the final state of
//   rdem compact --shape sphere --np 8385 --seed 1 --max-steps 40000 --out DIR
// copied there (DIR/state.toml), or the file named by RDEM_SPHERE_STATE.
//   ./build/bench_spheres --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "analysis/contact_counts.hpp"
#include "io/case_reader.hpp"
#include "simulation/setup.hpp"

namespace {

void BM_JammedSphereStep(benchmark::State& state) {
  const char* override = std::getenv("RDEM_SPHERE_STATE");
  const std::string path = override ? override : "bench_cache/jammed_spheres_8385.toml";
  rdem::CaseDescription c;
  try {
    c = rdem::readCaseFile(path);
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("cannot read the sphere state: ") + e.what()).c_str());
    return;
  }
  rdem::Simulation sim;
  rdem::setUpSimulation(c, sim);
  sim.initialize();
  for (int k = 0; k < 20; ++k) sim.step();  // warm caches and the neighbour list
  const rdem::StageTimes before = sim.stageTimes();
  long steps = 0;
  for (auto _ : state) {
    sim.step();
    ++steps;
  }
  const rdem::StageTimes& after = sim.stageTimes();
  const double total = after.total() - before.total();
  const rdem::ContactCounts n = rdem::countContacts(sim);
  const double grains = sim.grains().size();
  state.counters["grain_steps_per_s"] = benchmark::Counter(grains * steps, benchmark::Counter::kIsRate);
  state.counters["contacts_per_grain"] = double(n.grainGrain + n.grainWall) / grains;
  state.counters["pairs_per_grain"] = double(sim.neighborPairs()) / grains;
  state.counters["broad_%"] = 100.0 * (after.broadPhase - before.broadPhase) / total;
  state.counters["narrow_%"] = 100.0 * (after.narrowPhase - before.narrowPhase) / total;
  state.counters["forces_%"] = 100.0 * (after.forces - before.forces) / total;
  state.counters["integrate_%"] = 100.0 * (after.integration - before.integration + after.pose - before.pose) / total;
}

}  // namespace

BENCHMARK(BM_JammedSphereStep)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_MAIN();
