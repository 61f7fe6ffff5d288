// The Morton order: bit interleaving by hand on the corners of a cube, a permutation for
// any input, and better locality than a random order (checked by the mean distance between
// consecutive points, against brute force).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/morton_order.hpp"

using namespace rdem;

TEST(MortonOrder, InterleavesTheBitsOfTheCellCoordinates) {
  // Cell (x, y, z) = (1, 2, 3) = (001, 010, 011): bits z2 y2 x2 z1 y1 x1 z0 y0 x0 = 000 110 101.
  EXPECT_EQ(mortonCode(Vec3(1.5, 2.5, 3.5), Vec3::Zero(), 1.0), 0b110101u);
  // The eight corners of a cube come in Z order: x fastest, then y, then z.
  std::vector<Vec3> corners;
  for (int k = 7; k >= 0; --k) corners.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  const std::vector<int> order = mortonOrder(corners);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(order[k], 7 - k);
}

TEST(MortonOrder, IsAPermutationThatKeepsNeighboursClose) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-10.0, 10.0);
  std::vector<Vec3> points(5000);
  for (Vec3& p : points) p = Vec3(unit(rng), unit(rng), unit(rng));
  points.push_back(points[17]);  // a tie keeps the input order
  const std::vector<int> order = mortonOrder(points);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < static_cast<int>(sorted.size()); ++k) ASSERT_EQ(sorted[k], k);
  const auto tie = std::find(order.begin(), order.end(), 17);
  ASSERT_NE(tie + 1, order.end());
  EXPECT_EQ(*(tie + 1), 5000);
  auto meanStep = [&](const std::vector<int>& o) {
    double sum = 0.0;
    for (size_t k = 1; k < o.size(); ++k) sum += (points[o[k]] - points[o[k - 1]]).norm();
    return sum / (o.size() - 1);
  };
  std::vector<int> identity(points.size());
  for (size_t k = 0; k < identity.size(); ++k) identity[k] = static_cast<int>(k);
  // Random order: consecutive points are a typical distance apart (about 13 in this cube);
  // along the curve most steps stay within a cell or two of the curve's 1024^3 grid, and
  // the mean step is bounded by the cube's size over the cube root of N (about 1.2) times
  // a small factor for the curve's jumps.
  EXPECT_GT(meanStep(identity), 10.0);
  EXPECT_LT(meanStep(order), 3.0);
}
