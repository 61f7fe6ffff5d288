// Threading helpers shared by every stage, so that no stage opens an OpenMP region for a
// handful of items (a region costs about 1.4 us on this machine even with one thread; two
// colliding grains must not pay it a dozen times per step) and every sum is reproducible.
//  - parallelFor(n, body): body(k) for k in [0, n), on threads when n >= kParallelWork.
//  - parallelSlices(n, body): body(t, threads) on each thread t; the caller splits n
//    items into `threads` contiguous slices and must not depend on `threads` otherwise.
//  - deterministicSum(n, term): the same bits for any thread count: the terms are added
//    in fixed blocks (independent of the threads), then the block sums in block order (an
//    OpenMP reduction would depend on how the loop was split).
#pragma once

#include <algorithm>
#include <vector>

#include <omp.h>

namespace rdem {

inline constexpr long kParallelWork = 512;

inline int threadsFor(long n) { return n < kParallelWork ? 1 : omp_get_max_threads(); }

template <class Body>
void parallelFor(long n, Body body) {
  if (threadsFor(n) == 1) {
    for (long k = 0; k < n; ++k) body(k);
    return;
  }
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n; ++k) body(k);
}

/// Returns the number of threads that ran.
template <class Body>
int parallelSlices(long n, Body body) {
  const int wanted = threadsFor(n);
  if (wanted == 1) {
    body(0, 1);
    return 1;
  }
  int used = 1;
#pragma omp parallel num_threads(wanted)
  {
#pragma omp single
    used = omp_get_num_threads();
    body(omp_get_thread_num(), used);
  }
  return used;
}

/// First item of slice t of n items cut into `slices` contiguous slices.
inline long sliceBegin(long n, int t, int slices) { return n * t / slices; }

template <class Term>
double deterministicSum(long count, Term term) {
  constexpr long kBlock = 4096;
  const long blocks = (count + kBlock - 1) / kBlock;
  if (blocks <= 1) {
    double s = 0.0;
    for (long k = 0; k < count; ++k) s += term(k);
    return s;
  }
  thread_local std::vector<double> partial;  // reused: no allocation per step
  partial.assign(blocks, 0.0);
  double* sums = partial.data();
  auto block = [&](long b) {
    double s = 0.0;
    const long end = std::min(count, (b + 1) * kBlock);
    for (long i = b * kBlock; i < end; ++i) s += term(i);
    sums[b] = s;
  };
  if (threadsFor(count) == 1) {
    for (long b = 0; b < blocks; ++b) block(b);
  } else {
#pragma omp parallel for schedule(static)
    for (long b = 0; b < blocks; ++b) block(b);
  }
  double total = 0.0;
  for (long b = 0; b < blocks; ++b) total += sums[b];
  return total;
}

}  // namespace rdem
