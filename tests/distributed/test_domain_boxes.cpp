// The boxes that split a domain between ranks (distributed/domain_boxes.hpp), a grid or a
// bisection of the centres:
//  - the counts minimise the interface area: a long domain is cut across its length, a cube
//    of 8 ranks into 2 x 2 x 2, a prime count along the longest axis;
//  - every point has exactly one owner, the box holding it (along a periodic axis, its image
//    in the cell; along an open axis, the outer boxes reach beyond the domain);
//  - the distance to a box is the Euclidean gap, 0 inside, through the periodic faces the
//    shorter way round;
//  - a bisection gives every rank the same number of centres to one, and is a partition
//    (each centre in one box, at distance 0 from it and > 0 from the others' interiors);
//  - an axis that may not be cut (a sheared cell's x) is spanned by every box, grid or
//    bisection, however far the domain or the centres stretch along it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "distributed/domain_boxes.hpp"

namespace rdem {

TEST(DomainBoxes, TheCountsCutTheLeastInterface) {
  EXPECT_EQ(gridCountsFor(1, Vec3(1, 1, 1)), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(gridCountsFor(2, Vec3(1, 4, 1)), (std::array<int, 3>{1, 2, 1}));
  EXPECT_EQ(gridCountsFor(3, Vec3(1, 1, 5)), (std::array<int, 3>{1, 1, 3}));
  EXPECT_EQ(gridCountsFor(8, Vec3(2, 2, 2)), (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(gridCountsFor(4, Vec3(8, 8, 1)), (std::array<int, 3>{2, 2, 1}));
  EXPECT_THROW(gridCountsFor(0, Vec3(1, 1, 1)), std::invalid_argument);
}

TEST(DomainBoxes, AnAxisThatMayNotBeCutIsSpannedByEveryBox) {
  const std::array<bool, 3> notX{false, true, true};
  EXPECT_EQ(gridCountsFor(2, Vec3(8, 4, 1), notX), (std::array<int, 3>{1, 2, 1}));
  EXPECT_EQ(gridCountsFor(6, Vec3(8, 6, 1), notX), (std::array<int, 3>{1, 6, 1}));
  EXPECT_EQ(gridCountsFor(1, Vec3(8, 2, 1), {false, false, false}), (std::array<int, 3>{1, 1, 1}));
  EXPECT_THROW(gridCountsFor(2, Vec3(1, 1, 1), {false, false, false}), std::invalid_argument);
  // Centres spread most along x: a free bisection cuts x, this one y and z only.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> centres(500);
  for (Vec3& c : centres) c = Vec3(10 * u(rng), 2 * u(rng), 1 * u(rng));
  const std::array<bool, 3> periodic{true, true, true};
  const DomainBoxes free = DomainBoxes::bisection(Vec3::Zero(), Vec3(10, 2, 1), periodic, 4, centres);
  const DomainBoxes spanning = DomainBoxes::bisection(Vec3::Zero(), Vec3(10, 2, 1), periodic, 4, centres, notX);
  int freeOwnersChange = 0;
  for (const Vec3& c : centres)
    for (double x : {0.0, 2.5, 5.0, 7.5}) {
      const Vec3 moved(x, c.y(), c.z());
      EXPECT_EQ(spanning.owner(moved), spanning.owner(c));
      for (int r = 0; r < 4; ++r) EXPECT_EQ(spanning.distance(moved, r), spanning.distance(c, r));
      freeOwnersChange += free.owner(moved) != free.owner(c);
    }
  EXPECT_GT(freeOwnersChange, 0) << "the free bisection does not cut x: the case tests nothing";
}

TEST(DomainBoxes, EveryPointHasTheOwnerOfTheBoxHoldingIt) {
  const DomainBoxes grid = DomainBoxes::grid(Vec3(0, 0, 0), Vec3(6, 4, 2), {3, 2, 1}, {true, false, false});
  EXPECT_EQ(grid.rankCount(), 6);
  EXPECT_EQ(grid.owner(Vec3(0.5, 0.5, 1)), 0);
  EXPECT_EQ(grid.owner(Vec3(2.5, 0.5, 1)), 1);
  EXPECT_EQ(grid.owner(Vec3(5.5, 3.5, 1)), 5);
  EXPECT_EQ(grid.owner(Vec3(6.5, 0.5, 1)), 0) << "an image across the periodic x face";
  EXPECT_EQ(grid.owner(Vec3(-0.5, 0.5, 1)), 2);
  EXPECT_EQ(grid.owner(Vec3(0.5, -7.0, 1)), 0) << "an open axis: the outer box reaches beyond";
  EXPECT_EQ(grid.owner(Vec3(0.5, 9.0, 40)), 3);
  EXPECT_EQ(grid.owner(Vec3(0.5, 1e300, 1)), 3) << "far out: the outer box, no overflow";
  EXPECT_GE(grid.owner(Vec3(std::nan(""), 0.5, 1)), 0) << "not finite: some box, no overflow";
  const DomainBoxes flat = DomainBoxes::grid(Vec3(0, 0, 3), Vec3(4, 4, 0), {2, 1, 1}, {false, false, false});
  EXPECT_EQ(flat.owner(Vec3(3, 1, 3)), 1) << "every centre in one plane";
  // Every point is at distance 0 from its owner's box.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 9.0);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 x(u(rng), u(rng), u(rng));
    EXPECT_EQ(grid.distance(x, grid.owner(x)), 0.0) << x.transpose();
  }
}

TEST(DomainBoxes, TheDistanceToABoxIsTheGapTheShorterWayRound) {
  const DomainBoxes grid = DomainBoxes::grid(Vec3(0, 0, 0), Vec3(6, 4, 2), {3, 2, 1}, {true, false, false});
  // Box 1 spans x in [2, 4), y in [0, 2) (open below), z unbounded.
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(1.5, 1, 1), 1), 0.5);
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(4.5, 2.5, 1), 1), std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(3, -10, 1), 1), 0.0) << "open below along y";
  // Box 0 spans x in [0, 2): x = 5.5 is 0.5 from it through the periodic face.
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(5.5, 1, 1), 0), 0.5);
  EXPECT_DOUBLE_EQ(grid.distance(Vec3(5.5, 1, 1), 2), 0.0);
}

TEST(DomainBoxes, ABisectionGivesEveryRankTheSameCountToOne) {
  // Centres crowded towards a corner (a membrane's packing is denser at the centre): a grid
  // would give its boxes very unequal counts; the bisection shares them out.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> centres(1001);
  for (Vec3& c : centres) c = Vec3(std::pow(u(rng), 3) * 10, std::pow(u(rng), 2) * 4, u(rng) * 2);
  for (int ranks : {1, 2, 3, 5, 8}) {
    for (const std::array<bool, 3> periodic : {std::array<bool, 3>{false, false, false}, {true, true, true}}) {
      const DomainBoxes boxes = DomainBoxes::bisection(Vec3(0, 0, 0), Vec3(10, 4, 2), periodic, ranks, centres);
      ASSERT_EQ(boxes.rankCount(), ranks);
      std::vector<int> count(ranks, 0);
      for (const Vec3& c : centres) {
        const int r = boxes.owner(c);
        ASSERT_GE(r, 0);
        ASSERT_LT(r, ranks);
        ++count[r];
        EXPECT_EQ(boxes.distance(c, r), 0.0);
      }
      const auto [fewest, most] = std::minmax_element(count.begin(), count.end());
      EXPECT_LE(*most - *fewest, 1) << ranks << " ranks";
    }
  }
  // A grid of the same centres, for contrast: its fullest box holds over twice the mean.
  const DomainBoxes grid = DomainBoxes::grid(Vec3(0, 0, 0), Vec3(10, 4, 2), {2, 2, 2}, {false, false, false});
  std::vector<int> count(8, 0);
  for (const Vec3& c : centres) ++count[grid.owner(c)];
  EXPECT_GT(*std::max_element(count.begin(), count.end()), 2 * 1001 / 8);
}

TEST(DomainBoxes, EveryPointOfSpaceHasOneBisectionBoxAtDistanceZero) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0), wide(-5.0, 15.0);
  std::vector<Vec3> centres(200);
  for (Vec3& c : centres) c = Vec3(u(rng) * 10, u(rng) * 4, u(rng) * 2);
  const DomainBoxes boxes = DomainBoxes::bisection(Vec3(0, 0, 0), Vec3(10, 4, 2), {true, false, false}, 6, centres);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x(wide(rng), wide(rng), wide(rng));
    const int r = boxes.owner(x);
    EXPECT_EQ(boxes.distance(x, r), 0.0) << x.transpose();
    // Beyond the periodic face, the image's owner.
    EXPECT_EQ(boxes.owner(x + Vec3(10, 0, 0)), r);
  }
}

TEST(DomainBoxes, FollowingACellKeepsTheCutsWhereTheyAreInItsUnitCoordinates) {
  std::vector<Vec3> centres;
  for (int k = 0; k < 64; ++k) centres.push_back(Vec3(k % 4 + 0.5, (k / 4) % 4 + 0.5, k / 16 + 0.5));
  DomainBoxes boxes = DomainBoxes::bisection(Vec3(0, 0, 0), Vec3(4, 4, 4), {true, true, true}, 4, centres);
  std::vector<int> before;
  for (const Vec3& c : centres) before.push_back(boxes.owner(c));
  boxes.follow(Vec3(-1, -1, -1), Vec3(8, 8, 8));  // the cell doubled about its new origin
  for (size_t k = 0; k < centres.size(); ++k) EXPECT_EQ(boxes.owner(Vec3(-1, -1, -1) + 2.0 * centres[k]), before[k]);
}

}  // namespace rdem
