// Broad phase: a Verlet list of the grain pairs (i < j) whose bounding spheres (centred on
// the centres of mass, so rotation-invariant) come within `skin` of each other, built in
// O(N) with a uniform cell grid. It stays valid, i.e. never misses a touching pair, while
// the two largest displacements since the build sum to less than the skin.
#pragma once

#include <utility>
#include <vector>

#include "geometry/math.hpp"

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

  /// Throws std::domain_error when a position is not finite (the grid cannot hold it).
  void build(const std::vector<Vec3>& positions, const std::vector<double>& boundingRadii);

  /// Candidate pairs, sorted by (i, j), i < j.
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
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
  std::vector<Vec3> positionsAtBuild_;
  std::vector<int> pairsOfGrainBegin_, pairsOfGrain_;
  // Cell grid scratch (kept between builds to avoid reallocation).
  std::vector<int> cellOfGrain_, cellStart_, grainsByCell_, candidates_;
};

}  // namespace rdem
