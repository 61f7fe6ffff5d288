// Where a line parallel to z meets an R-shape, exactly: the R-shape is split into convex
// primitives (edge capsules, balls at vertices without edges, face slabs, and the interior
// of a solid polyhedron); a line meets each convex primitive in one interval, computed in
// closed form, and the union of those intervals is merged exactly. Used by
// geometry/mass_properties.cpp, which integrates the per-line moments over the (x, y) plane.
//
// Frame: the shape's own frame, as given; lines are {(x, y, z) : z real}.
// Invariant: every point of the R-shape lies in at least one primitive and every primitive
// lies in the R-shape (a capsule is the union of its two end balls and its cylinder, so the
// balls of vertices that carry an edge are not repeated).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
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

/// ∫dz, ∫z dz and ∫z² dz over the part of one line parallel to z inside the shape, and a
/// hash of the union's structure: which primitive piece gives each end of each merged
/// interval. Where the structure is the same, the moments are analytic in (x, y); kinks,
/// square-root edges and jumps are where it changes.
struct ColumnMoments {
  double length = 0.0;
  double first = 0.0;
  double second = 0.0;
  std::uint64_t structure = 0;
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

/// The primitives active on one plane x = const, each with its shadow [yMin, yMax] (the
/// y-range of lines of that plane that can meet it); the y-intervals covered by shadows;
/// and inside them the shadow ends, where the integrand may have a square-root edge or a
/// jump if the primitive is exposed there. Scratch buffers make evaluation allocation-free.
struct ShapeSlice {
  enum class Kind { Ball, Capsule, Polytope, Interior };
  struct Active {
    Kind kind;
    int index;
    double yMin, yMax;
  };
  double x = 0.0;
  std::vector<Active> active;
  std::vector<Active> interiorFaces;  ///< non-convex interior: faces with their shadows
  std::vector<std::array<double, 2>> components;  ///< covered y-intervals, sorted, disjoint
  std::vector<double> candidates;                 ///< shadow ends inside the components, sorted
  std::vector<double> breakpoints;
  std::vector<ZInterval> intervals;  ///< of the last line evaluated, sorted by lower end
  /// The union's boundary ends on the last line: per merged interval, its lower end's and
  /// its upper end's (index in `intervals`, 0 for lo / 1 for hi).
  std::vector<std::array<int, 2>> providers;
  std::vector<std::pair<double, int>> crossings;  ///< (z, face) of the interior's faces
};

/// The primitive decomposition of one shape and the exact union along lines.
class ShapeColumns {
 public:
  explicit ShapeColumns(const Shape& shape);

  /// Sorted x where the outer integrand may be non-smooth, first and last being the
  /// shape's x-extent: vertex x, x ± R, and where cylinder rims and face slabs start.
  std::vector<double> xBreakpoints() const;

  /// Fill `slice` for the plane x. A convex R-shape has one component and no candidates
  /// (its shadow ends inside are hidden).
  void slice(double x, ShapeSlice& slice) const;

  /// Moments of the union along the line (slice.x, y).
  ColumnMoments columnMoments(ShapeSlice& slice, double y) const;

  /// True when the R-shape is known to be convex (one interval per line).
  bool convex() const { return convex_; }

  /// A length of the shape's size (skeleton size + 2R), for tolerances.
  double size() const { return scale_ + 2.0 * radius_; }

 private:
  // A face of a non-convex solid, for the even-odd ray-crossing test.
  struct InteriorFace {
    std::vector<Eigen::Vector2d> loop;  // projected on (x, y)
    Vec3 normal;
    double offset = 0.0;
    double xMin = 0.0, xMax = 0.0, zMin = 0.0, zMax = 0.0;
  };

  void appendInteriorIntervals(ShapeSlice& slice, double y, int source) const;

  double radius_ = 0.0;
  int interiorOrdinal_ = 0;  // primitive ordinals: balls, capsules, slabs, then the interior
  double scale_ = 0.0;  // skeleton size, for tolerances
  double xMin_ = 0.0, xMax_ = 0.0;
  std::vector<Vec3> balls_;
  std::vector<Capsule> capsules_;
  std::vector<Capsule> capsuleShadows_;  // capsule (x, y) -> (x, 0, y): its section by y = 0 is the shadow
  std::vector<ConvexPolytope> slabs_;
  bool hasConvexInterior_ = false;
  ConvexPolytope convexInterior_;
  std::vector<InteriorFace> interiorFaces_;
  std::vector<double> xBreakpoints_;
  bool convex_ = false;
};

}  // namespace rdem
