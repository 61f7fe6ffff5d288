// A second, finer Verlet list: the candidate sub-element pairs (contact/feature_pairs) of
// every grain pair of the broad phase, built with the same skin s, so that a step examines
// a handful of feature pairs per grain pair instead of all of them (81 for two hexapods).
// Valid while the two largest displacements of any skeleton point (bounded per grain by
// its vertices' and its centre's) since the build sum to less than s: then no feature
// pair left out can have come within reach. Rotations count, not only translations.
// Between builds it also keeps how far each grain has travelled (the sum of its vertices'
// largest displacement at each step) and, per candidate, the travel below which it cannot
// touch (CandidateSkips in contact/narrow_phase.hpp), so that the narrow phase passes over
// the candidates that were found out of reach and cannot have closed the gap since.
#pragma once

#include <utility>
#include <vector>

#include "contact/feature_pairs.hpp"
#include "contact/narrow_phase.hpp"
#include "contact/posed_shape.hpp"
#include "support/parallel.hpp"

namespace rdem {

class FeaturePairList {
 public:
  /// Candidates within skin + range, valid while displacements stay below the skin.
  void setSkin(double skin, double range = 0.0) {
    skin_ = skin;
    range_ = range;
  }
  double skin() const { return skin_; }

  /// True when the skeletons may have moved enough since the last build to bring a
  /// feature pair that is not a candidate into contact (or there was no build yet).
  /// `imageShift`: how far the periodic images have moved relative to their grains since
  /// the build (a deforming cell's |size - size at build|; 0 otherwise), added to the
  /// relative displacement of every pair.
  /// The grains' displacements since the build are computed here unless the stage that
  /// posed them recorded them (recordDisplacement for every grain, then
  /// setDisplacementsRecorded(true)).
  bool needsRebuild(const PosedShapeCache& posed, double imageShift = 0.0);
  /// The largest squared displacement of grain g's centre and skeleton points since the
  /// build, kept for needsRebuild; only while builtForLayout(posed).
  void recordDisplacement(int g, const PosedShapeCache& posed) {
    const std::vector<Vec3>& vertices = posed.allVertices();
    double d2 = (posed.centers()[g] - centersAtBuild_[g]).squaredNorm();
    const int end = g + 1 < posed.size() ? posed.vertexOffset(g + 1) : static_cast<int>(vertices.size());
    for (int v = posed.vertexOffset(g); v < end; ++v)
      d2 = std::max(d2, (vertices[v] - verticesAtBuild_[v]).squaredNorm());
    displacement_[g] = d2;
  }
  /// Whether the build's grains and skeleton points are as many as `posed`'s.
  bool builtForLayout(const PosedShapeCache& posed) const {
    return static_cast<int>(centersAtBuild_.size()) == posed.size() &&
           verticesAtBuild_.size() == posed.allVertices().size();
  }
  /// Whether every grain's displacement has been recorded at the current poses (the posing
  /// stage says so after each pass, true or false).
  void setDisplacementsRecorded(bool recorded) { displacementsRecorded_ = recorded; }

  /// Candidates of every pair (i, j) of `pairs` at the current poses, on threads; the
  /// result does not depend on the thread count. In a periodic cell, pair p is i with the
  /// image images[p] of j (empty `images`: no periodic axis).
  void build(const std::vector<std::pair<int, int>>& pairs, const PosedShapeCache& posed,
             const std::vector<LatticeImage>& images = {}, const PeriodicLattice& lattice = {});

  /// Whether the list was built for `grains` grains (and keeps their travel).
  bool builtFor(int grains) const { return static_cast<int>(travel_.size()) == grains; }
  /// Grain g has moved no skeleton point by more than `distance` since its last step.
  void addTravel(int g, double distance) { travel_[g] += distance; }
  /// Examine every candidate every step (skips off: for tests and benchmarks).
  void setSkipping(bool on) { skipping_ = on; }
  bool skipping() const { return skipping_; }
  /// Whether pair p (grains i and j) may touch: false when every one of its candidates is
  /// still out of reach (it then needs no examination).
  bool mayTouch(size_t pair, int i, int j) const { return !skipping_ || travel_[i] + travel_[j] >= pairUntil_[pair]; }
  /// The skips of pair p for findContacts (when skipping()); after the call,
  /// recordSkips(p, skips) keeps what it learnt.
  CandidateSkips skipsOf(size_t pair, int i, int j) {
    return {travel_[i] + travel_[j], until_.data() + begin_[pair], 0.0};
  }
  void recordSkips(size_t pair, const CandidateSkips& skips) { pairUntil_[pair] = skips.pairUntil; }

  const FeaturePair* begin(size_t pair) const { return candidates_.data() + begin_[pair]; }
  const FeaturePair* end(size_t pair) const { return candidates_.data() + begin_[pair + 1]; }
  size_t size() const { return candidates_.size(); }
  long rebuildCount() const { return rebuilds_; }

 private:
  double skin_ = 0.0, range_ = 0.0;
  bool skipping_ = true;
  long rebuilds_ = 0;
  std::vector<double> travel_;     // per grain, since the build
  std::vector<double> until_;      // per candidate (CandidateSkips::until)
  std::vector<double> pairUntil_;  // per pair, the smallest of its candidates
  std::vector<FeaturePair> candidates_;
  std::vector<size_t> begin_{0};
  std::vector<Vec3> verticesAtBuild_, centersAtBuild_;
  std::vector<double> displacement_;  // per grain, recordDisplacement's
  bool displacementsRecorded_ = false;
  std::vector<PerThread<std::vector<FeaturePair>>> threadCandidates_;
  std::vector<PerThread<std::vector<size_t>>> threadCounts_;
  std::vector<PerThread<std::vector<Vec3>>> threadImages_;  // a periodic image's posed vertices
};

}  // namespace rdem
