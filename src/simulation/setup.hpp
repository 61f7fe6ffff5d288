// Build a ready-to-run Simulation from a case description: shapes, material, walls,
// explicit grains, then the random insertions (reproducible from the case's seed).
#pragma once

#include "simulation/case_description.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// Throws SimulationError when a random insertion cannot place its grains (box too small).
void setUpSimulation(const CaseDescription& c, Simulation& sim);

}  // namespace rdem
