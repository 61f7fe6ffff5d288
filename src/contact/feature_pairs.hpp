// Sub-element candidates of a grain pair: every (vertex|edge|face, vertex|edge|face) pair of
// two posed R-shapes whose skeleton features come within R_i + R_j + range of each other,
// found with distance bounds only (no Voronoi rules). The narrow phase then examines only
// these. A list built with range s stays a superset of the touching feature pairs while
// every skeleton point of the two grains has moved less than s in total since the build
// (skeleton points are convex combinations of vertices, so the vertices' displacements
// bound them).
#pragma once

#include <cstdint>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

/// One sub-element pair; `type` and the feature ids read as in ContactGeometry.
struct FeaturePair {
  int featureI = -1;
  int featureJ = -1;
  ContactType type = ContactType::VertexVertex;
};

/// Append the candidates of grains a (i) and b (j), in the order the narrow phase reports
/// contacts: vertex-vertex, vertex-edge, edge-vertex, vertex-face, face-vertex, edge-edge.
/// When both are sticks (Shape::sticksOnly) the candidates are edge pairs only, each
/// standing for the edges and their end vertices.
void findFeaturePairs(const PosedShape& a, const PosedShape& b, double range, std::vector<FeaturePair>& out);

}  // namespace rdem
