// Space order for grains: the permutation that lists points along the Morton (Z-order)
// curve of a 1024^3 grid over their bounding box (G. M. Morton, 1966; Ericson, Real-Time
// Collision Detection, 7.6.3). Points close in space then tend to be close in the list, so
// the pair loop finds a grain's partners near it in memory. Ties keep the input order, so
// the permutation is a deterministic function of the points.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/math.hpp"

namespace rdem {

/// The 30-bit Morton code of x in the grid of `cellSize` cells whose corner is `lowCorner`
/// (coordinates clamped to the grid's 1024 cells per axis).
std::uint32_t mortonCode(const Vec3& x, const Vec3& lowCorner, double cellSize);

/// order[k] is the index of the k-th point along the curve.
std::vector<int> mortonOrder(const std::vector<Vec3>& points);

}  // namespace rdem
