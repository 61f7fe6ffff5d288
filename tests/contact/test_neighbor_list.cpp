// The Verlet list must never miss a touching pair: after any motion that does not trigger
// a rebuild, every pair whose bounding spheres touch is in the list; and a whole run
// through the list finds exactly the contacts of an all-pairs narrow phase.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "contact/narrow_phase.hpp"
#include "contact/neighbor_list.hpp"
#include "io/shape_input.hpp"
#include "simulation/setup.hpp"

using namespace rdem;

TEST(NeighborList, ContainsEveryTouchingPairUntilItAsksForARebuild) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(0.0, 20.0), radius(0.2, 1.0), unit(-1.0, 1.0);
  const int n = 800;
  std::vector<Vec3> x(n);
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) {
    x[i] = Vec3(coord(rng), coord(rng), coord(rng));
    r[i] = radius(rng);
  }
  NeighborList list;
  list.setSkin(0.3);
  list.build(x, r);
  int checks = 0;
  for (int move = 0; move < 200; ++move) {
    for (Vec3& p : x) p += 0.01 * Vec3(unit(rng), unit(rng), unit(rng));
    if (list.needsRebuild(x)) list.build(x, r);
    const std::set<std::pair<int, int>> listed(list.pairs().begin(), list.pairs().end());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if ((x[i] - x[j]).norm() < r[i] + r[j]) {
          ASSERT_TRUE(listed.count({i, j})) << "pair " << i << "," << j << " missed after move " << move;
          ++checks;
        }
  }
  EXPECT_GT(checks, 1000);
  EXPECT_GT(list.rebuildCount(), 1);    // the motion did require rebuilds...
  EXPECT_LT(list.rebuildCount(), 200);  // ...but not at every step
}

TEST(NeighborList, RunFindsTheSameContactsAsAllPairs) {
  CaseDescription c;
  ShapeSpec spec;
  spec.kind = "hexapod";
  spec.alpha = 4.0;
  spec.diameter = 0.3;
  c.shapes.push_back(makePreparedShape(spec));
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.5;
  c.law = law;
  RandomInsertion in;
  in.shape = 0;
  in.count = 35;
  in.region.boxMin = Vec3::Constant(-2.0);
  in.region.boxMax = Vec3::Constant(2.0);
  in.maxSpeed = 2.0;
  in.maxAngularSpeed = 5.0;
  c.insertions.push_back(in);
  for (int k = 0; k < 3; ++k) {
    c.boundaries.push_back(Wall{-2.0 * Vec3::Unit(k), Vec3::Unit(k), Vec3::Zero()});
    c.boundaries.push_back(Wall{2.0 * Vec3::Unit(k), -Vec3::Unit(k), Vec3::Zero()});
  }
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  long contacts = 0;
  std::vector<ContactGeometry> found;
  for (int step = 0; step < 3000; ++step) {
    sim.step();
    if (step % 10 != 0) continue;
    const GrainSet& g = sim.grains();
    const Shape& s = sim.shapes()[0];
    std::vector<std::vector<Vec3>> vertices(g.size());
    for (int i = 0; i < g.size(); ++i)
      for (const Vec3& v : s.vertices) vertices[i].push_back(g.position[i] + g.orientation[i] * v);
    size_t allPairs = 0;
    for (int i = 0; i < g.size(); ++i)
      for (int j = i + 1; j < g.size(); ++j) {
        found.clear();
        allPairs += findContacts({&s, vertices[i].data(), nullptr, g.position[i]},
                                 {&s, vertices[j].data(), nullptr, g.position[j]}, 0.0, found);
      }
    ASSERT_EQ(allPairs, sim.grainContacts().size()) << "at step " << sim.stepCount();
    contacts += static_cast<long>(allPairs);
  }
  EXPECT_GT(contacts, 100);
}

// Grains far apart for their size (two balls of d = 0.01 at x = -2e7 and 2e7: 4e9 cells of
// the natural size along x) build a list without overflowing the grid's cell count, and a
// non-finite position is refused instead of cast to a cell.
TEST(NeighborList, GrainsFarApartOrNotFiniteDoNotOverflowTheGrid) {
  rdem::NeighborList list;
  list.setSkin(0.0025);
  list.build({rdem::Vec3(-2e7, 0, 0), rdem::Vec3(2e7, 0, 0), rdem::Vec3(2e7, 0.006, 0)}, {0.005, 0.005, 0.005});
  ASSERT_EQ(list.pairs().size(), 1u);
  EXPECT_EQ(list.pairs()[0], std::make_pair(1, 2));
  EXPECT_THROW(list.build({rdem::Vec3(0, 0, 0), rdem::Vec3(std::nan(""), 0, 0)}, {0.005, 0.005}), std::domain_error);
}
