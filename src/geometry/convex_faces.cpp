#include "geometry/convex_faces.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace rdem {

std::vector<std::vector<int>> convexHullFaces(const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  double scale = 0.0;
  for (const Vec3& p : points) scale = std::max(scale, p.norm());
  const double tol = 1e-9 * std::max(scale, 1e-300);
  std::set<std::vector<int>> seen;
  std::vector<std::vector<int>> faces;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        Vec3 normal = (points[b] - points[a]).cross(points[c] - points[a]);
        if (normal.norm() <= tol * tol) continue;
        normal.normalize();
        const double offset = normal.dot(points[a]);
        int above = 0, below = 0;
        std::vector<int> onPlane;
        for (int k = 0; k < n; ++k) {
          const double h = normal.dot(points[k]) - offset;
          if (h > tol)
            ++above;
          else if (h < -tol)
            ++below;
          else
            onPlane.push_back(k);
        }
        if (above && below) continue;
        if (above) normal = -normal;  // outward
        if (!seen.insert(onPlane).second) continue;
        // Order the loop counter-clockwise around the outward normal.
        Vec3 centroid = Vec3::Zero();
        for (int k : onPlane) centroid += points[k];
        centroid /= static_cast<double>(onPlane.size());
        const Vec3 u = (points[onPlane[0]] - centroid).normalized();
        const Vec3 w = normal.cross(u);
        std::sort(onPlane.begin(), onPlane.end(), [&](int p, int q) {
          const Vec3 dp = points[p] - centroid, dq = points[q] - centroid;
          return std::atan2(dp.dot(w), dp.dot(u)) < std::atan2(dq.dot(w), dq.dot(u));
        });
        faces.push_back(onPlane);
      }
  return faces;
}

}  // namespace rdem
