// The boxes that split a run's domain between MPI ranks (distributed/): rank r owns the grains
// whose centre lies in its box, and keeps copies (ghosts) of the grains of other ranks within
// a halo width of it. Two ways to cut: a regular grid, or a recursive coordinate bisection of
// the grains' centres (equal counts per box, to one grain: the load balance). Pure geometry,
// no MPI: the same boxes on every rank. Cuts are kept in the domain's unit coordinates
// u = (x - lower) / extent; along a periodic axis the boxes tile the cell [lower, lower +
// extent) and distances wrap; along an open axis the outer boxes reach to infinity, so that
// every point has one owner.
#pragma once

#include <array>
#include <vector>

#include "geometry/math.hpp"

namespace rdem {

/// The factorisation counts[0] x counts[1] x counts[2] = ranks whose boxes, cut from a domain
/// of edge lengths `extent`, have the least total interface area (the ghosts' volume per
/// halo width); ties go to the fewest boxes along x, then along y. extent: > 0 on every axis.
/// An axis that is not `cuttable` keeps one box (a sheared cell's x: its images slide along it).
std::array<int, 3> gridCountsFor(int ranks, const Vec3& extent,
                                 const std::array<bool, 3>& cuttable = {true, true, true});

class DomainBoxes {
 public:
  /// One box, the whole space.
  DomainBoxes();
  /// The domain [lower, lower + extent) cut into counts boxes, rank of box (a, b, c) =
  /// a + counts[0] (b + counts[1] c); along the axes `periodic` it is the periodic cell
  /// (lower its origin, extent its size). An extent that is not > 0 (every centre in one
  /// plane) is taken as 1.
  static DomainBoxes grid(const Vec3& lower, const Vec3& extent, const std::array<int, 3>& counts,
                          const std::array<bool, 3>& periodic);
  /// Recursive coordinate bisection (Berger and Bokhari 1987) of `centres` into `ranks`
  /// boxes: each region is cut across the axis along which its centres spread the most, so
  /// that its two sides hold centres in proportion to their ranks (floor(P/2) and the rest).
  /// Every box then holds the same number of centres to one (ties at a cut aside). The
  /// result depends only on the centres and their order. Only `cuttable` axes are cut.
  static DomainBoxes bisection(const Vec3& lower, const Vec3& extent, const std::array<bool, 3>& periodic, int ranks,
                               const std::vector<Vec3>& centres,
                               const std::array<bool, 3>& cuttable = {true, true, true});

  int rankCount() const { return static_cast<int>(boxes_.size()); }
  /// The rank that owns a grain centred at x (x need not be wrapped into the cell).
  int owner(const Vec3& x) const;
  /// Distance from x to rank r's box: 0 inside; along a periodic axis the shortest over the
  /// images of x; along an open axis an outer box has no outer face.
  double distance(const Vec3& x, int rank) const;
  /// The same cuts in the domain of a periodic cell that changed origin or size (a
  /// pressure-controlled cell): the periodic axes take `lower` and `extent`.
  void follow(const Vec3& lower, const Vec3& extent);

 private:
  /// A node of the tree of cuts: below (u[axis] < cut) and above it, or a leaf (axis -1).
  struct Node {
    int axis = -1;
    double cut = 0.0;
    int below = -1, above = -1, rank = -1;
  };
  /// A rank's box in unit coordinates; an open axis's outer faces at -inf and +inf.
  struct Box {
    Vec3 lo, hi;
  };
  DomainBoxes(const Vec3& lower, const Vec3& extent, const std::array<bool, 3>& periodic);
  /// x in unit coordinates, wrapped into [0, 1) along the periodic axes.
  Vec3 unit(const Vec3& x) const;
  int splitGrid(const std::array<int, 3>& from, const std::array<int, 3>& to, const std::array<int, 3>& counts);
  int splitCentres(std::vector<Vec3>& u, size_t first, size_t last, int rank0, int ranks, Box region,
                   const std::array<bool, 3>& cuttable);
  int leaf(int rank, const Box& box);

  Vec3 lower_ = Vec3::Zero(), extent_ = Vec3::Ones();
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<Node> nodes_;  ///< nodes_[0] is the root
  std::vector<Box> boxes_;   ///< per rank
};

}  // namespace rdem
