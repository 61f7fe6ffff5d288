// The primitive decomposition of an R-shape and the exact union of its primitives along
// lines parallel to z: the R-shape is the union of convex primitives (edge capsules, balls
// at vertices without edges, face slabs, and the interior of a solid polyhedron), each met
// by a line in one interval (geometry/line_intervals.hpp); the intervals are merged
// exactly. Used by geometry/slice_integrator.hpp and geometry/mass_properties.cpp.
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

#include "geometry/line_intervals.hpp"
#include "geometry/shape.hpp"

namespace rdem {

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
  std::vector<Active> interiorFaces;              ///< non-convex interior: faces with their shadows
  std::vector<std::array<double, 2>> components;  ///< covered y-intervals, sorted, disjoint
  std::vector<double> candidates;                 ///< shadow ends inside the components, sorted
  std::vector<double> breakpoints;                ///< scratch
  std::vector<ZInterval> intervals;               ///< of the last line evaluated (sorted by lower end unless convex)
  std::vector<std::pair<double, int>> crossings;  ///< (z, face) of the interior's faces
};

/// The primitive decomposition of one shape and the exact union along lines.
class ShapeColumns {
 public:
  explicit ShapeColumns(const Shape& shape);

  /// Sorted x where the section by the plane x may change structure, first and last being
  /// the shape's x-extent: face patch corners and exposed ball and rim extremes.
  std::vector<double> xBreakpoints() const;

  /// Fill `slice` for the plane x. A convex R-shape has one component and no candidates
  /// (its shadow ends inside are hidden).
  void slice(double x, ShapeSlice& slice) const;

  /// Moments of the union along the line (slice.x, y); its intervals stay in the slice.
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
  double scale_ = 0.0;       // skeleton size, for tolerances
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
