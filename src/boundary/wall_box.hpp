// The box that axis-aligned plane walls (fixed, moving or servo) close around the grains:
// along each axis, the nearest wall facing +e and the nearest facing -e; along a periodic
// cell's periodic axis, one period of the cell (walls are not expected there). It is the volume of
// the grains' average stress (analysis/stress_fabric) and gives a stress-controlled servo
// wall its face area (boundary/servo_wall).
#pragma once

#include <vector>

#include "boundary/boundary.hpp"

namespace rdem {

struct WallBox {
  Vec3 low = Vec3::Constant(-INFINITY);  ///< per axis: the highest wall point facing +e
  Vec3 high = Vec3::Constant(INFINITY);  ///< per axis: the lowest wall point facing -e

  bool bounds(int axis) const;
  /// high - low along each bounded axis, 0 along the others.
  Vec3 extent() const;
  /// The product of the extents; 0 unless all three axes are bounded.
  double volume() const;
};

/// The box of the walls among `boundaries` whose normal is exactly a coordinate axis, and of
/// the periodic cell's periods.
WallBox wallBoxOf(const std::vector<Boundary>& boundaries);

}  // namespace rdem
