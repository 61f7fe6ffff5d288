#include "contact/neighbor_list.hpp"

#include "contact/verlet_criterion.hpp"
#include "support/assert.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rdem {

bool NeighborList::needsRebuild(const std::vector<Vec3>& positions) const {
  if (positions.size() != positionsAtBuild_.size()) return true;
  return twoLargestDisplacements(static_cast<long>(positions.size()),
                                 [&](long g) { return (positions[g] - positionsAtBuild_[g]).squaredNorm(); }) >= skin_;
}

void NeighborList::build(const std::vector<Vec3>& positions, const std::vector<double>& boundingRadii,
                         const PeriodicLattice& lattice) {
  for (size_t g = 0; g < positions.size(); ++g)
    if (!positions[g].allFinite())
      throw std::domain_error("grain " + std::to_string(g) +
                              " has a non-finite position (the neighbour grid cannot hold it)");
  ++rebuilds_;
  positionsAtBuild_ = positions;
  pairs_.clear();
  images_.clear();
  const int n = static_cast<int>(positions.size());
  double maxRadius = 0.0;
  for (int g = 0; g < n; ++g) maxRadius = std::max(maxRadius, boundingRadii[g]);
  const double largestReach = 2.0 * maxRadius + skin_ + range_;
  for (int a = 0; a < 3; ++a)
    if (lattice.periodic[a] && !(lattice.size[a] >= 2.0 * largestReach))
      throw std::domain_error("the periodic cell is " + std::to_string(lattice.size[a]) + " wide along " + "xyz"[a] +
                              ", less than twice the largest reach of a pair (2 x " + std::to_string(largestReach) +
                              ": two bounding radii plus the skin)");
  if (n < 2) {
    indexPairsByGrain(n);
    return;
  }
  // Grid coordinates: along a periodic axis, of the wrapped position in the cell.
  auto binned = [&](const Vec3& p) { return lattice.any() ? lattice.wrap(p) : p; };
  Vec3 lo = binned(positions[0]), hi = lo;
  for (int g = 0; g < n; ++g) {
    lo = lo.cwiseMin(binned(positions[g]));
    hi = hi.cwiseMax(binned(positions[g]));
  }
  for (int a = 0; a < 3; ++a)
    if (lattice.periodic[a]) {
      lo[a] = lattice.origin[a];
      hi[a] = lattice.origin[a] + lattice.size[a];
    }
  // A cell at least as wide as the largest interaction distance: neighbours are in the
  // 27 surrounding cells (fewer when a periodic axis has less than three). Cap the number
  // of cells for dilute systems. The counts are taken in floating point before any
  // conversion: grains far apart (or a blown-up state) would overflow an integer count.
  double cell = largestReach;
  const Vec3 extent = hi - lo;
  auto cellsAlong = [&](int a, double width) {
    return lattice.periodic[a] ? std::max(1.0, std::floor(extent[a] / width)) : std::floor(extent[a] / width) + 1.0;
  };
  while (cellsAlong(0, cell) * cellsAlong(1, cell) * cellsAlong(2, cell) > 8.0 * n + 64) cell *= 1.5;
  const std::array<int, 3> count{static_cast<int>(cellsAlong(0, cell)), static_cast<int>(cellsAlong(1, cell)),
                                 static_cast<int>(cellsAlong(2, cell))};
  // Along a periodic axis the cells tile the period exactly (each at least `cell` wide).
  const Vec3 width(lattice.periodic[0] ? extent.x() / count[0] : cell,
                   lattice.periodic[1] ? extent.y() / count[1] : cell,
                   lattice.periodic[2] ? extent.z() / count[2] : cell);
  auto cellIndex = [&](int cx, int cy, int cz) { return (cz * count[1] + cy) * count[0] + cx; };
  auto coordinates = [&](const Vec3& position) {
    const Vec3 p = binned(position);
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = static_cast<int>(std::clamp(std::floor((p[a] - lo[a]) / width[a]), 0.0, count[a] - 1.0));
    return c;
  };

  // Counting sort of the grains by cell.
  const int cells = count[0] * count[1] * count[2];
  cellOfGrain_.resize(n);
  cellStart_.assign(cells + 1, 0);
  for (int g = 0; g < n; ++g) {
    const auto c = coordinates(positions[g]);
    cellOfGrain_[g] = cellIndex(c[0], c[1], c[2]);
    ++cellStart_[cellOfGrain_[g] + 1];
  }
  for (int c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  grainsByCell_.resize(n);
  {
    std::vector<int>& fill = candidates_;
    fill.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (int g = 0; g < n; ++g) grainsByCell_[fill[cellOfGrain_[g]]++] = g;
  }

  // The cells next to c along one axis: c - 1, c, c + 1, wrapped on a periodic axis (each
  // once when the axis has fewer than three cells), clipped on an open one.
  auto around = [&](int a, int c, std::array<int, 3>& out) {
    int k = 0;
    for (int o = -1; o <= 1; ++o) {
      int x = c + o;
      if (lattice.periodic[a]) {
        x = (x + count[a]) % count[a];
        bool seen = false;
        for (int m = 0; m < k; ++m) seen = seen || out[m] == x;
        if (seen) continue;
      } else if (x < 0 || x >= count[a]) {
        continue;
      }
      out[k++] = x;
    }
    return k;
  };
  // Across a sheared cell's y faces (Lees–Edwards) the row beyond is offset along x by the
  // shear: j's image below (above) the cell is x_j - shear (+ shear), so the cells searched
  // there are those about x_i + shear (- shear). With fewer than three rows, every cell.
  const bool sheared = lattice.sheared() && lattice.periodic[1];
  const bool everyCellOfARow = sheared && count[1] < 3;
  auto cellsAbout = [&](double x, std::array<int, 4>& out) {
    int k = 0;
    for (double at : {x - width.x(), x, x + width.x()}) {
      int cx = static_cast<int>(std::floor((at - lo.x()) / width.x())) % count[0];
      if (cx < 0) cx += count[0];
      bool seen = false;
      for (int m = 0; m < k; ++m) seen = seen || out[m] == cx;
      if (!seen) out[k++] = cx;
    }
    return k;
  };
  for (int i = 0; i < n; ++i) {
    const Vec3& p = positions[i];
    const auto c = coordinates(p);
    std::array<int, 3> xs, ys, zs;
    const int nxs = around(0, c[0], xs), nys = around(1, c[1], ys), nzs = around(2, c[2], zs);
    partners_.clear();
    const auto search = [&](int cellId) {
      for (int k = cellStart_[cellId]; k < cellStart_[cellId + 1]; ++k) {
        const int j = grainsByCell_[k];
        if (j <= i) continue;
        const double reach = boundingRadii[i] + boundingRadii[j] + skin_ + range_;
        Vec3 d = p - positions[j];
        LatticeImage image{0, 0, 0};
        if (lattice.any()) {
          image = lattice.nearestImage(d);
          d -= lattice.shift(image);
        }
        if (d.squaredNorm() < reach * reach) partners_.emplace_back(j, image);
      }
    };
    for (int z = 0; z < nzs; ++z)
      for (int y = 0; y < nys; ++y) {
        if (everyCellOfARow) {
          for (int x = 0; x < count[0]; ++x) search(cellIndex(x, ys[y], zs[z]));
          continue;
        }
        // Is row ys[y] beyond the bottom (+1) or the top (-1) face from this grain's row?
        const int crossed = !sheared || ys[y] == c[1]              ? 0
                            : (c[1] == 0 && ys[y] == count[1] - 1) ? 1
                            : (c[1] == count[1] - 1 && ys[y] == 0) ? -1
                                                                   : 0;
        if (crossed == 0) {
          for (int x = 0; x < nxs; ++x) search(cellIndex(xs[x], ys[y], zs[z]));
          continue;
        }
        std::array<int, 4> shifted;
        const int nShifted = cellsAbout(binned(p).x() + crossed * lattice.shear, shifted);
        for (int x = 0; x < nShifted; ++x) search(cellIndex(shifted[x], ys[y], zs[z]));
      }
    std::sort(partners_.begin(), partners_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [j, image] : partners_) {
      pairs_.emplace_back(i, j);
      images_.push_back(image);
    }
  }
  RDEM_ASSERT(std::is_sorted(pairs_.begin(), pairs_.end()), "neighbour pairs out of (i, j) order");
  RDEM_ASSERT(std::adjacent_find(pairs_.begin(), pairs_.end()) == pairs_.end(), "a neighbour pair listed twice");
  indexPairsByGrain(n);
}

void NeighborList::indexPairsByGrain(int grains) {
  pairsOfGrainBegin_.assign(grains + 1, 0);
  for (const auto& [i, j] : pairs_) {
    ++pairsOfGrainBegin_[i + 1];
    ++pairsOfGrainBegin_[j + 1];
  }
  for (int g = 0; g < grains; ++g) pairsOfGrainBegin_[g + 1] += pairsOfGrainBegin_[g];
  pairsOfGrain_.resize(2 * pairs_.size());
  std::vector<int>& fill = candidates_;
  fill.assign(pairsOfGrainBegin_.begin(), pairsOfGrainBegin_.end() - 1);
  for (size_t p = 0; p < pairs_.size(); ++p) {
    pairsOfGrain_[fill[pairs_[p].first]++] = static_cast<int>(2 * p);
    pairsOfGrain_[fill[pairs_[p].second]++] = static_cast<int>(2 * p + 1);
  }
}

}  // namespace rdem
