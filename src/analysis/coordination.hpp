// Connectivity of a packing (paper, section 4.2): the coordination number Z (neighbours
// touching with at least one force-carrying contact) and the contact coordination number
// Zc of eq. 8, where a face-face contact counts three and a face-edge contact two
// (analysis/contact_classification).
// Rattlers: a grain that carries no force. Rule: a grain held by fewer than four
// force-carrying contact constraints (f_n > 0, counted as in eq. 8, boundary contacts
// included) cannot balance non-zero unilateral forces in 3-D (they must positively span
// space), so it is a rattler; its contacts are then discounted from its neighbours and the
// rule is applied again until nothing changes. (Torque balance of a non-spherical grain
// may need more; the rule only removes grains that certainly carry no load.)
// Z and Zc are means over the non-rattler grains whose centres lie in the core ball (away
// from the membrane, whose grains miss the neighbours beyond the wall); the same eq. 8 over
// all grains (N_p in the denominator, as the paper writes it) is reported beside them.
#pragma once

#include "geometry/shape.hpp"

#include <array>

#include "analysis/contact_classification.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// The rigid motions of a grain that the normal forces of frictionless contacts can resist
/// (the f of isostaticity): every contact normal of an R-shape passes through the closest
/// point of its skeleton, so a point skeleton (a sphere) resists no rotation: 3; a skeleton
/// on one line (a spherocylinder) cannot be turned about that line: 5; any other: 6.
int frictionlessDegreesOfFreedom(const Shape& shape);

struct Coordination {
  double Z = 0.0, Zc = 0.0;                    ///< core, non-rattlers
  long coreGrains = 0;                         ///< grains the core means are taken over
  double ZAllGrains = 0.0, ZcAllGrains = 0.0;  ///< 2 N_pairs / N_p and eq. 8 over all grains
  long simple = 0, doubles = 0, triples = 0;   ///< N_s, N_d, N_t between grains (all grains)
  /// Isostaticity: (sum of eq. 8 weights of the non-rattlers' grain contacts + their
  /// boundary contacts) / (sum of f over the non-rattlers), f = frictionlessDegreesOfFreedom.
  /// A frictionless rigid packing is isostatic: 1 (boundary contacts count as constraints,
  /// as grain contacts do, so a small sample is not biased by its wall).
  double constraintsPerDegreeOfFreedom = 0.0;
  long rattlers = 0;
  double rattlerFraction = 0.0;
  /// Force-carrying elementary contacts between grains by kind (ContactKind order).
  std::array<long, 4> contactsByKind{};
  long boundaryContacts = 0;
  double meanOverlap = 0.0, maxOverlap = 0.0;  ///< |delta_n| over force-carrying grain contacts
  /// The same over the contacts whose two grains have their centres in the core ball. The
  /// layer on the membrane carries the curved wall's hoop force, so its rim contacts are
  /// the deepest of the packing; these say whether the bulk is effectively rigid.
  double meanOverlapCore = 0.0, maxOverlapCore = 0.0;
};

/// coreRadius <= 0: the core means are those of all grains. A contact carries force when its
/// normal force exceeds forceThreshold (0: any push; a larger one leaves out the weakest).
Coordination measureCoordination(const Simulation& sim, const Vec3& center, double coreRadius,
                                 const ClassificationTolerances& tolerances = {}, double forceThreshold = 0.0);

}  // namespace rdem
