// Shared by the step benchmarks: set a case up, warm it, time the benchmark's steps and
// report grain-steps per second, contacts and Verlet pairs per grain, and the share of
// each stage of the step (Simulation's stage timers) over the timed steps only, and the
// force stage's time per contact and step.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>

#include "analysis/contact_counts.hpp"
#include "simulation/case_description.hpp"
#include "simulation/setup.hpp"

namespace rdem::bench {

/// Runs the benchmark loop on `c`; returns the simulation for case-specific counters.
inline void timeSteps(benchmark::State& state, const CaseDescription& c, Simulation& sim) {
  setUpSimulation(c, sim);
  sim.initialize();
  for (int k = 0; k < 20; ++k) sim.step();  // warm caches and the neighbour list
  const StageTimes before = sim.stageTimes();
  long steps = 0;
  for (auto _ : state) {
    sim.step();
    ++steps;
  }
  const StageTimes& after = sim.stageTimes();
  const double total = after.total() - before.total();
  const ContactCounts n = countContacts(sim);
  const double grains = sim.grains().size();
  state.counters["grain_steps_per_s"] = benchmark::Counter(grains * steps, benchmark::Counter::kIsRate);
  state.counters["contacts_per_grain"] = double(n.grainGrain + n.grainWall) / grains;
  state.counters["pairs_per_grain"] = double(sim.neighborPairs()) / grains;
  state.counters["broad_%"] = 100.0 * (after.broadPhase - before.broadPhase) / total;
  state.counters["narrow_%"] = 100.0 * (after.narrowPhase - before.narrowPhase) / total;
  state.counters["forces_%"] = 100.0 * (after.forces - before.forces) / total;
  state.counters["force_ns_per_contact"] =
      1e9 * (after.forces - before.forces) / (double(steps) * double(std::max(1L, n.grainGrain + n.grainWall)));
  state.counters["integrate_%"] = 100.0 * (after.integration - before.integration + after.pose - before.pose) / total;
}

}  // namespace rdem::bench
