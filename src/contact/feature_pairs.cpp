#include "contact/feature_pairs.hpp"

#include <cmath>

#include "geometry/closest_points.hpp"

namespace rdem {
namespace {

/// A vertex x can come within `reach` of face f only if it is within reach of the face's
/// plane and, in projection, of the face's bounding disc (centred on the loop's mean).
bool nearFace(const Vec3& x, const PosedShape& s, int f, double reach) {
  const Face& face = s.shape->faces[f];
  const Vec3& n = s.faceNormals[f];
  Vec3 centre = Vec3::Zero();
  for (int v : face.loop) centre += s.vertices[v];
  centre /= static_cast<double>(face.loop.size());
  double disc2 = 0.0;
  for (int v : face.loop) disc2 = std::max(disc2, (s.vertices[v] - centre).squaredNorm());
  const Vec3 d = x - centre;
  const double height = d.dot(n);
  if (std::abs(height) >= reach) return false;
  const double inPlane = (d - height * n).norm();
  return inPlane < std::sqrt(disc2) + reach;
}

}  // namespace

void findFeaturePairs(const PosedShape& a, const PosedShape& b, double range, std::vector<FeaturePair>& out) {
  const Shape& sa = *a.shape;
  const Shape& sb = *b.shape;
  const double reach = sa.radius + sb.radius + range, reach2 = reach * reach;
  const double skeletonA = sa.boundingRadius - sa.radius;
  const double skeletonB = sb.boundingRadius - sb.radius;
  if ((a.center - b.center).norm() >= skeletonA + skeletonB + reach) return;
  // A point farther than this from the other grain's centre cannot reach its skeleton.
  auto near = [&](const Vec3& x, const PosedShape& other, double otherSkeleton, double extra) {
    const double r = otherSkeleton + reach + extra;
    return (x - other.center).squaredNorm() < r * r;
  };
  auto edgeStart = [](const PosedShape& s, int e) -> const Vec3& { return s.vertices[s.shape->edges[e][0]]; };
  auto edgeVector = [](const PosedShape& s, int e) -> Vec3 {
    return s.vertices[s.shape->edges[e][1]] - s.vertices[s.shape->edges[e][0]];
  };

  // Two stick skeletons: the candidates are the pairs of edges within reach; the narrow
  // phase finds the one contact of each (narrow_phase.hpp), its vertices included.
  const bool sticks = sa.sticksOnly && sb.sticksOnly;
  for (int va = 0; va < sa.vertexCount() && !sticks; ++va) {
    if (!near(a.vertices[va], b, skeletonB, 0.0)) continue;
    for (int vb = 0; vb < sb.vertexCount(); ++vb)
      if ((a.vertices[va] - b.vertices[vb]).squaredNorm() < reach2) out.push_back({va, vb, ContactType::VertexVertex});
  }
  for (int va = 0; va < sa.vertexCount() && !sticks; ++va) {
    if (!near(a.vertices[va], b, skeletonB, 0.0)) continue;
    for (int eb = 0; eb < sb.edgeCount(); ++eb)
      if (pointSegmentDistanceSquared(a.vertices[va], edgeStart(b, eb), edgeVector(b, eb)) < reach2)
        out.push_back({va, eb, ContactType::VertexEdge});
  }
  for (int vb = 0; vb < sb.vertexCount() && !sticks; ++vb) {
    if (!near(b.vertices[vb], a, skeletonA, 0.0)) continue;
    for (int ea = 0; ea < sa.edgeCount(); ++ea)
      if (pointSegmentDistanceSquared(b.vertices[vb], edgeStart(a, ea), edgeVector(a, ea)) < reach2)
        out.push_back({ea, vb, ContactType::EdgeVertex});
  }
  for (int va = 0; va < sa.vertexCount() && sb.faceCount() > 0; ++va) {
    if (!near(a.vertices[va], b, skeletonB, 0.0)) continue;
    for (int fb = 0; fb < sb.faceCount(); ++fb)
      if (nearFace(a.vertices[va], b, fb, reach)) out.push_back({va, fb, ContactType::VertexFace});
  }
  for (int vb = 0; vb < sb.vertexCount() && sa.faceCount() > 0; ++vb) {
    if (!near(b.vertices[vb], a, skeletonA, 0.0)) continue;
    for (int fa = 0; fa < sa.faceCount(); ++fa)
      if (nearFace(b.vertices[vb], a, fa, reach)) out.push_back({fa, vb, ContactType::FaceVertex});
  }
  for (int ea = 0; ea < sa.edgeCount(); ++ea) {
    const Vec3& p0 = edgeStart(a, ea);
    const Vec3 u = edgeVector(a, ea);
    const double halfA = 0.5 * u.norm();
    if (!near(p0 + 0.5 * u, b, skeletonB, halfA)) continue;
    for (int eb = 0; eb < sb.edgeCount(); ++eb)
      if (segmentSegmentDistanceSquared(p0, u, edgeStart(b, eb), edgeVector(b, eb)) < reach2)
        out.push_back({ea, eb, ContactType::EdgeEdge});
  }
}

}  // namespace rdem
