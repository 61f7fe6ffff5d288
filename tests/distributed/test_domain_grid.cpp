// The grid of boxes that splits a domain between ranks (distributed/domain_grid.hpp):
//  - the counts minimise the interface area: a long domain is cut across its length, a cube
//    of 8 ranks into 2 x 2 x 2, a prime count along the longest axis;
//  - every point has exactly one owner, the box holding it (along a periodic axis, its image
//    in the cell; along an open axis, the outer boxes reach beyond the domain);
//  - the distance to a box is the Euclidean gap, 0 inside, through the periodic faces the
//    shorter way round.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "distributed/domain_grid.hpp"

namespace rdem {

TEST(DomainGrid, TheCountsCutTheLeastInterface) {
  EXPECT_EQ(gridCountsFor(1, Vec3(1, 1, 1)), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(gridCountsFor(2, Vec3(1, 4, 1)), (std::array<int, 3>{1, 2, 1}));
  EXPECT_EQ(gridCountsFor(3, Vec3(1, 1, 5)), (std::array<int, 3>{1, 1, 3}));
  EXPECT_EQ(gridCountsFor(8, Vec3(2, 2, 2)), (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(gridCountsFor(4, Vec3(8, 8, 1)), (std::array<int, 3>{2, 2, 1}));
  EXPECT_THROW(gridCountsFor(0, Vec3(1, 1, 1)), std::invalid_argument);
}

TEST(DomainGrid, EveryPointHasTheOwnerOfTheBoxHoldingIt) {
  const DomainGrid grid(Vec3(0, 0, 0), Vec3(6, 4, 2), {3, 2, 1}, {true, false, false});
  EXPECT_EQ(grid.rankCount(), 6);
  EXPECT_EQ(grid.owner(Vec3(0.5, 0.5, 1)), 0);
  EXPECT_EQ(grid.owner(Vec3(2.5, 0.5, 1)), 1);
  EXPECT_EQ(grid.owner(Vec3(5.5, 3.5, 1)), grid.rankOf({2, 1, 0}));
  EXPECT_EQ(grid.owner(Vec3(6.5, 0.5, 1)), 0) << "an image across the periodic x face";
  EXPECT_EQ(grid.owner(Vec3(-0.5, 0.5, 1)), 2);
  EXPECT_EQ(grid.owner(Vec3(0.5, -7.0, 1)), 0) << "an open axis: the outer box reaches beyond";
  EXPECT_EQ(grid.owner(Vec3(0.5, 9.0, 40)), grid.rankOf({0, 1, 0}));
  EXPECT_EQ(grid.owner(Vec3(0.5, 1e300, 1)), grid.rankOf({0, 1, 0})) << "far out: the outer box, no overflow";
  EXPECT_GE(grid.owner(Vec3(std::nan(""), 0.5, 1)), 0) << "not finite: some box, no overflow";
  const DomainGrid flat(Vec3(0, 0, 3), Vec3(4, 4, 0), {2, 1, 1}, {false, false, false});
  EXPECT_EQ(flat.owner(Vec3(3, 1, 3)), 1) << "every centre in one plane";
  for (int r = 0; r < grid.rankCount(); ++r) EXPECT_EQ(grid.rankOf(grid.boxOf(r)), r);
  // Every point is at distance 0 from its owner's box.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 9.0);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 x(u(rng), u(rng), u(rng));
    EXPECT_EQ(grid.distance(x, grid.owner(x)), 0.0) << x.transpose();
  }
}

TEST(DomainGrid, TheDistanceToABoxIsTheGapTheShorterWayRound) {
  const DomainGrid grid(Vec3(0, 0, 0), Vec3(6, 4, 2), {3, 2, 1}, {true, false, false});
  // Box 1 spans x in [2, 4), y in [0, 2) (open below), z unbounded.
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(1.5, 1, 1), 1), 0.5);
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(4.5, 2.5, 1), 1), std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(3, -10, 1), 1), 0.0) << "open below along y";
  // Box 0 spans x in [0, 2): x = 5.5 is 0.5 from it through the periodic face.
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(5.5, 1, 1), 0), 0.5);
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(5.5, 1, 1), 2), 0.0);
}

}  // namespace rdem
