#include "distributed/domain_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rdem {

std::array<int, 3> gridCountsFor(int ranks, const Vec3& extent) {
  if (ranks < 1) throw std::invalid_argument("a domain grid needs at least one rank");
  std::array<int, 3> best{ranks, 1, 1};
  double bestArea = 1e300;
  for (int nx = 1; nx <= ranks; ++nx) {
    if (ranks % nx) continue;
    for (int ny = 1; ny <= ranks / nx; ++ny) {
      if ((ranks / nx) % ny) continue;
      const int nz = ranks / nx / ny;
      // Interior faces: (nx - 1) planes of area Ey Ez along x, and so on.
      const double area =
          (nx - 1) * extent.y() * extent.z() + (ny - 1) * extent.x() * extent.z() + (nz - 1) * extent.x() * extent.y();
      if (area < bestArea * (1.0 - 1e-12)) {
        bestArea = area;
        best = {nx, ny, nz};
      }
    }
  }
  return best;
}

DomainGrid::DomainGrid(const Vec3& lower, const Vec3& extent, const std::array<int, 3>& counts,
                       const std::array<bool, 3>& periodic)
    : lower_(lower), extent_(extent), counts_(counts), periodic_(periodic) {
  for (int a = 0; a < 3; ++a) {
    if (counts[a] < 1) throw std::invalid_argument("a domain grid has at least one box per axis");
    if (!(extent[a] > 0.0)) extent_[a] = 1.0;  // a flat domain: any width cuts it
  }
}

std::array<int, 3> DomainGrid::boxOf(int rank) const {
  return {rank % counts_[0], (rank / counts_[0]) % counts_[1], rank / (counts_[0] * counts_[1])};
}

int DomainGrid::owner(const Vec3& x) const {
  std::array<int, 3> box{};
  for (int a = 0; a < 3; ++a) {
    double u = (x[a] - lower_[a]) / extent_[a];  // in [0, 1) inside the domain
    if (periodic_[a]) u -= std::floor(u);
    const double k = std::floor(u * counts_[a]);
    // Clamped as a double (a point far outside, or not finite, would overflow an int).
    box[a] = std::isfinite(k) ? static_cast<int>(std::clamp(k, 0.0, counts_[a] - 1.0)) : 0;
  }
  return rankOf(box);
}

double DomainGrid::distance(const Vec3& x, int rank) const {
  const std::array<int, 3> box = boxOf(rank);
  double squared = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double width = extent_[a] / counts_[a];
    const double lo = lower_[a] + box[a] * width, hi = lo + width;
    double d = 0.0;
    if (periodic_[a]) {
      // The box's centre and x's nearest image of it: the gap beyond the half width.
      const double centre = 0.5 * (lo + hi);
      double offset = x[a] - centre;
      offset -= extent_[a] * std::round(offset / extent_[a]);
      d = std::max(0.0, std::abs(offset) - 0.5 * width);
    } else {
      const bool openBelow = box[a] == 0, openAbove = box[a] == counts_[a] - 1;
      if (x[a] < lo && !openBelow) d = lo - x[a];
      if (x[a] > hi && !openAbove) d = x[a] - hi;
    }
    squared += d * d;
  }
  return std::sqrt(squared);
}

}  // namespace rdem
