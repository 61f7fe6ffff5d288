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

// Corners: the vertices projected on the face's plane, then moved by ±R·normal.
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

// The projection of a convex polytope is the convex hull of its projected edges, so the
// extreme crossings of the line x = const by projected edges bound its section.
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

// Half-open rule: an edge counts when exactly one end is strictly above y. Each edge's
// answer depends only on its two end points, ordered canonically, so the two faces sharing
// an edge always agree: the number of faces of a closed surface containing any point is
// even, whatever the rounding.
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

}  // namespace rdem
