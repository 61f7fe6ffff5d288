// Cost of one time step of 8 385 jammed frictionless spheres (LAMMPS case (b)) and the
// share of each stage. The state is an rdem state file: by default
// bench_cache/jammed_spheres_8385.toml, the final state of
//   rdem compact --shape sphere --np 8385 --seed 1 --max-steps 40000 --out DIR
// copied there (DIR/state.toml), or the file named by RDEM_SPHERE_STATE. Two paths, side
// by side: the forces per Verlet pair (rdem's default for these spheres) and through the
// contact records, as other shapes take (Simulation::allowForcesPerPair(false)).
//   ./build/bench_spheres --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "io/case_reader.hpp"
#include "timed_steps.hpp"

namespace {

void jammedSphereSteps(benchmark::State& state, bool perPair) {
  const char* override = std::getenv("RDEM_SPHERE_STATE");
  const std::string path = override ? override : RDEM_BENCH_CACHE "/jammed_spheres_8385.toml";
  rdem::CaseDescription c;
  try {
    c = rdem::readCaseFile(path);
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("cannot read the sphere state: ") + e.what()).c_str());
    return;
  }
  rdem::Simulation sim;
  sim.allowForcesPerPair(perPair);
  rdem::bench::timeSteps(state, c, sim);
}

void BM_JammedSphereStep(benchmark::State& state) { jammedSphereSteps(state, true); }
void BM_JammedSphereStepThroughRecords(benchmark::State& state) { jammedSphereSteps(state, false); }

}  // namespace

BENCHMARK(BM_JammedSphereStep)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_JammedSphereStepThroughRecords)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_MAIN();
