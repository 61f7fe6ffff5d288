#include "geometry/line_intervals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rdem {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void extendHull(ZInterval& hull, const ZInterval& piece) {
  if (piece.lo < hull.lo) {
    hull.lo = piece.lo;
    hull.loPiece = piece.loPiece;
    hull.loSlope = piece.loSlope;
  }
  if (piece.hi > hull.hi) {
    hull.hi = piece.hi;
    hull.hiPiece = piece.hiPiece;
    hull.hiSlope = piece.hiSlope;
  }
}

// Piece ids: a primitive's ordinal in the high bits, the piece of its surface below.
constexpr int kPieceBits = 24;
std::int64_t pieceId(int ordinal, std::int64_t piece) { return (static_cast<std::int64_t>(ordinal) << kPieceBits) | piece; }

std::uint64_t hashCombine(std::uint64_t hash, std::int64_t value) {  // FNV-1a style
  return (hash ^ static_cast<std::uint64_t>(value)) * 1099511628211ULL;
}

/// The slab of a face: the face polygon extruded by ±R along its normal, as a polytope.
/// Corners are the vertices projected on the face's plane, then moved by ±R·normal.
ConvexPolytope makeSlab(const Shape& shape, const Face& face, double radius) {
  ConvexPolytope slab;
  const Vec3& n = face.normal;
  slab.halfSpaces.push_back({n, face.offset + radius});
  slab.halfSpaces.push_back({-n, radius - face.offset});
  const int m = static_cast<int>(face.loop.size());
  for (int k = 0; k < m; ++k) {
    const Vec3& a = shape.vertices[face.loop[k]];
    const Vec3& b = shape.vertices[face.loop[(k + 1) % m]];
    const Vec3 outward = (b - a).cross(n).normalized();  // the loop turns counter-clockwise around n
    slab.halfSpaces.push_back({outward, outward.dot(a)});
  }
  for (int side : {1, -1})
    for (int k = 0; k < m; ++k) {
      const Vec3& a = shape.vertices[face.loop[k]];
      slab.corners.push_back(a - (n.dot(a) - face.offset) * n + side * radius * n);
    }
  for (int k = 0; k < m; ++k) {
    slab.edges.push_back({k, (k + 1) % m});
    slab.edges.push_back({m + k, m + (k + 1) % m});
    slab.edges.push_back({k, m + k});
  }
  slab.xMin = kInfinity;
  slab.xMax = -kInfinity;
  for (const Vec3& c : slab.corners) {
    slab.xMin = std::min(slab.xMin, c.x());
    slab.xMax = std::max(slab.xMax, c.x());
  }
  return slab;
}

/// The y-range of the plane x's lines meeting a convex polytope: the projection of a convex
/// polytope is the convex hull of its projected edges, so the extreme crossings of x by
/// projected edges bound it.
bool polytopeShadow(const ConvexPolytope& polytope, double x, double& yMin, double& yMax) {
  yMin = kInfinity;
  yMax = -kInfinity;
  for (const auto& e : polytope.edges) {
    const Vec3& a = polytope.corners[e[0]];
    const Vec3& b = polytope.corners[e[1]];
    if ((a.x() - x) * (b.x() - x) > 0.0) continue;
    if (a.x() == b.x()) {
      yMin = std::min({yMin, a.y(), b.y()});
      yMax = std::max({yMax, a.y(), b.y()});
    } else {
      const double y = a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
      yMin = std::min(yMin, y);
      yMax = std::max(yMax, y);
    }
  }
  return yMin < yMax;
}

/// Crossing-number point-in-polygon test with the half-open rule (an edge counts when
/// exactly one end is strictly above y). Each edge's answer depends only on its two end
/// points, ordered canonically, so the two faces sharing an edge always agree: the number
/// of faces of a closed surface containing any point is even, whatever the rounding.
bool insideProjectedLoop(const std::vector<Eigen::Vector2d>& loop, double x, double y) {
  bool inside = false;
  const size_t m = loop.size();
  for (size_t k = 0; k < m; ++k) {
    const Eigen::Vector2d& p = loop[k];
    const Eigen::Vector2d& q = loop[(k + 1) % m];
    if ((p.y() > y) == (q.y() > y)) continue;
    const Eigen::Vector2d& low = p.y() < q.y() ? p : q;
    const Eigen::Vector2d& high = p.y() < q.y() ? q : p;
    const double xCross = low.x() + (y - low.y()) / (high.y() - low.y()) * (high.x() - low.x());
    if (x < xCross) inside = !inside;
  }
  return inside;
}

/// Merge intervals (sorted here by lower end) and integrate 1, z, z² over their union;
/// record which interval ends bound it.
ColumnMoments mergedMoments(std::vector<ZInterval>& intervals, std::vector<std::array<int, 2>>& providers) {
  ColumnMoments m;
  providers.clear();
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
    providers.push_back({2 * loOwner, 2 * hiOwner + 1});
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

}  // namespace

Capsule makeCapsule(const Vec3& a, const Vec3& b) {
  Capsule c;
  c.a = a;
  c.b = b;
  c.length = (b - a).norm();
  if (c.length > 1e-300) {
    c.axis = (b - a) / c.length;
  } else {
    c.length = 0.0;
    c.axis = Vec3::UnitZ();
  }
  return c;
}

bool ballLineInterval(const Vec3& centre, double radius, double x, double y, ZInterval& out) {
  const double dx = x - centre.x(), dy = y - centre.y();
  const double halfChord2 = radius * radius - dx * dx - dy * dy;
  if (!(halfChord2 > 0.0)) return false;
  const double h = std::sqrt(halfChord2), slope = dy / h;  // d(halfChord)/dy = -dy/h
  out = {centre.z() - h, centre.z() + h, 0, 0, slope, -slope, -1};
  return true;
}

bool capsuleLineInterval(const Capsule& capsule, double radius, double x, double y, ZInterval& out) {
  // The capsule is convex and the union of its two end balls and its finite cylinder, so
  // the line meets it in the hull of the (up to three) pieces' intervals.
  // Pieces: 0 ball a, 1 ball b, 2 cylinder, 3 cylinder end plane.
  ZInterval hull{kInfinity, -kInfinity, 0, 0, 0.0, 0.0, -1};
  ZInterval piece;
  if (ballLineInterval(capsule.a, radius, x, y, piece)) extendHull(hull, piece);
  if (ballLineInterval(capsule.b, radius, x, y, piece)) {
    piece.loPiece = piece.hiPiece = 1;
    extendHull(hull, piece);
  }
  if (capsule.length > 0.0) {
    // Point p(z) = (x, y, z); w = p - a = w0 + z e_z. Axial coordinate s(z) = s0 + z u_z in
    // [0, length]; squared distance to the axis |w0 - s0 u + z (e_z - u_z u)|² <= R², i.e.
    // A z² + 2 B z + C <= 0 with A = 1 - u_z² = u_x² + u_y² (no cancellation), B = q0_z.
    const Vec3& u = capsule.axis;
    const Vec3 w0(x - capsule.a.x(), y - capsule.a.y(), -capsule.a.z());
    const double s0 = w0.dot(u);
    const Vec3 q0 = w0 - s0 * u;
    const double A = u.x() * u.x() + u.y() * u.y();
    const double B = q0.z();
    const double C = q0.squaredNorm() - radius * radius;
    double lo = -kInfinity, hi = kInfinity, loSlope = 0.0, hiSlope = 0.0;
    std::int64_t loPiece = 2, hiPiece = 2;
    bool hit = true;
    if (A > 0.0) {
      const double discriminant = B * B - A * C;
      if (discriminant > 0.0) {
        const double q = -(B + std::copysign(std::sqrt(discriminant), B));  // stable roots q/A, C/q
        const double r1 = q / A, r2 = C / q;
        lo = std::min(r1, r2);
        hi = std::max(r1, r2);
        // Implicit derivative of A z² + 2B z + C = 0: dB/dy = -u_y u_z, dC/dy = 2 q0·(e_y - u_y u).
        const double dB = -u.y() * u.z(), dC = 2.0 * (q0.y() - u.y() * q0.dot(u));
        loSlope = -(2.0 * dB * lo + dC) / (2.0 * (A * lo + B));
        hiSlope = -(2.0 * dB * hi + dC) / (2.0 * (A * hi + B));
      } else {
        hit = false;
      }
    } else if (C > 0.0) {
      hit = false;  // axis parallel to the line, line outside the cylinder
    }
    if (hit) {
      const double uz = u.z();
      double enter = -kInfinity, exit = kInfinity;  // the axial range [0, length]
      if (uz > 0.0) {
        enter = -s0 / uz;
        exit = (capsule.length - s0) / uz;
      } else if (uz < 0.0) {
        enter = (capsule.length - s0) / uz;
        exit = -s0 / uz;
      } else if (s0 < 0.0 || s0 > capsule.length) {
        hit = false;
      }
      const double axialSlope = uz != 0.0 ? -u.y() / uz : 0.0;  // the end planes s = const
      if (enter > lo) {
        lo = enter;
        loPiece = 3;
        loSlope = axialSlope;
      }
      if (exit < hi) {
        hi = exit;
        hiPiece = 3;
        hiSlope = axialSlope;
      }
      if (hit && lo < hi) extendHull(hull, {lo, hi, loPiece, hiPiece, loSlope, hiSlope, -1});
    }
  }
  if (!(hull.lo < hull.hi)) return false;
  out = hull;
  return true;
}

bool polytopeLineInterval(const ConvexPolytope& polytope, double x, double y, ZInterval& out) {
  double lo = -kInfinity, hi = kInfinity;
  std::int64_t loPlane = 0, hiPlane = 0;
  for (size_t k = 0; k < polytope.halfSpaces.size(); ++k) {
    // normal·(x, y, z) <= offset  <=>  n_z z <= slack
    const HalfSpace& h = polytope.halfSpaces[k];
    const double slack = h.offset - h.normal.x() * x - h.normal.y() * y;
    const double nz = h.normal.z();
    if (nz > 0.0) {
      if (slack / nz < hi) {
        hi = slack / nz;
        hiPlane = static_cast<std::int64_t>(k);
      }
    } else if (nz < 0.0) {
      if (slack / nz > lo) {
        lo = slack / nz;
        loPlane = static_cast<std::int64_t>(k);
      }
    } else if (slack < 0.0) {
      return false;
    }
    if (!(lo < hi)) return false;
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) return false;  // cannot happen for a bounded polytope
  const Vec3& nLo = polytope.halfSpaces[loPlane].normal;
  const Vec3& nHi = polytope.halfSpaces[hiPlane].normal;
  out = {lo, hi, loPlane, hiPlane, -nLo.y() / nLo.z(), -nHi.y() / nHi.z(), -1};
  return true;
}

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
  // points). The surface of a convex R-shape is made of flat face patches (face + R n),
  // cylinder patches (edge + R m, m in the edge's normal cone) and ball patches; the plane
  // meets a new piece at a patch corner (v + R n), at the x-extreme of a rim arc (v + R m
  // with m = ±(e_x - u_x u)/|..| in the normal cone), or at the extents. A non-convex union
  // also exposes balls and rims elsewhere, and its primitives' intersection curves fold at
  // x found by bisection only: all of v, v ± R and the rims' extremes are added.
  std::vector<double> points = {xMin_, xMax_};
  for (const ConvexPolytope& slab : slabs_)
    for (const Vec3& c : slab.corners) points.push_back(c.x());
  if (!convex_)
    for (const Vec3& v : shape.vertices) points.insert(points.end(), {v.x() - R, v.x(), v.x() + R});
  for (int e = 0; e < shape.edgeCount(); ++e) {
    const Capsule& c = capsules_[e];
    const Vec3 toward = Vec3::UnitX() - c.axis.x() * c.axis;  // in the rim's plane
    if (!(toward.norm() > 1e-12)) continue;                      // edge along x: its rims are not folds
    const double rim = R * toward.norm();
    const Vec3 m = toward.normalized();
    for (double side : {1.0, -1.0}) {
      bool inNormalCone = true;  // m·(direction from the edge into face f) <= 0 for every face f at e
      const Vec3& v0 = shape.vertices[shape.edges[e][0]];
      const Vec3& v1 = shape.vertices[shape.edges[e][1]];
      for (const EdgeFace& ef : shape.edgeFaces[e]) {
        const Vec3 inward = ef.inwardSign * shape.faces[ef.face].normal.cross(v1 - v0);
        inNormalCone = inNormalCone && side * m.dot(inward) <= 0.0;
      }
      if (inNormalCone || !convex_) points.insert(points.end(), {c.a.x() + side * rim, c.b.x() + side * rim});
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

  if (hasConvexInterior_) {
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
    s.intervals.push_back({s.crossings[k].first, s.crossings[k + 1].first, pieceId(interiorOrdinal_, s.crossings[k].second),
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
        if (hasConvexInterior_) hit = polytopeLineInterval(convexInterior_, s.x, y, interval);
        else appendInteriorIntervals(s, y, source);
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
  return mergedMoments(s.intervals, s.providers);
}

}  // namespace rdem
