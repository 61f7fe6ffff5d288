// A region of space: an axis-aligned box [boxMin, boxMax], or the ball of `radius` about
// `center` when radius > 0. Where random insertion places grains (simulation/random_insertion),
// where an inlet pours them and where an outlet takes them away (boundary/inlet, boundary/outlet).
#pragma once

#include "geometry/math.hpp"

namespace rdem {

struct Region {
  Vec3 boxMin = Vec3::Zero(), boxMax = Vec3::Zero();
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
  bool isBall() const { return radius > 0.0; }
  /// Whether x lies inside (boundary included).
  bool contains(const Vec3& x) const {
    if (isBall()) return (x - center).squaredNorm() <= radius * radius;
    return (x.array() >= boxMin.array()).all() && (x.array() <= boxMax.array()).all();
  }
  /// The smallest axis-aligned box holding the region.
  Vec3 lowerCorner() const { return isBall() ? Vec3(center - Vec3::Constant(radius)) : boxMin; }
  Vec3 upperCorner() const { return isBall() ? Vec3(center + Vec3::Constant(radius)) : boxMax; }
};

}  // namespace rdem
