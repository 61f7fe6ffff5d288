// The state of a simulation written as a case file that `rdem run` reads back: the same
// [simulation] (start_time and start_step set to now), [material], every shape as an
// explicit skeleton in its principal frame with its mass data, the walls where they are
// now, and every grain with its position, orientation, velocity and angular velocity.
// Numbers are written with 17 significant digits, so that reading gives the same doubles.
// Not yet saved: contact histories (tangential springs) — a run continued from this
// state restarts its springs from zero.
#pragma once

#include <string>

#include "simulation/case_description.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// `original` supplies the settings that are not part of the simulation's state
/// (duration, seed, output).
std::string formatState(const Simulation& sim, const CaseDescription& original);
void writeState(const std::string& path, const Simulation& sim, const CaseDescription& original);

}  // namespace rdem
