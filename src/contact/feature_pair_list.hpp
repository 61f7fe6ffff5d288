// A second, finer Verlet list: the candidate sub-element pairs (contact/feature_pairs) of
// every grain pair of the broad phase, built with the same skin s, so that a step examines
// a handful of feature pairs per grain pair instead of all of them (81 for two hexapods).
// Valid while the two largest displacements of any skeleton point (bounded per grain by
// its vertices' and its centre's) since the build sum to less than s: then no feature
// pair left out can have come within reach. Rotations count, not only translations.
#pragma once

#include <utility>
#include <vector>

#include "contact/feature_pairs.hpp"
#include "contact/posed_shape.hpp"
#include "support/parallel.hpp"

namespace rdem {

class FeaturePairList {
 public:
  void setSkin(double skin) { skin_ = skin; }
  double skin() const { return skin_; }

  /// True when the skeletons may have moved enough since the last build to bring a
  /// feature pair that is not a candidate into contact (or there was no build yet).
  bool needsRebuild(const PosedShapeCache& posed);

  /// Candidates of every pair (i, j) of `pairs` at the current poses, on threads; the
  /// result does not depend on the thread count.
  void build(const std::vector<std::pair<int, int>>& pairs, const PosedShapeCache& posed);

  const FeaturePair* begin(size_t pair) const { return candidates_.data() + begin_[pair]; }
  const FeaturePair* end(size_t pair) const { return candidates_.data() + begin_[pair + 1]; }
  size_t size() const { return candidates_.size(); }
  long rebuildCount() const { return rebuilds_; }

 private:
  double skin_ = 0.0;
  long rebuilds_ = 0;
  std::vector<FeaturePair> candidates_;
  std::vector<size_t> begin_{0};
  std::vector<Vec3> verticesAtBuild_, centersAtBuild_;
  std::vector<double> displacement_;
  std::vector<PerThread<std::vector<FeaturePair>>> threadCandidates_;
  std::vector<PerThread<std::vector<size_t>>> threadCounts_;
};

}  // namespace rdem
