#include "analysis/contact_counts.hpp"

namespace rdem {

ContactCounts countContacts(const Simulation& sim) {
  ContactCounts n;
  // Contacts within a cohesion's range that do not touch are not counted.
  for (const Contact& c : sim.grainContacts().contacts()) {
    if (c.geometry.overlap >= 0.0) continue;
    ++n.byKind[static_cast<int>(kindOf(c.geometry.type))];
    ++n.grainGrain;
    n.loaded += c.normalForce > 0.0;
  }
  for (const Contact& c : sim.boundaryContacts().contacts()) {
    if (c.geometry.overlap >= 0.0) continue;
    ++n.byKind[static_cast<int>(ContactKind::Wall)];
    ++n.grainWall;
    n.loaded += c.normalForce > 0.0;
  }
  return n;
}

}  // namespace rdem
