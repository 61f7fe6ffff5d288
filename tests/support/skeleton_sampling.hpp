// Test support: brute-force geometry of posed skeletons, written independently of the
// narrow phase. Exact point-to-skeleton distance (vertices, clamped edges, faces by
// projection) and dense sampling of a skeleton with a known covering radius.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/math.hpp"
#include "geometry/shape.hpp"

namespace rdem::support {

struct PosedSkeleton {
  const Shape* shape;
  Quat orientation;
  Vec3 position;
  Vec3 world(int v) const { return position + orientation * shape->vertices[v]; }
};

inline double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 u = b - a;
  const double t = std::clamp((p - a).dot(u) / u.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * u)).norm();
}

/// Exact distance from a point to the skeleton (not counting the radius).
inline double pointSkeletonDistance(const Vec3& p, const PosedSkeleton& s) {
  double best = 1e300;
  for (int v = 0; v < s.shape->vertexCount(); ++v) best = std::min(best, (p - s.world(v)).norm());
  for (const auto& e : s.shape->edges) best = std::min(best, pointSegmentDistance(p, s.world(e[0]), s.world(e[1])));
  for (const Face& f : s.shape->faces) {
    const Vec3 n = s.orientation * f.normal;
    const Vec3 o = s.world(f.loop[0]);
    const double h = (p - o).dot(n);
    const Vec3 q = p - h * n;
    bool inside = true;
    for (size_t k = 0; k < f.loop.size(); ++k) {
      const Vec3 a = s.world(f.loop[k]), b = s.world(f.loop[(k + 1) % f.loop.size()]);
      if ((b - a).cross(q - a).dot(n) < 0.0) inside = false;
    }
    if (inside) best = std::min(best, std::abs(h));
  }
  return best;
}

/// Points covering the skeleton: every skeleton point is within `coveringRadius` of one.
inline std::vector<Vec3> sampleSkeleton(const PosedSkeleton& s, double spacing, double& coveringRadius) {
  std::vector<Vec3> pts;
  for (int v = 0; v < s.shape->vertexCount(); ++v) pts.push_back(s.world(v));
  for (const auto& e : s.shape->edges) {
    const Vec3 a = s.world(e[0]), b = s.world(e[1]);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 1; k < n; ++k) pts.push_back(a + (b - a) * (double(k) / n));
  }
  coveringRadius = 0.5 * spacing;
  for (const Face& f : s.shape->faces) {
    // Square grid in the face's plane, clipped to the polygon; with the boundary edges
    // sampled above, every face point is within spacing/sqrt(2) of a sample.
    const Vec3 n = s.orientation * f.normal;
    const Vec3 o = s.world(f.loop[0]);
    const Vec3 u = (s.world(f.loop[1]) - o).normalized();
    const Vec3 w = n.cross(u);
    double umin = 1e300, umax = -1e300, wmin = 1e300, wmax = -1e300;
    for (int id : f.loop) {
      const Vec3 d = s.world(id) - o;
      umin = std::min(umin, d.dot(u));
      umax = std::max(umax, d.dot(u));
      wmin = std::min(wmin, d.dot(w));
      wmax = std::max(wmax, d.dot(w));
    }
    for (double a = umin; a <= umax + 1e-12; a += spacing)
      for (double b = wmin; b <= wmax + 1e-12; b += spacing) {
        const Vec3 q = o + a * u + b * w;
        bool inside = true;
        for (size_t k = 0; k < f.loop.size(); ++k) {
          const Vec3 p0 = s.world(f.loop[k]), p1 = s.world(f.loop[(k + 1) % f.loop.size()]);
          if ((p1 - p0).cross(q - p0).dot(n) < 0.0) inside = false;
        }
        if (inside) pts.push_back(q);
      }
    coveringRadius = std::max(coveringRadius, spacing / std::sqrt(2.0));
  }
  return pts;
}

/// True when a segment pierces a face of the skeleton (the skeletons then cross).
inline bool segmentPiercesFaces(const Vec3& p0, const Vec3& p1, const PosedSkeleton& s) {
  for (const Face& f : s.shape->faces) {
    const Vec3 n = s.orientation * f.normal;
    const Vec3 o = s.world(f.loop[0]);
    const double h0 = (p0 - o).dot(n), h1 = (p1 - o).dot(n);
    if (h0 * h1 > 0.0 || h0 == h1) continue;
    const Vec3 q = p0 + (p1 - p0) * (h0 / (h0 - h1));
    bool inside = true;
    for (size_t k = 0; k < f.loop.size(); ++k) {
      const Vec3 a = s.world(f.loop[k]), b = s.world(f.loop[(k + 1) % f.loop.size()]);
      if ((b - a).cross(q - a).dot(n) < 0.0) inside = false;
    }
    if (inside) return true;
  }
  return false;
}

/// True when a point is inside a convex solid skeleton (all its faces' planes).
inline bool insideConvexSolid(const Vec3& p, const PosedSkeleton& s) {
  if (!s.shape->solid) return false;
  for (const Face& f : s.shape->faces)
    if ((p - s.world(f.loop[0])).dot(s.orientation * f.normal) > 0.0) return false;
  return true;
}

/// Skeletons that intersect or nest: no admissible contact state (overlap beyond R).
inline bool skeletonsInterpenetrate(const PosedSkeleton& a, const PosedSkeleton& b) {
  for (const auto& e : a.shape->edges)
    if (segmentPiercesFaces(a.world(e[0]), a.world(e[1]), b)) return true;
  for (const auto& e : b.shape->edges)
    if (segmentPiercesFaces(b.world(e[0]), b.world(e[1]), a)) return true;
  for (int v = 0; v < a.shape->vertexCount(); ++v)
    if (insideConvexSolid(a.world(v), b)) return true;
  for (int v = 0; v < b.shape->vertexCount(); ++v)
    if (insideConvexSolid(b.world(v), a)) return true;
  return false;
}

inline Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Quat q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q;
}

inline Vec3 randomUnitVector(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

}  // namespace rdem::support
