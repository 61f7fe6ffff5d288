#include "contact/narrow_phase.hpp"

#include <cmath>

#include "geometry/closest_points.hpp"

namespace rdem {
namespace {

/// The pair being examined, with the roles of grain i (first) and j (second) fixed.
struct PairContext {
  const PosedShape& a;
  const PosedShape& b;
  double radiusA, radiusB, reach, reach2;
  std::vector<ContactGeometry>& out;

  /// Record a contact from the closest skeleton points on i and on j.
  void emit(ContactType type, int featureI, int featureJ, const Vec3& onJ, const Vec3& normal, double distance) {
    ContactGeometry c;
    c.type = type;
    c.featureI = featureI;
    c.featureJ = featureJ;
    c.overlap = distance - radiusA - radiusB;
    c.normal = normal;
    c.point = onJ + normal * (radiusB + 0.5 * c.overlap);
    out.push_back(c);
  }

  /// Unit vector from j to i for skeleton points that (almost) coincide: deep
  /// interpenetration, where only the centres still tell which way to push.
  Vec3 fallbackNormal() const {
    const Vec3 d = a.center - b.center;
    const double n = d.norm();
    return n > 0.0 ? Vec3(d / n) : Vec3(Vec3::UnitZ());
  }
};

const Vec3& otherEnd(const PosedShape& s, int edge, int vertex) {
  const auto& e = s.shape->edges[edge];
  return s.vertices[e[0] == vertex ? e[1] : e[0]];
}

/// Vertex-vertex, with the Voronoi conditions on both sides.
void vertexVertex(PairContext& ctx, int va, int vb) {
  const Vec3& x = ctx.a.vertices[va];
  const Vec3& y = ctx.b.vertices[vb];
  const Vec3 d = x - y;
  const double d2 = d.squaredNorm();
  if (d2 >= ctx.reach2) return;
  for (int e : ctx.b.shape->vertexEdges[vb])
    if (d.dot(otherEnd(ctx.b, e, vb) - y) > 0.0) return;  // x lies over an edge of j
  for (int e : ctx.a.shape->vertexEdges[va])
    if (d.dot(otherEnd(ctx.a, e, va) - x) < 0.0) return;  // y lies over an edge of i
  const double dist = std::sqrt(d2);
  ctx.emit(ContactType::VertexVertex, va, vb, y, dist > 0.0 ? Vec3(d / dist) : ctx.fallbackNormal(), dist);
}

/// Vertex `v` of shape P against edge `e` of shape Q. On success gives the closest point
/// on the edge and the squared distance.
bool vertexEdge(const PosedShape& P, int v, const PosedShape& Q, int e, double reach2, Vec3& onEdge, double& d2) {
  const Vec3& x = P.vertices[v];
  const Vec3& q0 = Q.vertices[Q.shape->edges[e][0]];
  const Vec3 u = Q.vertices[Q.shape->edges[e][1]] - q0;
  const double uu = u.squaredNorm();
  const double t = (x - q0).dot(u);
  if (t <= 0.0 || t >= uu) return false;  // the end vertices own this contact
  onEdge = q0 + u * (t / uu);
  const Vec3 d = x - onEdge;
  d2 = d.squaredNorm();
  if (d2 >= reach2) return false;
  for (const EdgeFace& ef : Q.shape->edgeFaces[e])
    if (d.dot(ef.inwardSign * Q.faceNormals[ef.face].cross(u)) > 0.0) return false;  // over the face
  for (int pe : P.shape->vertexEdges[v]) {
    const Vec3 w = otherEnd(P, pe, v) - x;
    if (w.cross(u).squaredNorm() <= kParallelSine * kParallelSine * w.squaredNorm() * uu) continue;
    if ((onEdge - x).dot(w) > 0.0) return false;  // the edge point lies over P's edge
  }
  return true;
}

/// Vertex `v` of P against face `f` of Q: signed height over the face's plane.
bool vertexFace(const PosedShape& P, int v, const PosedShape& Q, int f, double reach, double& height) {
  const Vec3& x = P.vertices[v];
  const Face& face = Q.shape->faces[f];
  const Vec3& n = Q.faceNormals[f];
  height = (x - Q.vertices[face.loop[0]]).dot(n);
  if (std::abs(height) >= reach) return false;
  const int count = static_cast<int>(face.loop.size());
  return insideConvexPolygon(x, n, count, [&](int k) -> const Vec3& { return Q.vertices[face.loop[k]]; });
}

}  // namespace

int findContacts(const PosedShape& a, const PosedShape& b, double range, std::vector<ContactGeometry>& out) {
  const size_t before = out.size();
  const Shape& sa = *a.shape;
  const Shape& sb = *b.shape;
  PairContext ctx{a, b, sa.radius, sb.radius, sa.radius + sb.radius + range, 0.0, out};
  ctx.reach2 = ctx.reach * ctx.reach;
  const double skeletonA = sa.boundingRadius - sa.radius;
  const double skeletonB = sb.boundingRadius - sb.radius;
  if ((a.center - b.center).norm() >= skeletonA + skeletonB + ctx.reach) return 0;

  // A vertex farther than this from the other grain's centre cannot reach its skeleton.
  auto nearOther = [&](const Vec3& x, const PosedShape& other, double otherSkeleton) {
    return (x - other.center).squaredNorm() < (otherSkeleton + ctx.reach) * (otherSkeleton + ctx.reach);
  };
  for (int va = 0; va < sa.vertexCount(); ++va) {
    if (!nearOther(a.vertices[va], b, skeletonB)) continue;
    for (int vb = 0; vb < sb.vertexCount(); ++vb) vertexVertex(ctx, va, vb);
  }
  Vec3 onEdge;
  double d2 = 0.0;
  for (int va = 0; va < sa.vertexCount(); ++va) {
    const Vec3& x = a.vertices[va];
    if (!nearOther(x, b, skeletonB)) continue;
    for (int eb = 0; eb < sb.edgeCount(); ++eb)
      if (vertexEdge(a, va, b, eb, ctx.reach2, onEdge, d2)) {
        const double dist = std::sqrt(d2);
        ctx.emit(ContactType::VertexEdge, va, eb, onEdge, dist > 0.0 ? Vec3((x - onEdge) / dist) : ctx.fallbackNormal(), dist);
      }
  }
  for (int vb = 0; vb < sb.vertexCount(); ++vb) {
    const Vec3& y = b.vertices[vb];
    if (!nearOther(y, a, skeletonA)) continue;
    for (int ea = 0; ea < sa.edgeCount(); ++ea)
      if (vertexEdge(b, vb, a, ea, ctx.reach2, onEdge, d2)) {
        const double dist = std::sqrt(d2);
        ctx.emit(ContactType::EdgeVertex, ea, vb, y, dist > 0.0 ? Vec3((onEdge - y) / dist) : ctx.fallbackNormal(), dist);
      }
  }
  double height = 0.0;
  for (int va = 0; va < sa.vertexCount() && sb.faceCount() > 0; ++va) {
    const Vec3& x = a.vertices[va];
    if (!nearOther(x, b, skeletonB)) continue;
    for (int fb = 0; fb < sb.faceCount(); ++fb)
      if (vertexFace(a, va, b, fb, ctx.reach, height)) {
        const Vec3& n = b.faceNormals[fb];
        const Vec3 normal = height > 0.0 ? n : height < 0.0 ? Vec3(-n) : ctx.fallbackNormal();
        ctx.emit(ContactType::VertexFace, va, fb, x - height * n, normal, std::abs(height));
      }
  }
  for (int vb = 0; vb < sb.vertexCount() && sa.faceCount() > 0; ++vb) {
    const Vec3& y = b.vertices[vb];
    if (!nearOther(y, a, skeletonA)) continue;
    for (int fa = 0; fa < sa.faceCount(); ++fa)
      if (vertexFace(b, vb, a, fa, ctx.reach, height)) {
        // height is measured from face fa (on i) to vertex y (on j); the normal points to i.
        const Vec3& n = a.faceNormals[fa];
        const Vec3 normal = height > 0.0 ? Vec3(-n) : height < 0.0 ? n : ctx.fallbackNormal();
        ctx.emit(ContactType::FaceVertex, fa, vb, y, normal, std::abs(height));
      }
  }
  for (int ea = 0; ea < sa.edgeCount(); ++ea) {
    const Vec3& p0 = a.vertices[sa.edges[ea][0]];
    const Vec3 u = a.vertices[sa.edges[ea][1]] - p0;
    const Vec3 midA = p0 + 0.5 * u;
    const double halfA = 0.5 * u.norm();
    if ((midA - b.center).norm() >= skeletonB + halfA + ctx.reach) continue;
    for (int eb = 0; eb < sb.edgeCount(); ++eb) {
      const Vec3& q0 = b.vertices[sb.edges[eb][0]];
      const Vec3 v = b.vertices[sb.edges[eb][1]] - q0;
      const double halfB = 0.5 * v.norm();
      if ((midA - (q0 + 0.5 * v)).norm() >= halfA + halfB + ctx.reach) continue;
      double s = 0.0, t = 0.0;
      if (!closestLineParameters(p0, u, q0, v, s, t)) continue;
      if (s <= 0.0 || s >= 1.0 || t <= 0.0 || t >= 1.0) continue;
      const Vec3 onA = p0 + s * u, onB = q0 + t * v;
      const Vec3 d = onA - onB;
      const double dd = d.squaredNorm();
      if (dd >= ctx.reach2) continue;
      const double dist = std::sqrt(dd);
      Vec3 normal;
      if (dist > 1e-12 * (halfA + halfB)) {
        normal = d / dist;
      } else {  // the skeletons cross: push along the common perpendicular, towards i
        normal = u.cross(v).normalized();
        if (normal.dot(a.center - b.center) < 0.0) normal = -normal;
      }
      ctx.emit(ContactType::EdgeEdge, ea, eb, onB, normal, dist);
    }
  }
  return static_cast<int>(out.size() - before);
}

}  // namespace rdem
