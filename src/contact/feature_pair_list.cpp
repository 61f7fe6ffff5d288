#include "contact/feature_pair_list.hpp"

#include <algorithm>
#include <cmath>

#include "contact/verlet_criterion.hpp"
#include "support/parallel.hpp"

namespace rdem {

bool FeaturePairList::needsRebuild(const PosedShapeCache& posed, double imageShift) {
  const int n = posed.size();
  const bool recorded = displacementsRecorded_;
  displacementsRecorded_ = false;
  if (static_cast<int>(centersAtBuild_.size()) != n) return true;
  if (!recorded) parallelFor(n, [&](long g) { recordDisplacement(static_cast<int>(g), posed); });
  return twoLargestDisplacements(n, [&](long g) { return displacement_[g]; }) + imageShift >= skin_;
}

void FeaturePairList::build(const std::vector<std::pair<int, int>>& pairs, const PosedShapeCache& posed,
                            const std::vector<LatticeImage>& images, const PeriodicLattice& lattice) {
  ++rebuilds_;
  verticesAtBuild_ = posed.allVertices();
  centersAtBuild_ = posed.centers();
  displacement_.resize(centersAtBuild_.size());
  displacementsRecorded_ = false;
  const long count = static_cast<long>(pairs.size());
  const int maxThreads = omp_get_max_threads();
  if (static_cast<int>(threadCandidates_.size()) < maxThreads) {
    threadCandidates_.resize(maxThreads);
    threadCounts_.resize(maxThreads);
    threadImages_.resize(maxThreads);
  }
  // Contiguous slices of the pairs, one per thread, concatenated in order.
  const int threadsUsed = parallelSlices(count, [&](int t, int threads) {
    std::vector<FeaturePair>& mine = threadCandidates_[t].value;
    std::vector<size_t>& counts = threadCounts_[t].value;
    mine.clear();
    counts.clear();
    for (long p = sliceBegin(count, t, threads); p < sliceBegin(count, t + 1, threads); ++p) {
      const size_t before = mine.size();
      std::vector<Vec3>& imageVertices = threadImages_[t].value;
      const PosedShape j = images.empty() || isOrigin(images[p])
                               ? posed.view(pairs[p].second)
                               : translated(posed.view(pairs[p].second), lattice.shift(images[p]), imageVertices);
      findFeaturePairs(posed.view(pairs[p].first), j, skin_ + range_, mine);
      counts.push_back(mine.size() - before);
    }
  });
  candidates_.clear();
  begin_.assign(1, 0);
  for (int t = 0; t < threadsUsed; ++t) {
    candidates_.insert(candidates_.end(), threadCandidates_[t].value.begin(), threadCandidates_[t].value.end());
    for (size_t c : threadCounts_[t].value) begin_.push_back(begin_.back() + c);
  }
  // Nothing is known yet of the new candidates: every one is examined at the next step.
  travel_.assign(posed.size(), 0.0);
  until_.assign(candidates_.size(), 0.0);
  pairUntil_.assign(pairs.size(), 0.0);
}

}  // namespace rdem
