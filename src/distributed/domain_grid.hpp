// The regular grid that splits a run's domain between MPI ranks (distributed/): rank r owns
// the grains whose centre lies in its box, and keeps copies (ghosts) of the grains of other
// ranks within a halo width of it. Pure geometry, no MPI: the same grid on every rank.
// Along a periodic axis the boxes tile the cell [origin, origin + size) and distances wrap;
// along an open axis the outer boxes reach to infinity, so that every point has one owner.
#pragma once

#include <array>

#include "geometry/math.hpp"
#include "geometry/periodic_lattice.hpp"

namespace rdem {

/// The factorisation counts[0] x counts[1] x counts[2] = ranks whose boxes, cut from a domain
/// of edge lengths `extent`, have the least total interface area (the ghosts' volume per
/// halo width); ties go to the fewest boxes along x, then along y. extent: > 0 on every axis.
std::array<int, 3> gridCountsFor(int ranks, const Vec3& extent);

class DomainGrid {
 public:
  DomainGrid() = default;
  /// The domain [lower, lower + extent) cut into counts boxes; along the axes `periodic` it is
  /// the periodic cell (lower its origin, extent its size). An extent that is not > 0 (every
  /// centre in one plane) is taken as 1.
  DomainGrid(const Vec3& lower, const Vec3& extent, const std::array<int, 3>& counts,
             const std::array<bool, 3>& periodic);

  int rankCount() const { return counts_[0] * counts_[1] * counts_[2]; }
  const std::array<int, 3>& counts() const { return counts_; }
  /// The rank of box (a, b, c): a + counts[0] (b + counts[1] c).
  int rankOf(const std::array<int, 3>& box) const { return box[0] + counts_[0] * (box[1] + counts_[1] * box[2]); }
  std::array<int, 3> boxOf(int rank) const;
  /// The rank that owns a grain centred at x (x need not be wrapped into the cell).
  int owner(const Vec3& x) const;
  /// Distance from x to rank r's box: 0 inside; along a periodic axis the shortest over the
  /// images of x; along an open axis an outer box has no outer face.
  double distance(const Vec3& x, int rank) const;

 private:
  Vec3 lower_ = Vec3::Zero(), extent_ = Vec3::Ones();
  std::array<int, 3> counts_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
};

}  // namespace rdem
