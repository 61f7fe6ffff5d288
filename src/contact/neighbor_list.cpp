#include "contact/neighbor_list.hpp"

#include "contact/verlet_criterion.hpp"
#include "support/assert.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rdem {

bool NeighborList::needsRebuild(const std::vector<Vec3>& positions) const {
  if (positions.size() != positionsAtBuild_.size()) return true;
  return twoLargestDisplacements(static_cast<long>(positions.size()),
                                 [&](long g) { return (positions[g] - positionsAtBuild_[g]).squaredNorm(); }) >= skin_;
}

void NeighborList::build(const std::vector<Vec3>& positions, const std::vector<double>& boundingRadii) {
  for (size_t g = 0; g < positions.size(); ++g)
    if (!positions[g].allFinite())
      throw std::domain_error("grain " + std::to_string(g) +
                              " has a non-finite position (the neighbour grid cannot hold it)");
  ++rebuilds_;
  positionsAtBuild_ = positions;
  pairs_.clear();
  const int n = static_cast<int>(positions.size());
  if (n < 2) {
    indexPairsByGrain(n);
    return;
  }
  Vec3 lo = positions[0], hi = positions[0];
  double maxRadius = 0.0;
  for (int g = 0; g < n; ++g) {
    lo = lo.cwiseMin(positions[g]);
    hi = hi.cwiseMax(positions[g]);
    maxRadius = std::max(maxRadius, boundingRadii[g]);
  }
  // A cell at least as wide as the largest interaction distance: neighbours are in the
  // 27 surrounding cells. Cap the number of cells for dilute systems.
  // The counts are taken in floating point before any conversion: grains far apart (or a
  // blown-up state) would overflow an integer count of tiny cells.
  double cell = 2.0 * maxRadius + skin_ + range_;
  const Vec3 extent = hi - lo;
  auto cellsAlong = [&](double length) { return std::floor(length / cell) + 1.0; };
  while (cellsAlong(extent.x()) * cellsAlong(extent.y()) * cellsAlong(extent.z()) > 8.0 * n + 64) cell *= 1.5;
  const int nx = static_cast<int>(cellsAlong(extent.x())), ny = static_cast<int>(cellsAlong(extent.y())),
            nz = static_cast<int>(cellsAlong(extent.z()));
  auto cellIndex = [&](int cx, int cy, int cz) { return (cz * ny + cy) * nx + cx; };
  auto coordinate = [&](double x, double origin, int count) {
    return static_cast<int>(std::min(count - 1.0, std::floor((x - origin) / cell)));
  };

  // Counting sort of the grains by cell.
  const int cells = nx * ny * nz;
  cellOfGrain_.resize(n);
  cellStart_.assign(cells + 1, 0);
  for (int g = 0; g < n; ++g) {
    const Vec3& p = positions[g];
    cellOfGrain_[g] =
        cellIndex(coordinate(p.x(), lo.x(), nx), coordinate(p.y(), lo.y(), ny), coordinate(p.z(), lo.z(), nz));
    ++cellStart_[cellOfGrain_[g] + 1];
  }
  for (int c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  grainsByCell_.resize(n);
  {
    std::vector<int>& fill = candidates_;
    fill.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (int g = 0; g < n; ++g) grainsByCell_[fill[cellOfGrain_[g]]++] = g;
  }

  for (int i = 0; i < n; ++i) {
    const Vec3& p = positions[i];
    const int cx = coordinate(p.x(), lo.x(), nx), cy = coordinate(p.y(), lo.y(), ny),
              cz = coordinate(p.z(), lo.z(), nz);
    candidates_.clear();
    for (int z = std::max(0, cz - 1); z <= std::min(nz - 1, cz + 1); ++z)
      for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
        for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x) {
          const int c = cellIndex(x, y, z);
          for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
            const int j = grainsByCell_[k];
            if (j <= i) continue;
            const double reach = boundingRadii[i] + boundingRadii[j] + skin_ + range_;
            if ((positions[j] - p).squaredNorm() < reach * reach) candidates_.push_back(j);
          }
        }
    std::sort(candidates_.begin(), candidates_.end());
    for (int j : candidates_) pairs_.emplace_back(i, j);
  }
  RDEM_ASSERT(std::is_sorted(pairs_.begin(), pairs_.end()), "neighbour pairs out of (i, j) order");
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
