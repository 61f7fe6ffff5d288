// Faces of the convex hull of a small point set whose points are all hull vertices
// (Platonic solids, boxes). Brute force over point triples: fine for tens of points,
// used only when building shapes, never in a time step.
#pragma once

#include <vector>

#include "geometry/math.hpp"

namespace rdem {

/// Each face as a vertex loop, counter-clockwise seen from outside.
std::vector<std::vector<int>> convexHullFaces(const std::vector<Vec3>& points);

}  // namespace rdem
