// The inner integral of the mass properties: over y, on one plane x = const, of the column
// moments (∫dz, ∫z dz, ∫z² dz) of an R-shape (geometry/shape_columns.hpp), times 1, y, y².
//
// The integrand is analytic except where the union's structure changes (which primitive
// pieces bound it): there it has kinks, square-root edges, or (for faces parallel to the
// lines) jumps. The y-range is cut at every such change, so that Gauss-Kronrod quadrature
// converges fast and its error estimate holds:
//  1. probe the structure on a grid and at both sides of each shadow end (the exact place
//     of a square-root edge or jump), and locate changes between differing probes by
//     bisection;
//  2. for a non-convex union, certify each segment: a change needs two interval ends to
//     cross, adjacent in z and not inside a third interval. A convex primitive's upper end
//     is concave in y and its lower end convex, so values and slopes at the range's two
//     ends bound them (chord and tangents) and bound how far such a pair could cross
//     inside. A range where that could matter (a crossing height above a hundredth of the
//     tolerance per unit width: an integrand error of h over at most the range) is bisected. Sampling alone misses
//     short excursions (an arm poking out of a gap between two probes) which cost errors far above 1e-9. (A convex
//     union has one interval per line, so no gaps; its probes have not been seen to miss.)
// One SliceIntegrator per thread; deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/adaptive_quadrature.hpp"
#include "geometry/shape_columns.hpp"

namespace rdem {

/// Integrated over y: length, y·length, y²·length, first, y·first, second.
using ColumnValues = quadrature::Values<6>;

class SliceIntegrator {
 public:
  explicit SliceIntegrator(const ShapeColumns& columns) : columns_(columns) {}

  /// The column moments integrated over y on the plane x, to the absolute tolerance per
  /// component. `adaptive` false: one panel per interval between shadow ends, no
  /// refinement (a pilot estimate).
  quadrature::Quadrature<6> integrate(double x, bool adaptive, const ColumnValues& tolerance);

 private:
  /// One primitive's interval on a line: values and slopes of its ends.
  struct Ends {
    bool present = false;
    double lo = 0.0, hi = 0.0, loSlope = 0.0, hiSlope = 0.0;
  };
  /// What the certification needs of one line.
  struct LineState {
    double y = 0.0;
    std::uint64_t structure = 0;
    std::vector<Ends> ends;  // per active primitive (interior excluded: never a boundary)
    struct Covering {
      int source;
      double lo, hi;
    };
    std::vector<Covering> intervals;  // all of them, the interior's included
  };
  struct Probe {
    double y;
    std::uint64_t structure;
    int candidate;  // probe beside candidate c: -(1 + index) below it, +(1 + index) above, else 0
  };

  std::uint64_t structureAt(double y);
  double lengthAt(double y);
  void lineState(double y, LineState& state);

  void probeStructure(double from, double to, std::vector<double>::const_iterator firstCandidate,
                      std::vector<double>::const_iterator endCandidate);
  void locateChanges(double lo, double hi, std::uint64_t loStructure, std::uint64_t hiStructure, double resolution);
  void appendCertifiedSegments(double from, double to, double resolution, int depth);
  /// How far an interval end could cross a relation on [a, b] without a probe seeing it
  /// (0: certainly not; infinite: the order differs at an end), from concavity bounds.
  double possibleViolation(const LineState& a, const LineState& b);

  const ShapeColumns& columns_;
  ShapeSlice slice_;
  std::vector<quadrature::Segment> segments_;
  std::vector<Probe> probes_;
  std::vector<double> changes_;
  std::vector<int> ends_;
  LineState first_, last_;
  double errorBudget_ = 0.0;  // acceptable possible violation (a height) on a certified range
};

}  // namespace rdem
