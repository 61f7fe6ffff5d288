#include "analysis/contact_classification.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace rdem {
namespace {

using Vec2 = Eigen::Vector2d;

/// Regions thinner than this fraction of the grains' size are rounding artefacts.
constexpr double kRoundingGuard = 1e-9;

enum class FeatureKind { Vertex, Edge, Face };
struct Feature {
  FeatureKind kind;
  int id;
};

Feature featureOnI(const ContactGeometry& c) {
  switch (c.type) {
    case ContactType::VertexVertex:
    case ContactType::VertexEdge:
    case ContactType::VertexFace:
      return {FeatureKind::Vertex, c.featureI};
    case ContactType::EdgeVertex:
    case ContactType::EdgeEdge:
      return {FeatureKind::Edge, c.featureI};
    case ContactType::FaceVertex:
      return {FeatureKind::Face, c.featureI};
    default:
      return {FeatureKind::Vertex, -1};  // boundary contacts belong to no region
  }
}

Feature featureOnJ(const ContactGeometry& c) {
  switch (c.type) {
    case ContactType::VertexVertex:
    case ContactType::EdgeVertex:
    case ContactType::FaceVertex:
      return {FeatureKind::Vertex, c.featureJ};
    case ContactType::VertexEdge:
    case ContactType::EdgeEdge:
      return {FeatureKind::Edge, c.featureJ};
    case ContactType::VertexFace:
      return {FeatureKind::Face, c.featureJ};
    default:
      return {FeatureKind::Vertex, -1};
  }
}

bool loopHas(const Face& f, int vertex) { return std::find(f.loop.begin(), f.loop.end(), vertex) != f.loop.end(); }

/// True when `f` lies in the closure of `container` (an edge or a face) on shape s.
bool inClosure(const Shape& s, const Feature& container, const Feature& f) {
  if (f.id < 0) return false;
  if (container.kind == FeatureKind::Edge) {
    const auto& e = s.edges[container.id];
    if (f.kind == FeatureKind::Vertex) return f.id == e[0] || f.id == e[1];
    return f.kind == FeatureKind::Edge && f.id == container.id;
  }
  const Face& face = s.faces[container.id];
  if (f.kind == FeatureKind::Vertex) return loopHas(face, f.id);
  if (f.kind == FeatureKind::Edge)
    return std::any_of(s.edgeFaces[f.id].begin(), s.edgeFaces[f.id].end(),
                       [&](const EdgeFace& ef) { return ef.face == container.id; });
  return f.id == container.id;
}

/// True when the closures of two edges or faces of shape s share a skeleton vertex.
bool shareVertex(const Shape& s, const Feature& x, const Feature& y) {
  auto vertices = [&](const Feature& f) {
    return f.kind == FeatureKind::Edge ? std::vector<int>{s.edges[f.id][0], s.edges[f.id][1]} : s.faces[f.id].loop;
  };
  const std::vector<int> vx = vertices(x);
  for (int v : vertices(y))
    if (std::find(vx.begin(), vx.end(), v) != vx.end()) return true;
  return false;
}

/// A flat contact region: a face of i on a face of j, or an edge of one on a face of the other.
struct Region {
  Feature onI, onJ;
  bool faceFace;
};

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signedArea(const std::vector<Vec2>& poly) {
  double twice = 0.0;
  for (size_t k = 0; k < poly.size(); ++k) twice += cross2(poly[k], poly[(k + 1) % poly.size()]);
  return 0.5 * twice;
}

/// Intersection of two convex counter-clockwise polygons: Sutherland & Hodgman, "Reentrant
/// polygon clipping", CACM 17(1), 1974 — the subject clipped by each edge of the clip polygon.
std::vector<Vec2> clipConvex(std::vector<Vec2> subject, const std::vector<Vec2>& clip) {
  std::vector<Vec2> input;
  for (size_t k = 0; k < clip.size() && !subject.empty(); ++k) {
    const Vec2 p = clip[k], edge = clip[(k + 1) % clip.size()] - p;
    input.swap(subject);
    subject.clear();
    for (size_t m = 0; m < input.size(); ++m) {
      const Vec2& s = input[m];
      const Vec2& e = input[(m + 1) % input.size()];
      const double hs = cross2(edge, s - p), he = cross2(edge, e - p);  // > 0: inside
      if (hs >= 0.0) subject.push_back(s);
      if ((hs >= 0.0) != (he >= 0.0)) subject.push_back(s + (e - s) * (hs / (hs - he)));
    }
  }
  return subject;
}

/// What every region test of one pair needs.
struct PairFrame {
  const PosedShape& a;
  const PosedShape& b;
  double gapBound;  ///< R_i + R_j + gapFraction · min(R_i, R_j)
  double cosAngle, sinAngle;
  double lengthFloor;  ///< kRoundingGuard · grain size
};

/// The admissible normal of face f of s within `angle` of `toward`, if there is one.
bool facingNormal(const PosedShape& s, int f, const Vec3& toward, double cosAngle, Vec3& facing) {
  facing = s.faceNormals[f];
  if (!s.shape->solid && facing.dot(toward) < 0.0) facing = -facing;
  return facing.dot(toward) >= cosAngle;
}

/// Face fa of i against face fb of j; n is the region's contact normal (from j to i).
bool isFaceFace(const PairFrame& p, const Vec3& n, int fa, int fb) {
  Vec3 sA, sB;  // sA from i towards j, sB from j towards i
  if (!facingNormal(p.a, fa, -n, p.cosAngle, sA) || !facingNormal(p.b, fb, n, p.cosAngle, sB)) return false;
  if (sA.dot(sB) > -p.cosAngle) return false;
  const Vec3 m = (sB - sA).normalized();  // common plane's normal, from j to i
  const Vec3 u = m.unitOrthogonal(), w = m.cross(u);
  const Face& faceA = p.a.shape->faces[fa];
  const Face& faceB = p.b.shape->faces[fb];
  const Vec3 origin = p.b.vertices[faceB.loop[0]];
  auto project = [&](const PosedShape& s, const Face& f) {
    std::vector<Vec2> poly;
    for (int v : f.loop) {
      const Vec3 d = s.vertices[v] - origin;
      poly.emplace_back(d.dot(u), d.dot(w));
    }
    if (signedArea(poly) < 0.0) std::reverse(poly.begin(), poly.end());
    return poly;
  };
  const std::vector<Vec2> overlap = clipConvex(project(p.a, faceA), project(p.b, faceB));
  const double size = std::max(p.a.shape->boundingRadius, p.b.shape->boundingRadius);
  if (overlap.size() < 3 || signedArea(overlap) <= p.lengthFloor * size) return false;
  const Vec3& onA = p.a.vertices[faceA.loop[0]];
  const Vec3& onB = p.b.vertices[faceB.loop[0]];
  for (const Vec2& q : overlap) {
    // Where the line through q along m meets each face's plane.
    const Vec3 x = origin + q.x() * u + q.y() * w;
    const double tA = sA.dot(onA - x) / sA.dot(m), tB = sB.dot(onB - x) / sB.dot(m);
    if (std::abs(tA - tB) > p.gapBound) return false;
  }
  return true;
}

/// Edge e of grain E against face f of grain F; `toward` points from F to E along the
/// region's contact normal.
bool isFaceEdge(const PairFrame& p, const PosedShape& F, int f, const Vec3& toward, const PosedShape& E, int e) {
  Vec3 s;
  if (!facingNormal(F, f, toward, p.cosAngle, s)) return false;
  const Vec3& p0 = E.vertices[E.shape->edges[e][0]];
  const Vec3 d = E.vertices[E.shape->edges[e][1]] - p0;
  if (std::abs(d.dot(s)) > p.sinAngle * d.norm()) return false;
  // Cyrus & Beck, "Generalized two- and three-dimensional clipping", Computers & Graphics
  // 3(1), 1978: p0 + t d against the half-planes of the face's edges, seen along its normal.
  const Face& face = F.shape->faces[f];
  const Vec3& nf = F.faceNormals[f];
  const int corners = static_cast<int>(face.loop.size());
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < corners && t0 < t1; ++k) {
    const Vec3& c = F.vertices[face.loop[k]];
    const Vec3 side = F.vertices[face.loop[(k + 1) % corners]] - c;
    const double g0 = side.cross(p0 - c).dot(nf), g1 = side.cross(d).dot(nf);  // inside: g0 + t g1 >= 0
    if (g1 == 0.0) {
      if (g0 < 0.0) return false;
    } else if (g1 > 0.0) {
      t0 = std::max(t0, -g0 / g1);
    } else {
      t1 = std::min(t1, -g0 / g1);
    }
  }
  if ((t1 - t0) * (d - d.dot(s) * s).norm() <= p.lengthFloor) return false;
  const Vec3& onFace = F.vertices[face.loop[0]];
  for (double t : {t0, t1})
    if (std::abs(s.dot(p0 + t * d - onFace)) > p.gapBound) return false;
  return true;
}

/// Index of the root of x in a union-find forest.
int root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

PairClassification classifyPair(const PosedShape& a, const PosedShape& b, const Contact* first, int count,
                                const ClassificationTolerances& tol) {
  PairClassification result;
  if (count <= 0) return result;
  const Shape& sa = *a.shape;
  const Shape& sb = *b.shape;
  const double size = std::max(sa.boundingRadius, sb.boundingRadius);
  const PairFrame frame{a,
                        b,
                        sa.radius + sb.radius + tol.gapFraction * std::min(sa.radius, sb.radius),
                        std::cos(tol.angle),
                        std::sin(tol.angle),
                        kRoundingGuard * size};
  auto holds = [&](const Contact& c, const Feature& onI, const Feature& onJ) {
    return inClosure(sa, onI, featureOnI(c.geometry)) && inClosure(sb, onJ, featureOnJ(c.geometry));
  };

  // A candidate region is tested along the normal of its deepest elementary contact; one
  // holding none touches nowhere and is no contact.
  std::vector<Region> regions;
  auto consider = [&](const Feature& onI, const Feature& onJ) {
    const Contact* deepest = nullptr;
    for (const Contact* c = first; c != first + count; ++c)
      if (holds(*c, onI, onJ) && (!deepest || c->geometry.overlap < deepest->geometry.overlap)) deepest = c;
    if (!deepest) return;
    const Vec3& n = deepest->geometry.normal;
    const bool faceFace = onI.kind == FeatureKind::Face && onJ.kind == FeatureKind::Face;
    const bool flat = faceFace                        ? isFaceFace(frame, n, onI.id, onJ.id)
                      : onI.kind == FeatureKind::Edge ? isFaceEdge(frame, b, onJ.id, n, a, onI.id)
                                                      : isFaceEdge(frame, a, onI.id, -n, b, onJ.id);
    if (flat) regions.push_back({onI, onJ, faceFace});
  };
  for (int fa = 0; fa < sa.faceCount(); ++fa)
    for (int fb = 0; fb < sb.faceCount(); ++fb) consider({FeatureKind::Face, fa}, {FeatureKind::Face, fb});
  for (int ea = 0; ea < sa.edgeCount(); ++ea)
    for (int fb = 0; fb < sb.faceCount(); ++fb) consider({FeatureKind::Edge, ea}, {FeatureKind::Face, fb});
  for (int fa = 0; fa < sa.faceCount(); ++fa)
    for (int eb = 0; eb < sb.edgeCount(); ++eb) consider({FeatureKind::Face, fa}, {FeatureKind::Edge, eb});

  // Regions touching each other on both grains are one contact patch.
  const int regionCount = static_cast<int>(regions.size());
  std::vector<int> parent(regionCount);
  std::iota(parent.begin(), parent.end(), 0);
  for (int r = 0; r < regionCount; ++r)
    for (int q = r + 1; q < regionCount; ++q)
      if (shareVertex(sa, regions[r].onI, regions[q].onI) && shareVertex(sb, regions[r].onJ, regions[q].onJ))
        parent[root(parent, q)] = root(parent, r);
  std::vector<char> patchIsFaceFace(regionCount, 0), patchHolds(regionCount, 0);
  for (int r = 0; r < regionCount; ++r)
    if (regions[r].faceFace) patchIsFaceFace[root(parent, r)] = 1;

  for (const Contact* c = first; c != first + count; ++c) {
    int holder = -1;
    for (int r = 0; r < regionCount && holder < 0; ++r)
      if (holds(*c, regions[r].onI, regions[r].onJ)) holder = r;
    if (holder < 0)
      ++result.simple;
    else
      patchHolds[root(parent, holder)] = 1;
  }
  for (int r = 0; r < regionCount; ++r)
    if (patchHolds[r]) ++(patchIsFaceFace[r] ? result.triples : result.doubles);
  return result;
}

}  // namespace rdem
