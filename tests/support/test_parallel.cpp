// The threading helpers of support/parallel.hpp: slices cover the items exactly once, in
// order, and weighted slices carry equal work to within one item.
#include <gtest/gtest.h>

#include <vector>

#include "support/parallel.hpp"

namespace rdem {
namespace {

std::vector<size_t> prefixOf(const std::vector<size_t>& counts) {
  std::vector<size_t> prefix{0};
  for (size_t c : counts) prefix.push_back(prefix.back() + c);
  return prefix;
}

TEST(WeightedSlices, CoverEveryItemOnceInOrder) {
  const std::vector<size_t> work = prefixOf({3, 0, 7, 1, 1, 12, 0, 0, 5, 2});
  const long n = 10;
  for (int slices = 1; slices <= 12; ++slices) {
    EXPECT_EQ(weightedSliceBegin(work, n, 0, slices), 0);
    EXPECT_EQ(weightedSliceBegin(work, n, slices, slices), n);
    for (int t = 0; t < slices; ++t)
      EXPECT_LE(weightedSliceBegin(work, n, t, slices), weightedSliceBegin(work, n, t + 1, slices));
  }
}

TEST(WeightedSlices, BalanceWorkNotItemCount) {
  // The first half of the items carries nine tenths of the work, as the dense side of a
  // packing can: equal item counts would give one thread nine times the other's work.
  std::vector<size_t> counts(1000, 1);
  for (int k = 0; k < 500; ++k) counts[k] = 17;
  const std::vector<size_t> work = prefixOf(counts);
  const long n = static_cast<long>(counts.size());
  for (int slices : {2, 3, 7}) {
    double total = 0.0;
    for (size_t c : counts) total += c + 1.0;
    for (int t = 0; t < slices; ++t) {
      const long begin = weightedSliceBegin(work, n, t, slices), end = weightedSliceBegin(work, n, t + 1, slices);
      double mine = 0.0;
      for (long k = begin; k < end; ++k) mine += counts[k] + 1.0;
      // Each boundary falls on the first item reaching its share, so a slice is off by
      // less than one item's cost (18) at either end.
      EXPECT_NEAR(mine, total / slices, 2 * 18.0) << slices << " slices, slice " << t;
    }
  }
}

TEST(WeightedSlices, EmptyWorkFallsBackToEqualCounts) {
  const std::vector<size_t> work(9, 0);  // eight items with no candidates: each costs one
  EXPECT_EQ(weightedSliceBegin(work, 8, 1, 2), 4);
  EXPECT_EQ(weightedSliceBegin(work, 8, 1, 4), 2);
}

}  // namespace
}  // namespace rdem
