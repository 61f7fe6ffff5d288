// Threading helpers shared by every stage, so that no stage opens an OpenMP region for a
// handful of items (a region has a fixed cost, even with one thread; two colliding grains
// must not pay it a dozen times per step) and every sum is reproducible.
//  - parallelFor(n, body): body(k) for k in [0, n), on threads when n >= kParallelWork.
//  - parallelSlices(n, body): body(t, threads) on each thread t; the caller splits n
//    items into `threads` contiguous slices and must not depend on `threads` otherwise.
//  - deterministicSum(n, term): the same bits for any thread count: the terms are added
//    in fixed blocks (independent of the threads), then the block sums in block order (an
//    OpenMP reduction would depend on how the loop was split).
#pragma once

#include <algorithm>
#include <type_traits>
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

/// One thread's own object (a buffer it appends to), alone on its cache lines: the
/// threads' vectors side by side in one array would share a line, and every append
/// (which writes the vector's end pointer) would then bounce it between the cores.
template <class T>
struct alignas(64) PerThread {
  T value;
};

/// First item of slice t of n items cut into `slices` contiguous slices.
inline long sliceBegin(long n, int t, int slices) { return n * t / slices; }

/// The additive zero of a sum's type: 0 for numbers, Zero() for Eigen vectors.
template <class T>
T zeroOf() {
  if constexpr (std::is_arithmetic_v<T>)
    return T(0);
  else
    return T::Zero();
}

/// term(k) returns a double, or a small fixed-size Eigen vector to sum several quantities
/// in one pass (each component gets the bits its own deterministicSum would).
template <class Term>
auto deterministicSum(long count, Term term) {
  using T = std::decay_t<decltype(term(0L))>;
  constexpr long kBlock = 4096;
  const long blocks = (count + kBlock - 1) / kBlock;
  if (blocks <= 1) {
    T s = zeroOf<T>();
    for (long k = 0; k < count; ++k) s += term(k);
    return s;
  }
  thread_local std::vector<T> partial;  // reused: no allocation per step
  partial.assign(blocks, zeroOf<T>());
  T* sums = partial.data();
  auto block = [&](long b) {
    T s = zeroOf<T>();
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
  T total = zeroOf<T>();
  for (long b = 0; b < blocks; ++b) total += sums[b];
  return total;
}

}  // namespace rdem
