#include "analysis/contact_counts.hpp"

namespace rdem {

ContactCounts countContacts(const Simulation& sim) {
  ContactCounts n;
  for (const Contact& c : sim.grainContacts().contacts()) {
    ++n.byKind[static_cast<int>(kindOf(c.geometry.type))];
    ++n.grainGrain;
    n.loaded += c.normalForce > 0.0;
  }
  for (const Contact& c : sim.boundaryContacts().contacts()) {
    ++n.byKind[static_cast<int>(ContactKind::Wall)];
    ++n.grainWall;
    n.loaded += c.normalForce > 0.0;
  }
  return n;
}

}  // namespace rdem
