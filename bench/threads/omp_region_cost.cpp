// The fixed cost of an OpenMP parallel region and of a barrier on this machine, for the
// "What bounds two threads" paragraph of BENCHMARKS.md: an empty region and an empty
// worksharing loop, each opened 20 000 times, and the same with a pass over 8 385 x 3 doubles
// (a per-grain stage's size). Prints microseconds per region and per barrier.
#include <omp.h>

#include <cstdio>
#include <vector>

int main() {
  std::vector<double> values(8385 * 3, 1.0);
  constexpr int kRepeats = 20000;
  for (const bool work : {false, true}) {
    const long n = work ? static_cast<long>(values.size()) : 0L;
    const double regionStart = omp_get_wtime();
    for (int r = 0; r < kRepeats; ++r) {
#pragma omp parallel for schedule(static)
      for (long k = 0; k < n; ++k) values[k] = values[k] * 1.0000001 + 1e-9;
    }
    const double regionEnd = omp_get_wtime();
#pragma omp parallel
    for (int r = 0; r < kRepeats; ++r) {
#pragma omp for schedule(static)
      for (long k = 0; k < n; ++k) values[k] = values[k] * 1.0000001 + 1e-9;
    }
    const double barrierEnd = omp_get_wtime();
    std::printf("%d,%s,%.2f,%.2f\n", omp_get_max_threads(), work ? "pass over 25155 doubles" : "empty",
                (regionEnd - regionStart) / kRepeats * 1e6, (barrierEnd - regionEnd) / kRepeats * 1e6);
  }
  return values[0] > 0.0 ? 0 : 1;
}
