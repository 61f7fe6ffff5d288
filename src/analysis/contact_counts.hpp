// Counts of the elementary contacts by kind (paper, Figure 1b): vertex-vertex,
// vertex-edge, vertex-face, edge-edge between grains, and grain-wall contacts.
#pragma once

#include <array>

#include "contact/contact_geometry.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

struct ContactCounts {
  std::array<long, kContactKindCount> byKind{};  ///< indexed by ContactKind
  long grainGrain = 0;
  long grainWall = 0;
  /// Contacts that carry a force (f_n > 0); the clamp leaves some touching without force.
  long loaded = 0;
  long of(ContactKind k) const { return byKind[static_cast<int>(k)]; }
};

ContactCounts countContacts(const Simulation& sim);

}  // namespace rdem
