// Where a line parallel to z meets one convex primitive of an R-shape, in closed form: a
// ball (quadratic), a capsule (the hull of its two balls' and its cylinder's intervals: a
// quadratic clipped by the end planes) and a convex polytope (Cyrus & Beck 1978 clipping
// against its half-spaces, used for face slabs and convex solid interiors). With the ends'
// slopes dz/dy along a plane x = const, and the pieces (ball, cylinder, plane k) they lie
// on. Used by geometry/shape_columns.hpp.
// Frame: the shape's own frame; lines are {(x, y, z) : z real}.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/math.hpp"
#include "geometry/shape.hpp"

namespace rdem {

/// The part [lo, hi] of a line parallel to z inside one primitive, with the pieces of the
/// primitive's surface its ends lie on (ball, cylinder, plane k...): the formula of each
/// end, and the ends' slopes dz/dy along the plane x = const. A convex primitive's section
/// by that plane is convex: hi(y) is concave, lo(y) convex.
struct ZInterval {
  double lo = 0.0;
  double hi = 0.0;
  std::int64_t loPiece = 0;
  std::int64_t hiPiece = 0;
  double loSlope = 0.0;
  double hiSlope = 0.0;
  int source = -1;  ///< index in ShapeSlice::active
};

/// The half-space normal·p <= offset.
struct HalfSpace {
  Vec3 normal;
  double offset = 0.0;
};

/// A bounded convex polytope: half-spaces for Cyrus-Beck clipping, corners and edges for
/// its shadow (its projection on the (x, y) plane is the hull of its projected edges).
struct ConvexPolytope {
  std::vector<HalfSpace> halfSpaces;
  std::vector<Vec3> corners;
  std::vector<std::array<int, 2>> edges;  ///< corner ids
  double xMin = 0.0, xMax = 0.0;
};

/// A segment [a, b] swept by a ball: the union of the balls at a and b and the cylinder
/// between them. A zero `length` means the two balls only (used for degenerate shadows).
struct Capsule {
  Vec3 a, b;
  Vec3 axis = Vec3::UnitZ();  ///< (b - a) / length
  double length = 0.0;
};

Capsule makeCapsule(const Vec3& a, const Vec3& b);

// Each returns false when the line (x, y, ·) misses the primitive (or only touches it).
bool ballLineInterval(const Vec3& centre, double radius, double x, double y, ZInterval& out);
bool capsuleLineInterval(const Capsule& capsule, double radius, double x, double y, ZInterval& out);
/// Cyrus & Beck (1978) clipping of the line against the polytope's half-spaces.
bool polytopeLineInterval(const ConvexPolytope& polytope, double x, double y, ZInterval& out);

/// The slab of a face: the face polygon extruded by ±R along its normal.
ConvexPolytope makeSlab(const Shape& shape, const Face& face, double radius);

/// The y-range [yMin, yMax] of the lines of the plane x meeting a convex polytope.
bool polytopeShadow(const ConvexPolytope& polytope, double x, double& yMin, double& yMax);

/// Crossing-number point-in-polygon test of (x, y) against a polygon of the (x, y) plane,
/// consistent between polygons sharing an edge.
bool insideProjectedLoop(const std::vector<Eigen::Vector2d>& loop, double x, double y);

}  // namespace rdem
