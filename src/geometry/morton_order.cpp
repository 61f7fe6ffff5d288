#include "geometry/morton_order.hpp"

#include <algorithm>
#include <utility>

namespace rdem {

std::uint32_t mortonCode(const Vec3& x, const Vec3& lowCorner, double cellSize) {
  std::uint32_t code = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double cell = cellSize > 0.0 ? (x[axis] - lowCorner[axis]) / cellSize : 0.0;
    const auto q = static_cast<std::uint32_t>(std::clamp(cell, 0.0, 1023.0));
    for (int bit = 0; bit < 10; ++bit) code |= ((q >> bit) & 1u) << (3 * bit + axis);
  }
  return code;
}

std::vector<int> mortonOrder(const std::vector<Vec3>& points) {
  std::vector<int> order(points.size());
  if (points.empty()) return order;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double cell = (hi - lo).maxCoeff() / 1024.0;
  std::vector<std::pair<std::uint32_t, int>> keyed(points.size());
  for (size_t k = 0; k < points.size(); ++k) keyed[k] = {mortonCode(points[k], lo, cell), static_cast<int>(k)};
  std::sort(keyed.begin(), keyed.end());
  for (size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace rdem
