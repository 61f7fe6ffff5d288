#include "contact/narrow_phase.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "contact/contact_weight.hpp"
#include "geometry/closest_points.hpp"

namespace rdem {
namespace {

/// The pair being examined, with the roles of grain i (first) and j (second) fixed. Every
/// rule returns its candidate's clearance: how much farther apart than reach its features
/// are (a lower bound), 0 when they are within reach (CandidateSkips).
struct PairContext {
  const PosedShape& a;
  const PosedShape& b;
  double radiusA, radiusB, reach, reach2;
  double blendWidth;  // contact/handover_blend.hpp; 0: ContactHandover::paper, no blend
  std::vector<ContactGeometry>& out;
  CandidateSkips* skips = nullptr;
  const FeaturePair* firstCandidate = nullptr;
  // Kept off every clearance: far more than the rounding of the rules' distances and of
  // the travel (1e-16 of the coordinates), far less than a skin.
  double skipMargin = 0.0;

  bool blends() const { return blendWidth > 0.0; }

  /// Clearance of features at squared distance d2.
  double clearance(double d2) const { return d2 >= reach2 ? std::sqrt(d2) - reach : 0.0; }

  /// Record a contact from the closest skeleton points on i and on j.
  void emit(ContactType type, int featureI, int featureJ, const Vec3& onJ, const Vec3& normal, double distance,
            double weight = 1.0) {
    out.push_back(contactFrom(type, featureI, featureJ, onJ, normal, distance, radiusA, radiusB, weight));
  }

  Vec3 fallbackNormal() const { return centreNormal(a.center, b.center); }

  /// Edge ea of i as p0 + s u and edge eb of j as q0 + t v, s, t in [0, 1].
  struct Segments {
    Vec3 p0, u, q0, v;
  };
  Segments segments(int ea, int eb) const {
    const auto& edgeA = a.shape->edges[ea];
    const auto& edgeB = b.shape->edges[eb];
    return {a.vertices[edgeA[0]], a.vertices[edgeA[1]] - a.vertices[edgeA[0]], b.vertices[edgeB[0]],
            b.vertices[edgeB[1]] - b.vertices[edgeB[0]]};
  }
};

/// Vertex-vertex, with the Voronoi conditions on both sides.
double vertexVertex(PairContext& ctx, int va, int vb) {
  const Vec3& x = ctx.a.vertices[va];
  const Vec3& y = ctx.b.vertices[vb];
  const Vec3 d = x - y;
  const double d2 = d.squaredNorm();
  if (d2 >= ctx.reach2) return ctx.clearance(d2);
  bool blended = false;  // a condition fails on a blended handover: weigh instead of rejecting
  for (int e : ctx.b.shape->vertexEdges[vb])
    if (d.dot(otherEnd(ctx.b, e, vb) - y) > 0.0) {  // x lies over an edge of j
      if (!ctx.blends() || !blendedVertexEdge(*ctx.a.shape, va, *ctx.b.shape, e)) return 0.0;
      blended = true;
    }
  for (int e : ctx.a.shape->vertexEdges[va])
    if (d.dot(otherEnd(ctx.a, e, va) - x) < 0.0) {  // y lies over an edge of i
      if (!ctx.blends() || !blendedVertexEdge(*ctx.b.shape, vb, *ctx.a.shape, e)) return 0.0;
      blended = true;
    }
  double weight = 1.0;
  if (blended) {
    weight = vertexVertexWeight(ctx.a, va, ctx.b, vb, ctx.blendWidth, nullptr);
    if (!(weight > 0.0)) return 0.0;
  }
  const double dist = std::sqrt(d2);
  ctx.emit(ContactType::VertexVertex, va, vb, y, dist > 0.0 ? Vec3(d / dist) : ctx.fallbackNormal(), dist, weight);
  return 0.0;
}

/// Vertex `v` of shape P against edge `e` of shape Q. On success gives the closest point
/// on the edge, the squared distance and the blend weight (handover_blend.hpp: on blended
/// pairs the face and edge conditions are soft, over a band of `width`). On failure `d2`
/// is the squared distance from the vertex to the edge segment, or 0.
bool vertexEdge(const PosedShape& P, int v, const PosedShape& Q, int e, double reach2, double width, bool pIsI,
                Vec3& onEdge, double& d2, double& weight) {
  const Vec3& x = P.vertices[v];
  const Vec3& q0 = Q.vertices[Q.shape->edges[e][0]];
  const Vec3 u = Q.vertices[Q.shape->edges[e][1]] - q0;
  const double uu = u.squaredNorm();
  const double t = (x - q0).dot(u);
  if (t <= 0.0 || t >= uu) {  // the end vertices own this contact
    d2 = (t <= 0.0 ? Vec3(x - q0) : Vec3(x - q0 - u)).squaredNorm();
    return false;
  }
  onEdge = q0 + u * (t / uu);
  const Vec3 d = x - onEdge;
  d2 = d.squaredNorm();
  if (d2 >= reach2) return false;
  // From here on d2 < reach2: a failure leaves a clearance of 0.
  if (width > 0.0 && blendedVertexEdge(*P.shape, v, *Q.shape, e)) {
    weight = vertexEdgeWeight(P, v, Q, e, width, pIsI, nullptr);
    return weight > 0.0;
  }
  weight = 1.0;
  for (const EdgeFace& ef : Q.shape->edgeFaces[e])
    if (d.dot(ef.inwardSign * Q.faceNormals[ef.face].cross(u)) > 0.0) return false;  // over the face
  for (int pe : P.shape->vertexEdges[v]) {
    const Vec3 w = otherEnd(P, pe, v) - x;
    if ((onEdge - x).dot(w) <= 0.0) continue;
    // The edge point lies over P's edge: that edge (or a vertex farther along) is closer,
    // unless it is parallel to Q's edge (then the vertex-edge contacts at both ends stand).
    if (w.cross(u).squaredNorm() > kParallelSine * kParallelSine * w.squaredNorm() * uu) return false;
  }
  return true;
}

/// Vertex `v` of P against face `f` of Q: signed height over the face's plane, and the
/// blend weight by the depth inside the face's edges (handover_blend.hpp). On failure
/// `distance2` is the squared distance from the vertex to the face polygon, or a lower
/// bound of it (the height's square), or 0.
bool vertexFace(const PosedShape& P, int v, const PosedShape& Q, int f, double reach, double width, bool pIsI,
                double& height, double& weight, double& distance2) {
  const Vec3& x = P.vertices[v];
  const Face& face = Q.shape->faces[f];
  const Vec3& n = Q.faceNormals[f];
  height = (x - Q.vertices[face.loop[0]]).dot(n);
  distance2 = height * height;
  if (std::abs(height) >= reach) return false;
  const int count = static_cast<int>(face.loop.size());
  auto corner = [&](int k) -> const Vec3& { return Q.vertices[face.loop[k]]; };
  if (!insideConvexPolygon(x, n, count, corner)) {
    // Outside the polygon the closest point of the face is on its rim.
    distance2 = 1e300;
    for (int k = 0; k < count; ++k)
      distance2 = std::min(distance2,
                           pointSegmentDistanceSquared(x, corner(k), corner(k + 1 == count ? 0 : k + 1) - corner(k)));
    return false;
  }
  distance2 = 0.0;
  weight = width > 0.0 ? vertexFaceWeight(P, v, Q, f, width, pIsI, nullptr) : 1.0;
  return weight > 0.0;
}

/// Edge ea of i against edge eb of j: the closest points of the two lines, when strictly
/// inside both edges. The segments are no closer than the lines: the lines' distance
/// gives the clearance.
double edgeEdge(PairContext& ctx, int ea, int eb) {
  const auto [p0, u, q0, v] = ctx.segments(ea, eb);
  double s = 0.0, t = 0.0;
  if (!closestLineParameters(p0, u, q0, v, s, t)) return ctx.clearance(segmentSegmentDistanceSquared(p0, u, q0, v));
  const Vec3 onA = p0 + s * u, onB = q0 + t * v;
  const Vec3 d = onA - onB;
  const double dd = d.squaredNorm();
  if (dd >= ctx.reach2) return ctx.clearance(dd);
  // The segments' own distance (no smaller than the lines') still clears most pairs whose
  // lines come close outside the edges.
  if (s <= 0.0 || s >= 1.0 || t <= 0.0 || t >= 1.0) return ctx.clearance(segmentSegmentDistanceSquared(p0, u, q0, v));
  const double dist = std::sqrt(dd);
  Vec3 normal;
  if (dist > 1e-12 * 0.5 * (u.norm() + v.norm())) {
    normal = d / dist;
  } else {  // the skeletons cross: push along the common perpendicular, towards i
    normal = u.cross(v).normalized();
    if (normal.dot(ctx.a.center - ctx.b.center) < 0.0) normal = -normal;
  }
  double weight = 1.0;
  if (ctx.blends() && !(ctx.a.shape->sticksOnly && ctx.b.shape->sticksOnly)) {
    const double sine2 = u.cross(v).squaredNorm() / (u.squaredNorm() * v.squaredNorm());
    weight = edgeEdgeWeight(ctx.a, ea, ctx.b, eb, s, t, sine2, ctx.blendWidth, nullptr);
    if (!(weight > 0.0)) return 0.0;
  }
  ctx.emit(ContactType::EdgeEdge, ea, eb, onB, normal, dist, weight);
  return 0.0;
}

double vertexOnEdge(PairContext& ctx, int va, int eb) {
  Vec3 onEdge;
  double d2 = 0.0, weight = 1.0;
  if (!vertexEdge(ctx.a, va, ctx.b, eb, ctx.reach2, ctx.blendWidth, true, onEdge, d2, weight)) return ctx.clearance(d2);
  const Vec3& x = ctx.a.vertices[va];
  const double dist = std::sqrt(d2);
  ctx.emit(ContactType::VertexEdge, va, eb, onEdge, dist > 0.0 ? Vec3((x - onEdge) / dist) : ctx.fallbackNormal(), dist,
           weight);
  return 0.0;
}

double edgeOnVertex(PairContext& ctx, int ea, int vb) {
  Vec3 onEdge;
  double d2 = 0.0, weight = 1.0;
  if (!vertexEdge(ctx.b, vb, ctx.a, ea, ctx.reach2, ctx.blendWidth, false, onEdge, d2, weight))
    return ctx.clearance(d2);
  const Vec3& y = ctx.b.vertices[vb];
  const double dist = std::sqrt(d2);
  ctx.emit(ContactType::EdgeVertex, ea, vb, y, dist > 0.0 ? Vec3((onEdge - y) / dist) : ctx.fallbackNormal(), dist,
           weight);
  return 0.0;
}

double vertexOnFace(PairContext& ctx, int va, int fb) {
  double height = 0.0, weight = 1.0, distance2 = 0.0;
  if (!vertexFace(ctx.a, va, ctx.b, fb, ctx.reach, ctx.blendWidth, true, height, weight, distance2))
    return ctx.clearance(distance2);
  const Vec3& n = ctx.b.faceNormals[fb];
  const Vec3 normal = height > 0.0 ? n : height < 0.0 ? Vec3(-n) : ctx.fallbackNormal();
  ctx.emit(ContactType::VertexFace, va, fb, ctx.a.vertices[va] - height * n, normal, std::abs(height), weight);
  return 0.0;
}

double faceOnVertex(PairContext& ctx, int fa, int vb) {
  double height = 0.0, weight = 1.0, distance2 = 0.0;
  if (!vertexFace(ctx.b, vb, ctx.a, fa, ctx.reach, ctx.blendWidth, false, height, weight, distance2))
    return ctx.clearance(distance2);
  // height is measured from face fa (on i) to vertex y (on j); the normal points to i.
  const Vec3& n = ctx.a.faceNormals[fa];
  const Vec3 normal = height > 0.0 ? Vec3(-n) : height < 0.0 ? n : ctx.fallbackNormal();
  ctx.emit(ContactType::FaceVertex, fa, vb, ctx.b.vertices[vb], normal, std::abs(height), weight);
  return 0.0;
}

/// Rank of a contact in the order the candidates come in (findFeaturePairs): by type, then
/// as its loops run (for edge-vertex, the vertex first).
std::array<int, 3> reportingOrder(const ContactGeometry& c) {
  if (c.type == ContactType::EdgeVertex) return {static_cast<int>(c.type), c.featureJ, c.featureI};
  return {static_cast<int>(c.type), c.featureI, c.featureJ};
}

/// Every sub-element pair of edge ea of i and edge eb of j, through the general rules.
void everySubPair(PairContext& ctx, int ea, int eb) {
  const auto& edgeA = ctx.a.shape->edges[ea];
  const auto& edgeB = ctx.b.shape->edges[eb];
  for (int va : edgeA)
    for (int vb : edgeB) vertexVertex(ctx, va, vb);
  for (int va : edgeA) vertexOnEdge(ctx, va, eb);
  for (int vb : edgeB) edgeOnVertex(ctx, ea, vb);
  edgeEdge(ctx, ea, eb);
}

/// Two sticks (edges whose vertices end no other edge): the distance between two
/// non-parallel segments is strictly convex, so the Voronoi rules pass for one sub-element
/// pair at most, the one holding the segments' closest points (Ericson, section 5.1.9).
/// Only that pair is examined, by its general rule, which gives the same contact bit for
/// bit. Nearly parallel edges (two contacts may stand) and a closest pair the rule turns
/// down (a tie between two sub-element pairs, at rounding level) examine all nine. The
/// clearance is that of the two segments (or of their lines, a lower bound).
double stickPair(PairContext& ctx, int ea, int eb) {
  const auto [p0, u, q0, v] = ctx.segments(ea, eb);
  const Vec3 n = u.cross(v);
  const double nn = n.squaredNorm();
  // Far beyond the rules' parallel threshold (sine 1e-6): sine below 1e-3.
  if (nn <= 1e-6 * u.squaredNorm() * v.squaredNorm()) {
    everySubPair(ctx, ea, eb);
    return 0.0;
  }
  // The infinite lines are no farther apart than the segments: a pair whose lines are out
  // of reach is rejected without a division.
  const double across = (p0 - q0).dot(n);
  if (across * across >= ctx.reach2 * (1.0 + 1e-9) * nn) return ctx.clearance(across * across / nn);
  double s = 0.0, t = 0.0;
  const double d2 = segmentSegmentClosestPoints(p0, u, q0, v, s, t);
  // Out of reach, with a margin for the rules' own rounding: no sub-element pair is closer.
  if (d2 >= ctx.reach2 * (1.0 + 1e-9)) return ctx.clearance(d2);
  const size_t before = ctx.out.size();
  const bool endA = s <= 0.0 || s >= 1.0, endB = t <= 0.0 || t >= 1.0;
  const int va = ctx.a.shape->edges[ea][s >= 1.0 ? 1 : 0], vb = ctx.b.shape->edges[eb][t >= 1.0 ? 1 : 0];
  if (endA && endB)
    vertexVertex(ctx, va, vb);
  else if (endA)
    vertexOnEdge(ctx, va, eb);
  else if (endB)
    edgeOnVertex(ctx, ea, vb);
  else
    edgeEdge(ctx, ea, eb);
  if (ctx.out.size() == before && d2 < ctx.reach2 * (1.0 - 1e-9)) everySubPair(ctx, ea, eb);
  return 0.0;
}

/// Apply `rule` to the candidates [first, last), all of one type; with skips, to those
/// that may touch, recording when each examined one may touch next (CandidateSkips).
template <class Rule>
void examineRun(PairContext& ctx, const FeaturePair* first, const FeaturePair* last, Rule rule) {
  if (!ctx.skips) {
    for (const FeaturePair* p = first; p != last; ++p) rule(ctx, p->featureI, p->featureJ);
    return;
  }
  const double travel = ctx.skips->travel;
  double* until = ctx.skips->until + (first - ctx.firstCandidate);
  for (const FeaturePair* p = first; p != last; ++p, ++until) {
    if (travel < *until) continue;
    const double clearance = rule(ctx, p->featureI, p->featureJ) - ctx.skipMargin;
    *until = clearance > 0.0 ? travel + clearance : 0.0;
  }
}

/// Every candidate of the pair, run by run of one type.
void examineCandidates(PairContext& ctx, const FeaturePair* first, const FeaturePair* last) {
  const size_t before = ctx.out.size();
  std::vector<ContactGeometry>& out = ctx.out;
  if (ctx.a.shape->sticksOnly && ctx.b.shape->sticksOnly) {
    // The candidates are edge pairs (findFeaturePairs); their contacts come out edge pair
    // by edge pair, then go in the general order (by type, then features).
    examineRun(ctx, first, last, stickPair);
    if (out.size() - before > 1)
      std::sort(
          out.begin() + static_cast<long>(before), out.end(),
          [](const ContactGeometry& x, const ContactGeometry& y) { return reportingOrder(x) < reportingOrder(y); });
    return;
  }
  // The candidates come grouped by type (findFeaturePairs' order): each run of one type
  // goes through its own loop, with no per-candidate dispatch.
  for (const FeaturePair* p = first; p != last;) {
    const ContactType type = p->type;
    const FeaturePair* runEnd = p + 1;
    while (runEnd != last && runEnd->type == type) ++runEnd;
    switch (type) {
      case ContactType::VertexVertex:
        examineRun(ctx, p, runEnd, vertexVertex);
        break;
      case ContactType::VertexEdge:
        examineRun(ctx, p, runEnd, vertexOnEdge);
        break;
      case ContactType::EdgeVertex:
        examineRun(ctx, p, runEnd, edgeOnVertex);
        break;
      case ContactType::VertexFace:
        examineRun(ctx, p, runEnd, vertexOnFace);
        break;
      case ContactType::FaceVertex:
        examineRun(ctx, p, runEnd, faceOnVertex);
        break;
      case ContactType::EdgeEdge:
        examineRun(ctx, p, runEnd, edgeEdge);
        break;
      case ContactType::VertexBoundary:
        break;
    }
    p = runEnd;
  }
}

}  // namespace

int findContacts(const PosedShape& a, const PosedShape& b, double range, const FeaturePair* first,
                 const FeaturePair* last, std::vector<ContactGeometry>& out, CandidateSkips* skips,
                 ContactHandover handover) {
  const size_t before = out.size();
  PairContext ctx{a,
                  b,
                  a.shape->radius,
                  b.shape->radius,
                  a.shape->radius + b.shape->radius + range,
                  0.0,
                  handover == ContactHandover::blend ? handoverBlendWidth(a.shape->radius, b.shape->radius) : 0.0,
                  out};
  ctx.reach2 = ctx.reach * ctx.reach;
  if (skips) {
    ctx.skips = skips;
    ctx.firstCandidate = first;
    ctx.skipMargin = 1e-9 * (ctx.reach + a.center.cwiseAbs().maxCoeff() + b.center.cwiseAbs().maxCoeff());
  }
  examineCandidates(ctx, first, last);
  if (skips)
    skips->pairUntil = first == last ? std::numeric_limits<double>::infinity()
                                     : *std::min_element(skips->until, skips->until + (last - first));
  return static_cast<int>(out.size() - before);
}

bool pointContact(const PosedShape& a, const PosedShape& b, double range, ContactGeometry& out) {
  return pointContact(a.vertices[0], a.shape->radius, a.center, b.vertices[0], b.shape->radius, b.center, range, out);
}

int findContacts(const PosedShape& a, const PosedShape& b, double range, std::vector<ContactGeometry>& out,
                 ContactHandover handover) {
  thread_local std::vector<FeaturePair> candidates;
  candidates.clear();
  findFeaturePairs(a, b, range, candidates);
  return findContacts(a, b, range, candidates.data(), candidates.data() + candidates.size(), out, nullptr, handover);
}

}  // namespace rdem
