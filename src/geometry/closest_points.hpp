// Closest points between skeleton features (points, segments, convex polygons), the
// building blocks of the narrow phase. Inline: they run in the innermost contact loop.
// Algorithms after Ericson, Real-Time Collision Detection (2005), sections 5.1.2 and 5.1.9.
#pragma once

#include <algorithm>

#include "geometry/math.hpp"

namespace rdem {

/// Two directions are treated as parallel when the sine of their angle is below this:
/// the closest points of two such lines are then not unique (a line contact).
inline constexpr double kParallelSine = 1e-6;

/// Parameters (s on p0 + s*u, t on q0 + t*v) of the closest points of two infinite lines.
/// Returns false when the lines are parallel (|u x v| <= kParallelSine |u||v|).
inline bool closestLineParameters(const Vec3& p0, const Vec3& u, const Vec3& q0, const Vec3& v, double& s, double& t) {
  const Vec3 r = p0 - q0;
  const double a = u.squaredNorm(), e = v.squaredNorm(), b = u.dot(v);
  const double c = u.dot(r), f = v.dot(r);
  const double denom = a * e - b * b;  // = |u x v|^2
  if (denom <= kParallelSine * kParallelSine * a * e) return false;
  s = (b * f - c * e) / denom;
  t = (a * f - b * c) / denom;
  return true;
}

/// Squared distance from point x to the segment q0 + t*u, t in [0, 1] (u != 0).
inline double pointSegmentDistanceSquared(const Vec3& x, const Vec3& q0, const Vec3& u) {
  const double t = std::clamp((x - q0).dot(u) / u.squaredNorm(), 0.0, 1.0);
  return (x - (q0 + t * u)).squaredNorm();
}

/// Squared distance between the segments p0 + s*u and q0 + t*v, s, t in [0, 1], neither
/// degenerate (Ericson, section 5.1.9: clamp s, solve t, re-clamp s when t was clamped),
/// and the parameters s, t of the closest points.
inline double segmentSegmentClosestPoints(const Vec3& p0, const Vec3& u, const Vec3& q0, const Vec3& v, double& s,
                                          double& t) {
  const Vec3 r = p0 - q0;
  const double a = u.squaredNorm(), e = v.squaredNorm(), f = v.dot(r);
  const double c = u.dot(r), b = u.dot(v);
  const double denom = a * e - b * b;
  s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return ((p0 + s * u) - (q0 + t * v)).squaredNorm();
}

inline double segmentSegmentDistanceSquared(const Vec3& p0, const Vec3& u, const Vec3& q0, const Vec3& v) {
  double s = 0.0, t = 0.0;
  return segmentSegmentClosestPoints(p0, u, q0, v, s, t);
}

/// True when p lies strictly inside the convex polygon `loop` (counter-clockwise around
/// `normal`), judged in projection along the normal.
template <class VertexAt>
inline bool insideConvexPolygon(const Vec3& p, const Vec3& normal, int count, VertexAt vertexAt) {
  for (int k = 0; k < count; ++k) {
    const Vec3& a = vertexAt(k);
    const Vec3& b = vertexAt(k + 1 == count ? 0 : k + 1);
    if ((b - a).cross(p - a).dot(normal) <= 0.0) return false;
  }
  return true;
}

}  // namespace rdem
