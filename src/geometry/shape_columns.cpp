#include "geometry/shape_columns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rdem {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Piece ids: a primitive's ordinal in the high bits, the piece of its surface below.
constexpr int kPieceBits = 24;
std::int64_t pieceId(int ordinal, std::int64_t piece) {
  return (static_cast<std::int64_t>(ordinal) << kPieceBits) | piece;
}

std::uint64_t hashCombine(std::uint64_t hash, std::int64_t value) {  // FNV-1a style
  return (hash ^ static_cast<std::uint64_t>(value)) * 1099511628211ULL;
}

/// Merge intervals (sorted here by lower end) and integrate 1, z, z² over their union;
/// hash which interval ends bound it.
ColumnMoments mergedMoments(std::vector<ZInterval>& intervals) {
  ColumnMoments m;
  if (intervals.empty()) return m;
  for (size_t i = 1; i < intervals.size(); ++i)  // insertion sort: a handful of intervals
    for (size_t j = i; j > 0 && intervals[j].lo < intervals[j - 1].lo; --j) std::swap(intervals[j], intervals[j - 1]);
  m.structure = 14695981039346656037ULL;
  int loOwner = 0, hiOwner = 0;  // intervals giving the merged interval's ends
  auto add = [&]() {
    const double a = intervals[loOwner].lo, b = intervals[hiOwner].hi, length = b - a;
    m.length += length;
    m.first += 0.5 * length * (a + b);
    m.second += length * (a * a + a * b + b * b) / 3.0;
    m.structure = hashCombine(hashCombine(m.structure, intervals[loOwner].loPiece), intervals[hiOwner].hiPiece);
  };
  for (int i = 1; i < static_cast<int>(intervals.size()); ++i) {
    if (intervals[i].lo <= intervals[hiOwner].hi) {
      if (intervals[i].hi > intervals[hiOwner].hi) hiOwner = i;
    } else {
      add();
      loOwner = hiOwner = i;
    }
  }
  add();
  return m;
}

/// The same for a convex union: the hull of the intervals (in input order, not sorted).
ColumnMoments hullMoments(std::vector<ZInterval>& intervals) {
  ColumnMoments m;
  if (intervals.empty()) return m;
  int loOwner = 0, hiOwner = 0;
  for (int i = 1; i < static_cast<int>(intervals.size()); ++i) {
    if (intervals[i].lo < intervals[loOwner].lo) loOwner = i;
    if (intervals[i].hi > intervals[hiOwner].hi) hiOwner = i;
  }
  const double a = intervals[loOwner].lo, b = intervals[hiOwner].hi, length = b - a;
  m.length = length;
  m.first = 0.5 * length * (a + b);
  m.second = length * (a * a + a * b + b * b) / 3.0;
  m.structure =
      hashCombine(hashCombine(14695981039346656037ULL, intervals[loOwner].loPiece), intervals[hiOwner].hiPiece);
  return m;
}

}  // namespace

ShapeColumns::ShapeColumns(const Shape& shape) : radius_(shape.radius) {
  const double R = radius_;
  scale_ = std::max(shape.skeletonSize(), R);
  const int vertexCount = shape.vertexCount();
  std::vector<bool> carriesEdge(vertexCount, false);
  for (const auto& e : shape.edges) {
    const Vec3& a = shape.vertices[e[0]];
    const Vec3& b = shape.vertices[e[1]];
    capsules_.push_back(makeCapsule(a, b));
    capsuleShadows_.push_back(makeCapsule(Vec3(a.x(), 0.0, a.y()), Vec3(b.x(), 0.0, b.y())));
    carriesEdge[e[0]] = carriesEdge[e[1]] = true;
  }
  for (int v = 0; v < vertexCount; ++v)
    if (!carriesEdge[v]) balls_.push_back(shape.vertices[v]);
  for (const Face& face : shape.faces) slabs_.push_back(makeSlab(shape, face, R));
  interiorOrdinal_ = static_cast<int>(balls_.size() + capsules_.size() + slabs_.size());

  // A point deeper than R inside a solid is in no slab, so the interior is a primitive too.
  // Its boundary is covered by the slabs, so its own accuracy there does not matter: a
  // polyhedron whose vertices are inside all face planes within `convexTolerance` (< R)
  // is clipped as a convex polytope, any other by even-odd ray crossings.
  bool allVerticesInside = false;
  if (shape.solid) {
    std::vector<bool> onFace(vertexCount, false);
    Vec3 centroid = Vec3::Zero();
    int used = 0;
    for (const Face& face : shape.faces)
      for (int v : face.loop)
        if (!onFace[v]) {
          onFace[v] = true;
          centroid += shape.vertices[v];
          ++used;
        }
    centroid /= static_cast<double>(used);
    const double convexTolerance = std::min(1e-6 * scale_, 1e-3 * R);
    bool faceVerticesInside = true;
    allVerticesInside = true;
    for (const Face& face : shape.faces) {
      HalfSpace h{face.normal, face.offset};
      if (h.normal.dot(centroid) > h.offset) h = {-face.normal, -face.offset};  // make it outward
      convexInterior_.halfSpaces.push_back(h);
      for (int v = 0; v < vertexCount; ++v) {
        const bool inside = h.normal.dot(shape.vertices[v]) - h.offset <= convexTolerance;
        allVerticesInside = allVerticesInside && inside;
        if (onFace[v]) faceVerticesInside = faceVerticesInside && inside;
      }
    }
    hasConvexInterior_ = faceVerticesInside;
    if (hasConvexInterior_) {
      convexInterior_.corners = shape.vertices;
      for (int e = 0; e < shape.edgeCount(); ++e)
        if (!shape.edgeFaces[e].empty()) convexInterior_.edges.push_back(shape.edges[e]);
      convexInterior_.xMin = kInfinity;
      convexInterior_.xMax = -kInfinity;
      for (int v = 0; v < vertexCount; ++v)
        if (onFace[v]) {
          convexInterior_.xMin = std::min(convexInterior_.xMin, shape.vertices[v].x());
          convexInterior_.xMax = std::max(convexInterior_.xMax, shape.vertices[v].x());
        }
    } else {
      convexInterior_ = {};
      for (const Face& face : shape.faces) {
        InteriorFace f;
        f.normal = face.normal;
        f.offset = face.offset;
        f.xMin = f.zMin = kInfinity;
        f.xMax = f.zMax = -kInfinity;
        for (int v : face.loop) {
          const Vec3& p = shape.vertices[v];
          f.loop.emplace_back(p.x(), p.y());
          f.xMin = std::min(f.xMin, p.x());
          f.xMax = std::max(f.xMax, p.x());
          f.zMin = std::min(f.zMin, p.z());
          f.zMax = std::max(f.zMax, p.z());
        }
        interiorFaces_.push_back(std::move(f));
      }
    }
  }

  // Convex R-shapes (the Minkowski sum of a convex skeleton and a ball) are recognised in
  // the common cases; others are treated as possibly non-convex, which is always correct.
  const int edgeCount = shape.edgeCount(), faceCount = shape.faceCount();
  convex_ = (faceCount == 0 && edgeCount == 0 && vertexCount == 1) ||
            (faceCount == 0 && edgeCount == 1 && vertexCount == 2) ||
            (faceCount == 1 && static_cast<int>(shape.faces[0].loop.size()) == vertexCount) ||
            (shape.solid && hasConvexInterior_ && allVerticesInside);

  xMin_ = kInfinity;
  xMax_ = -kInfinity;
  for (const Vec3& v : shape.vertices) {
    xMin_ = std::min(xMin_, v.x() - R);
    xMax_ = std::max(xMax_, v.x() + R);
  }
  // Where the section by the plane x changes structure (the outer integrand's non-smooth
  // points). The surface of an R-shape is made of flat face patches (face + R n), cylinder
  // patches (edge + R m, m normal to the edge) and ball patches; the plane meets a new piece
  // at a patch corner (v + R n), where it touches a ball (v ± R e_x) or a rim circle (at
  // v + R m, m = ±(e_x - u_x u)/|..|) — the latter two only if that point is exposed: not
  // inside a neighbouring capsule (m·(w - v) <= 0 for every neighbour w) nor beyond an
  // adjacent face (m·(direction into the face) <= 0). A non-convex union also has folds of
  // its primitives' intersection curves, found by the adaptive quadrature only.
  auto exposedAtVertex = [&](int v, const Vec3& m) {
    for (int e : shape.vertexEdges[v]) {
      const int w = shape.edges[e][0] == v ? shape.edges[e][1] : shape.edges[e][0];
      if (m.dot(shape.vertices[w] - shape.vertices[v]) > 1e-12 * scale_) return false;
    }
    return true;
  };
  std::vector<double> points = {xMin_, xMax_};
  for (const ConvexPolytope& slab : slabs_)
    for (const Vec3& c : slab.corners) points.push_back(c.x());
  for (int v = 0; v < vertexCount; ++v)
    for (double side : {1.0, -1.0})
      if (exposedAtVertex(v, side * Vec3::UnitX())) points.push_back(shape.vertices[v].x() + side * R);
  for (int e = 0; e < shape.edgeCount(); ++e) {
    const Capsule& c = capsules_[e];
    const Vec3 toward = Vec3::UnitX() - c.axis.x() * c.axis;  // in the rim's plane
    if (!(toward.norm() > 1e-12)) continue;                   // edge along x: its rims are not folds
    const Vec3& v0 = shape.vertices[shape.edges[e][0]];
    const Vec3& v1 = shape.vertices[shape.edges[e][1]];
    for (double side : {1.0, -1.0}) {
      const Vec3 m = side * toward.normalized();
      bool inNormalCone = true;
      for (const EdgeFace& ef : shape.edgeFaces[e])
        inNormalCone = inNormalCone && m.dot(ef.inwardSign * shape.faces[ef.face].normal.cross(v1 - v0)) <= 0.0;
      if (!inNormalCone) continue;
      const double rim = side * R * toward.norm();
      if (exposedAtVertex(shape.edges[e][0], m)) points.push_back(c.a.x() + rim);
      if (exposedAtVertex(shape.edges[e][1], m)) points.push_back(c.b.x() + rim);
    }
  }
  for (double& p : points) p = std::clamp(p, xMin_, xMax_);
  std::sort(points.begin(), points.end());
  const double mergeDistance = 1e-12 * scale_;
  for (double p : points)
    if (xBreakpoints_.empty() || p > xBreakpoints_.back() + mergeDistance) xBreakpoints_.push_back(p);
  xBreakpoints_.back() = xMax_;
}

std::vector<double> ShapeColumns::xBreakpoints() const { return xBreakpoints_; }

void ShapeColumns::slice(double x, ShapeSlice& s) const {
  using Kind = ShapeSlice::Kind;
  const double R = radius_;
  s.x = x;
  s.active.clear();
  s.interiorFaces.clear();
  s.components.clear();
  s.candidates.clear();
  s.breakpoints.clear();
  auto addShadow = [&s](Kind kind, int index, double lo, double hi) {
    if (lo < hi) s.active.push_back({kind, index, lo, hi});
  };
  for (int i = 0; i < static_cast<int>(balls_.size()); ++i) {
    const double dx = x - balls_[i].x();
    const double h2 = R * R - dx * dx;
    if (h2 > 0.0) addShadow(Kind::Ball, i, balls_[i].y() - std::sqrt(h2), balls_[i].y() + std::sqrt(h2));
  }
  ZInterval shadow;
  for (int i = 0; i < static_cast<int>(capsules_.size()); ++i) {
    const Capsule& c = capsules_[i];
    if (x < std::min(c.a.x(), c.b.x()) - R || x > std::max(c.a.x(), c.b.x()) + R) continue;
    // The shadow of a capsule is the 2-D capsule of its projected segment: the section of
    // capsuleShadows_[i] by the plane y' = 0, along the line (x, 0, ·).
    if (capsuleLineInterval(capsuleShadows_[i], R, x, 0.0, shadow)) addShadow(Kind::Capsule, i, shadow.lo, shadow.hi);
  }
  double lo, hi;
  for (int i = 0; i < static_cast<int>(slabs_.size()); ++i)
    if (x >= slabs_[i].xMin && x <= slabs_[i].xMax && polytopeShadow(slabs_[i], x, lo, hi))
      addShadow(Kind::Polytope, i, lo, hi);
  const size_t surfaceCount = s.active.size();
  if (surfaceCount == 0) return;  // the interior's shadow lies inside the slabs' shadows

  if (convex_) {
    // One interval per line, [lowest lower end, highest upper end]; its ends lie on the
    // boundary, which the surface primitives cover: the interior can be left out.
  } else if (hasConvexInterior_) {
    if (x >= convexInterior_.xMin && x <= convexInterior_.xMax && polytopeShadow(convexInterior_, x, lo, hi))
      addShadow(Kind::Interior, 0, lo, hi);
  } else if (!interiorFaces_.empty()) {
    // Faces are kept with a margin far above rounding, so that no face the crossing test
    // could count is ever dropped (which would break the even count of crossings).
    const double margin = 1e-9 * scale_;
    double envelopeLo = kInfinity, envelopeHi = -kInfinity;
    for (int f = 0; f < static_cast<int>(interiorFaces_.size()); ++f) {
      const InteriorFace& face = interiorFaces_[f];
      if (x < face.xMin - margin || x > face.xMax + margin) continue;
      double faceLo = kInfinity, faceHi = -kInfinity;
      const size_t m = face.loop.size();
      for (size_t k = 0; k < m; ++k) {
        const Eigen::Vector2d& a = face.loop[k];
        const Eigen::Vector2d& b = face.loop[(k + 1) % m];
        faceLo = std::min(faceLo, std::min(a.y(), b.y()));  // the face's whole y-range: simple and safe
        faceHi = std::max(faceHi, std::max(a.y(), b.y()));
      }
      s.interiorFaces.push_back({Kind::Interior, f, faceLo - margin, faceHi + margin});
      envelopeLo = std::min(envelopeLo, faceLo - margin);
      envelopeHi = std::max(envelopeHi, faceHi + margin);
    }
    addShadow(Kind::Interior, 0, envelopeLo, envelopeHi);
  }

  if (convex_) {
    double yMin = kInfinity, yMax = -kInfinity;
    for (size_t i = 0; i < surfaceCount; ++i) {
      yMin = std::min(yMin, s.active[i].yMin);
      yMax = std::max(yMax, s.active[i].yMax);
    }
    s.components.push_back({yMin, yMax});
    return;
  }
  for (size_t i = 0; i < surfaceCount; ++i) {
    s.breakpoints.push_back(s.active[i].yMin);
    s.breakpoints.push_back(s.active[i].yMax);
  }
  std::sort(s.breakpoints.begin(), s.breakpoints.end());
  const double mergeDistance = 1e-13 * scale_;
  double start = s.breakpoints.front(), componentStart = 0.0;
  bool open = false;
  for (size_t k = 1; k < s.breakpoints.size(); ++k) {
    const double end = s.breakpoints[k];
    if (end <= start + mergeDistance) continue;
    const double mid = 0.5 * (start + end);
    bool covered = false;
    for (size_t i = 0; i < surfaceCount && !covered; ++i) covered = s.active[i].yMin < mid && mid < s.active[i].yMax;
    if (covered && !open) {
      componentStart = start;
      open = true;
    } else if (covered) {
      s.candidates.push_back(start);
    } else if (open) {
      s.components.push_back({componentStart, start});
      open = false;
    }
    start = end;
  }
  if (open) s.components.push_back({componentStart, start});
}

void ShapeColumns::appendInteriorIntervals(ShapeSlice& s, double y, int source) const {
  s.crossings.clear();
  for (const ShapeSlice::Active& a : s.interiorFaces) {
    if (y < a.yMin || y > a.yMax) continue;
    const InteriorFace& f = interiorFaces_[a.index];
    if (!insideProjectedLoop(f.loop, s.x, y)) continue;
    // The crossing lies on the face, so within its z-range; clamping bounds the error of a
    // face nearly parallel to the line (whose plane gives an ill-conditioned z).
    double z = 0.5 * (f.zMin + f.zMax);
    if (f.normal.z() != 0.0) z = (f.offset - f.normal.x() * s.x - f.normal.y() * y) / f.normal.z();
    s.crossings.push_back({std::clamp(z, f.zMin, f.zMax), a.index});
  }
  if (s.crossings.size() % 2 != 0)
    throw ShapeError("mass properties: odd number of ray crossings with a closed surface (internal error)");
  std::sort(s.crossings.begin(), s.crossings.end());
  for (size_t k = 0; k < s.crossings.size(); k += 2)
    s.intervals.push_back({s.crossings[k].first, s.crossings[k + 1].first,
                           pieceId(interiorOrdinal_, s.crossings[k].second),
                           pieceId(interiorOrdinal_, s.crossings[k + 1].second), 0.0, 0.0, source});
}

ColumnMoments ShapeColumns::columnMoments(ShapeSlice& s, double y) const {
  using Kind = ShapeSlice::Kind;
  s.intervals.clear();
  ZInterval interval;
  for (int source = 0; source < static_cast<int>(s.active.size()); ++source) {
    const ShapeSlice::Active& a = s.active[source];
    if (y <= a.yMin || y >= a.yMax) continue;
    bool hit = false;
    int ordinal = 0;  // of the primitive, for the structure hash
    switch (a.kind) {
      case Kind::Ball:
        hit = ballLineInterval(balls_[a.index], radius_, s.x, y, interval);
        ordinal = a.index;
        break;
      case Kind::Capsule:
        hit = capsuleLineInterval(capsules_[a.index], radius_, s.x, y, interval);
        ordinal = static_cast<int>(balls_.size()) + a.index;
        break;
      case Kind::Polytope:
        hit = polytopeLineInterval(slabs_[a.index], s.x, y, interval);
        ordinal = static_cast<int>(balls_.size() + capsules_.size()) + a.index;
        break;
      case Kind::Interior:
        if (hasConvexInterior_)
          hit = polytopeLineInterval(convexInterior_, s.x, y, interval);
        else
          appendInteriorIntervals(s, y, source);
        ordinal = interiorOrdinal_;
        break;
    }
    if (hit) {
      interval.loPiece = pieceId(ordinal, interval.loPiece);
      interval.hiPiece = pieceId(ordinal, interval.hiPiece);
      interval.source = source;
      s.intervals.push_back(interval);
    }
  }
  return convex_ ? hullMoments(s.intervals) : mergedMoments(s.intervals);
}

}  // namespace rdem
