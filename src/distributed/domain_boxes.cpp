#include "distributed/domain_boxes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rdem {

std::array<int, 3> gridCountsFor(int ranks, const Vec3& extent, const std::array<bool, 3>& cuttable) {
  if (ranks < 1) throw std::invalid_argument("a domain grid needs at least one rank");
  if (!cuttable[0] && !cuttable[1] && !cuttable[2] && ranks > 1)
    throw std::invalid_argument("a domain grid of several boxes needs an axis to cut");
  std::array<int, 3> best{0, 0, 0};
  double bestArea = 1e300;
  for (int nx = 1; nx <= ranks; ++nx) {
    if (ranks % nx || (nx > 1 && !cuttable[0])) continue;
    for (int ny = 1; ny <= ranks / nx; ++ny) {
      if ((ranks / nx) % ny || (ny > 1 && !cuttable[1])) continue;
      const int nz = ranks / nx / ny;
      if (nz > 1 && !cuttable[2]) continue;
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

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

DomainBoxes::DomainBoxes() : DomainBoxes(Vec3::Zero(), Vec3::Ones(), {false, false, false}) {
  leaf(0, {Vec3::Constant(-kInfinity), Vec3::Constant(kInfinity)});
}

DomainBoxes::DomainBoxes(const Vec3& lower, const Vec3& extent, const std::array<bool, 3>& periodic)
    : lower_(lower), extent_(extent), periodic_(periodic) {
  for (int a = 0; a < 3; ++a)
    if (!(extent[a] > 0.0)) extent_[a] = 1.0;  // a flat domain: any width cuts it
}

int DomainBoxes::leaf(int rank, const Box& box) {
  Node node;
  node.rank = rank;
  nodes_.push_back(node);
  if (static_cast<int>(boxes_.size()) <= rank) boxes_.resize(rank + 1);
  boxes_[rank] = box;
  return static_cast<int>(nodes_.size()) - 1;
}

DomainBoxes DomainBoxes::grid(const Vec3& lower, const Vec3& extent, const std::array<int, 3>& counts,
                              const std::array<bool, 3>& periodic) {
  for (int a = 0; a < 3; ++a)
    if (counts[a] < 1) throw std::invalid_argument("a domain grid has at least one box per axis");
  DomainBoxes boxes(lower, extent, periodic);
  boxes.splitGrid({0, 0, 0}, counts, counts);
  return boxes;
}

// The boxes [from, to) of the grid: halved along the axis with the most of them.
int DomainBoxes::splitGrid(const std::array<int, 3>& from, const std::array<int, 3>& to,
                           const std::array<int, 3>& counts) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (to[a] - from[a] > to[axis] - from[axis]) axis = a;
  if (to[axis] - from[axis] == 1) {  // one box: its faces at k / counts, open outer faces at infinity
    Box box;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = from[a] == 0 && !periodic_[a] ? -kInfinity : double(from[a]) / counts[a];
      box.hi[a] = to[a] == counts[a] && !periodic_[a] ? kInfinity : double(to[a]) / counts[a];
    }
    return leaf(from[0] + counts[0] * (from[1] + counts[1] * from[2]), box);
  }
  const int middle = (from[axis] + to[axis]) / 2;
  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back({axis, double(middle) / counts[axis], -1, -1, -1});
  std::array<int, 3> belowTo = to, aboveFrom = from;
  belowTo[axis] = middle;
  aboveFrom[axis] = middle;
  const int below = splitGrid(from, belowTo, counts);
  const int above = splitGrid(aboveFrom, to, counts);
  nodes_[node].below = below;
  nodes_[node].above = above;
  return node;
}

DomainBoxes DomainBoxes::bisection(const Vec3& lower, const Vec3& extent, const std::array<bool, 3>& periodic,
                                   int ranks, const std::vector<Vec3>& centres, const std::array<bool, 3>& cuttable) {
  if (ranks < 1) throw std::invalid_argument("a domain bisection needs at least one rank");
  if (!cuttable[0] && !cuttable[1] && !cuttable[2] && ranks > 1)
    throw std::invalid_argument("a domain bisection of several boxes needs an axis to cut");
  DomainBoxes boxes(lower, extent, periodic);
  std::vector<Vec3> u(centres.size());
  for (size_t k = 0; k < centres.size(); ++k) u[k] = boxes.unit(centres[k]);
  Box all;
  for (int a = 0; a < 3; ++a) {
    all.lo[a] = periodic[a] ? 0.0 : -kInfinity;
    all.hi[a] = periodic[a] ? 1.0 : kInfinity;
  }
  boxes.splitCentres(u, 0, u.size(), 0, ranks, all, cuttable);
  return boxes;
}

// Ranks [rank0, rank0 + ranks) share the centres u[first, last) inside `region`.
int DomainBoxes::splitCentres(std::vector<Vec3>& u, size_t first, size_t last, int rank0, int ranks, Box region,
                              const std::array<bool, 3>& cuttable) {
  if (ranks == 1) return leaf(rank0, region);
  // The cuttable axis along which the centres spread the most (in lengths, not unit coordinates).
  int axis = 0;
  double widest = -1.0;
  for (int a = 0; a < 3; ++a) {
    if (!cuttable[a]) continue;
    double lo = kInfinity, hi = -kInfinity;
    for (size_t k = first; k < last; ++k) {
      lo = std::min(lo, u[k][a]);
      hi = std::max(hi, u[k][a]);
    }
    const double spread = last > first ? (hi - lo) * extent_[a] : 0.0;
    if (spread > widest) {
      widest = spread;
      axis = a;
    }
  }
  const int ranksBelow = ranks / 2;
  const size_t n = last - first;
  const size_t k = first + n * ranksBelow / ranks;  // the first centre above the cut
  double cut;
  if (k > first && k < last) {
    const auto byAxis = [axis](const Vec3& p, const Vec3& q) { return p[axis] < q[axis]; };
    std::nth_element(u.begin() + first, u.begin() + k, u.begin() + last, byAxis);
    const double highestBelow = (*std::max_element(u.begin() + first, u.begin() + k, byAxis))[axis];
    cut = 0.5 * (highestBelow + u[k][axis]);
  } else {  // too few centres to share: halve the region (or cut at the unit cell's middle)
    const double lo = std::isfinite(region.lo[axis]) ? region.lo[axis] : std::min(0.0, region.hi[axis] - 1.0);
    const double hi = std::isfinite(region.hi[axis]) ? region.hi[axis] : std::max(1.0, lo + 1.0);
    cut = 0.5 * (lo + hi);
  }
  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back({axis, cut, -1, -1, -1});
  // Centres exactly at the cut go above, as owner() sends them.
  const auto split =
      std::partition(u.begin() + first, u.begin() + last, [axis, cut](const Vec3& p) { return p[axis] < cut; });
  const size_t middle = static_cast<size_t>(split - u.begin());
  Box belowBox = region, aboveBox = region;
  belowBox.hi[axis] = cut;
  aboveBox.lo[axis] = cut;
  const int below = splitCentres(u, first, middle, rank0, ranksBelow, belowBox, cuttable);
  const int above = splitCentres(u, middle, last, rank0 + ranksBelow, ranks - ranksBelow, aboveBox, cuttable);
  nodes_[node].below = below;
  nodes_[node].above = above;
  return node;
}

Vec3 DomainBoxes::unit(const Vec3& x) const {
  Vec3 u;
  for (int a = 0; a < 3; ++a) {
    u[a] = (x[a] - lower_[a]) / extent_[a];
    if (periodic_[a]) u[a] -= std::floor(u[a]);
  }
  return u;
}

int DomainBoxes::owner(const Vec3& x) const {
  const Vec3 u = unit(x);
  int node = 0;
  while (nodes_[node].axis >= 0)
    node = u[nodes_[node].axis] < nodes_[node].cut ? nodes_[node].below : nodes_[node].above;
  return nodes_[node].rank;
}

double DomainBoxes::distance(const Vec3& x, int rank) const {
  const Box& box = boxes_[rank];
  double squared = 0.0;
  for (int a = 0; a < 3; ++a) {
    double d = 0.0;
    if (periodic_[a]) {
      // The box's centre and x's nearest image of it: the gap beyond the half width.
      const double lo = lower_[a] + box.lo[a] * extent_[a], hi = lower_[a] + box.hi[a] * extent_[a];
      double offset = x[a] - 0.5 * (lo + hi);
      offset -= extent_[a] * std::round(offset / extent_[a]);
      d = std::max(0.0, std::abs(offset) - 0.5 * (hi - lo));
    } else {
      if (std::isfinite(box.lo[a])) d = std::max(d, lower_[a] + box.lo[a] * extent_[a] - x[a]);
      if (std::isfinite(box.hi[a])) d = std::max(d, x[a] - (lower_[a] + box.hi[a] * extent_[a]));
    }
    squared += d * d;
  }
  return std::sqrt(squared);
}

void DomainBoxes::follow(const Vec3& lower, const Vec3& extent) {
  for (int a = 0; a < 3; ++a)
    if (periodic_[a] && extent[a] > 0.0) {
      lower_[a] = lower[a];
      extent_[a] = extent[a];
    }
}

}  // namespace rdem
