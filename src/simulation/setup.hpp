// Build a ready-to-run Simulation from a case description: shapes, material, walls,
// explicit grains, then the random insertions (reproducible from the case's seed).
#pragma once

#include <optional>
#include <string>

#include "simulation/case_description.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// A case that cannot be set up as given, blamed on a key of one of its tables
/// ("insert[0].count") at the line where the case gives that table (0 when not known).
struct CaseSetUpError : SimulationError {
  CaseSetUpError(std::string key, int line, const std::string& why)
      : SimulationError(why), key(std::move(key)), line(line) {}
  std::string key;
  int line;
};

/// Why `grains` grains would not fit in this machine's memory (a running grain takes about
/// 5 kB: BENCHMARKS.md, "Scale", 4.8 kB per hexapod with its contacts and lists), or nothing.
std::optional<std::string> memoryShortfall(double grains);

/// Throws CaseSetUpError when a random insertion cannot place its grains (region too small)
/// or would need more memory than the machine has.
void setUpSimulation(const CaseDescription& c, Simulation& sim);

}  // namespace rdem
