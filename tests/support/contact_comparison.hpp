// Shared by the tests that compare two narrow-phase results: bitwise equality of contact
// lists, and the gap of two posed grains (their smallest skeleton distance minus R_a + R_b).
#pragma once

#include <algorithm>
#include <vector>

#include "contact/narrow_phase.hpp"

namespace rdem::support {

/// Same contacts in the same order, every field bit for bit (blend weights included).
inline bool identicalContacts(const std::vector<ContactGeometry>& a, const std::vector<ContactGeometry>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].type != b[k].type || a[k].featureI != b[k].featureI || a[k].featureJ != b[k].featureJ ||
        a[k].overlap != b[k].overlap || a[k].normal != b[k].normal || a[k].point != b[k].point ||
        a[k].weight != b[k].weight)
      return false;
  return true;
}

/// Smallest skeleton distance minus R_a + R_b of grains 0 and 1 of `posed` (every local
/// minimum is reported with a large range).
inline double gapOfFirstTwo(const PosedShapeCache& posed) {
  std::vector<ContactGeometry> all;
  findContacts(posed.view(0), posed.view(1), 1e6, all);
  double smallest = 1e300;
  for (const ContactGeometry& c : all) smallest = std::min(smallest, c.overlap);
  return smallest;
}

}  // namespace rdem::support
