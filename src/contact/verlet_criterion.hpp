// The Verlet-list validity rule shared by the grain-pair and the sub-element lists: a list
// built with skin s misses no contact while, for every pair, the two partners' displacements
// since the build sum to less than s; the two largest displacements bound every pair's sum.
#pragma once

#include <cmath>

namespace rdem {

/// Sum of the two largest of n displacements, given their squares by squared(k).
template <class SquaredDisplacement>
double twoLargestDisplacements(long n, SquaredDisplacement squared) {
  double first = 0.0, second = 0.0;
  for (long k = 0; k < n; ++k) {
    const double d2 = squared(k);
    if (d2 > first) {
      second = first;
      first = d2;
    } else if (d2 > second) {
      second = d2;
    }
  }
  return std::sqrt(first) + std::sqrt(second);
}

}  // namespace rdem
