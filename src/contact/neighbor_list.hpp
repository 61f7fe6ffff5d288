// Broad phase: a Verlet list of the grain pairs (i < j) whose bounding spheres (centred on
// the centres of mass, so rotation-invariant) come within `skin` of each other, built in
// O(N) with a uniform cell grid. It stays valid, i.e. never misses a touching pair, while
// the two largest displacements since the build sum to less than the skin.
// In a periodic cell (geometry/periodic_lattice) the grid wraps along the periodic axes and
// each pair is (i, the image of j nearest to i), its image kept beside it; grains must be
// inside the cell at the build, and the cell at least twice a pair's reach along each
// periodic axis (so that a grain meets at most one image of another, and none of itself).
#pragma once

#include <utility>
#include <vector>

#include "geometry/math.hpp"
#include "geometry/periodic_lattice.hpp"

namespace rdem {

class NeighborList {
 public:
  /// Lists the pairs within skin + range, valid while displacements stay below the skin
  /// (range: the largest gap at which contacts act, e.g. a cohesion's cut-off).
  void setSkin(double skin, double range = 0.0) {
    skin_ = skin;
    range_ = range;
  }
  double skin() const { return skin_; }

  /// True when grains may have moved enough since the last build to miss a contact.
  bool needsRebuild(const std::vector<Vec3>& positions) const;

  /// Throws std::domain_error when a position is not finite (the grid cannot hold it), or
  /// when the periodic cell is narrower than twice the largest reach along a periodic axis.
  void build(const std::vector<Vec3>& positions, const std::vector<double>& boundingRadii,
             const PeriodicLattice& lattice = {});

  /// Candidate pairs, sorted by (i, j), i < j.
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  /// Per pair, the image of j it pairs i with (all 0 without periodic axes).
  const std::vector<LatticeImage>& images() const { return images_; }
  /// The pairs grain g belongs to, in increasing pair order: entries
  /// [pairsOfGrainBegin()[g], pairsOfGrainBegin()[g + 1]) of pairsOfGrain(), each
  /// 2 * pair + (g is the pair's j ? 1 : 0). Lets forces be gathered grain by grain.
  const std::vector<int>& pairsOfGrainBegin() const { return pairsOfGrainBegin_; }
  const std::vector<int>& pairsOfGrain() const { return pairsOfGrain_; }
  long rebuildCount() const { return rebuilds_; }

 private:
  void indexPairsByGrain(int grains);
  double skin_ = 0.0, range_ = 0.0;
  long rebuilds_ = 0;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<LatticeImage> images_;
  std::vector<Vec3> positionsAtBuild_;
  std::vector<int> pairsOfGrainBegin_, pairsOfGrain_;
  // Cell grid scratch (kept between builds to avoid reallocation).
  std::vector<int> cellOfGrain_, cellStart_, grainsByCell_, candidates_, nearbyCells_;
  std::vector<std::pair<int, LatticeImage>> partners_;
};

}  // namespace rdem
