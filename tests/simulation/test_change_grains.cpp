// Simulation::changeGrains: grains removed and added between two steps (the Python module's
// add_grains and remove_grains). Exact expectations:
//  - a sphere sliding on a frictional floor carries a tangential spring; removing grain 0, a
//    free sphere far away, renumbers it and leaves its motion bit for bit that of the same
//    simulation without the far sphere (the contact and its spring follow their grain);
//  - a bad index or shape throws std::invalid_argument and changes nothing;
//  - replaceGrains (a distributed run's hand-over): the far sphere taken away and another put
//    before the sliding one, whose index stays 1 with a new grain at 0, leaves its motion bit
//    for bit that of the simulation without them; a mapping that reorders throws;
//  - adoptContactHistories: the sliding sphere replaced by a copy of itself (a new grain, so
//    its floor contact and spring are gone) and given back its contact's record slides on bit
//    for bit as if nothing happened; without the record it does not.
#include <gtest/gtest.h>

#include <stdexcept>

#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"

namespace rdem {
namespace {

constexpr double kRadius = 0.5;

Simulation slidingSphere(bool withFarSphere) {
  Simulation sim;
  LinearSpringDashpot law;
  law.normalStiffness = 1e5;
  law.restitution = 0.5;
  law.friction = 0.3;
  law.tangentialStiffness = 2.0 / 7.0 * law.normalStiffness;
  sim.setForceLaw(law);
  sim.setGravity(Vec3(0, 0, -9.81));
  sim.setTimeStep(2e-4);
  const int sphere = sim.addShape(support::analyticSphere(kRadius));
  if (withFarSphere) sim.addGrain(sphere, Vec3(100, 0, 50), Quat::Identity());
  sim.addGrain(sphere, Vec3(0, 0, kRadius - 1e-4), Quat::Identity(), Vec3(0.3, 0, 0));
  Wall floor;
  floor.point = Vec3::Zero();
  floor.normal = Vec3(0, 0, 1);
  sim.addWall(floor);
  sim.initialize();
  return sim;
}

TEST(ChangeGrains, RemovingAGrainCarriesTheOthersContactsAndSpringsAcrossTheRenumbering) {
  Simulation with = slidingSphere(true), without = slidingSphere(false);
  for (int n = 0; n < 200; ++n) with.step();
  ASSERT_EQ(with.boundaryContacts().contacts().size(), 1u);
  ASSERT_GT(with.boundaryContacts().contacts()[0].tangentialForce.norm(), 0.0);  // a spring to carry
  with.changeGrains({0}, {});
  ASSERT_EQ(with.grains().size(), 1);
  for (int n = 0; n < 200; ++n) with.step();
  for (int n = 0; n < 400; ++n) without.step();
  EXPECT_EQ(with.grains().position[0], without.grains().position[0]);
  EXPECT_EQ(with.grains().velocity[0], without.grains().velocity[0]);
  EXPECT_EQ(with.grains().angularVelocity[0], without.grains().angularVelocity[0]);
}

TEST(ChangeGrains, AnAddedGrainIsAppendedAndBadRequestsChangeNothing) {
  Simulation sim = slidingSphere(true);
  sim.step();
  Simulation::NewGrain grain;
  grain.position = Vec3(5, 0, 3);
  sim.changeGrains({}, {grain});
  ASSERT_EQ(sim.grains().size(), 3);
  EXPECT_EQ(sim.grains().position[2], Vec3(5, 0, 3));
  EXPECT_THROW(sim.changeGrains({3}, {}), std::invalid_argument);
  EXPECT_THROW(sim.changeGrains({1, 1}, {}), std::invalid_argument);
  grain.shape = 4;
  EXPECT_THROW(sim.changeGrains({0}, {grain}), std::invalid_argument);
  EXPECT_EQ(sim.grains().size(), 3);
  sim.step();
}

TEST(ReplaceGrains, KeptGrainsCarryTheirContactsThroughAGappedRenumbering) {
  Simulation with = slidingSphere(true), without = slidingSphere(false);
  for (int n = 0; n < 200; ++n) with.step();
  GrainSet next;
  next.append(with.grains(), 0);  // a new grain (no old one maps to it), moved farther away
  next.position[0] = Vec3(-100, 0, 50);
  next.append(with.grains(), 1);
  with.replaceGrains(next, {-1, 1});
  for (int n = 0; n < 200; ++n) with.step();
  for (int n = 0; n < 400; ++n) without.step();
  EXPECT_EQ(with.grains().position[1], without.grains().position[0]);
  EXPECT_EQ(with.grains().velocity[1], without.grains().velocity[0]);
  EXPECT_EQ(with.grains().angularVelocity[1], without.grains().angularVelocity[0]);
  EXPECT_THROW(with.replaceGrains(with.grains(), {1, 0}), std::invalid_argument);
  EXPECT_THROW(with.replaceGrains(with.grains(), {0}), std::invalid_argument);
  EXPECT_EQ(with.grains().position[1], without.grains().position[0]);
}

TEST(AdoptContactHistories, AGrainReplacedByItsCopyGetsItsSpringBackFromTheRecord) {
  for (const bool adopt : {true, false}) {
    Simulation copied = slidingSphere(false), original = slidingSphere(false);
    for (int n = 0; n < 200; ++n) {
      copied.step();
      original.step();
    }
    ASSERT_EQ(copied.boundaryContacts().size(), 1u);
    const Contact record = copied.boundaryContacts().contacts()[0];
    ASSERT_GT(record.tangentialSpring.norm(), 0.0);
    copied.replaceGrains(copied.grains(), {-1});  // the same state, as a new grain
    if (adopt) copied.adoptContactHistories({}, {}, {record}, {});
    for (int n = 0; n < 200; ++n) {
      copied.step();
      original.step();
    }
    if (adopt) {
      EXPECT_EQ(copied.grains().position[0], original.grains().position[0]);
      EXPECT_EQ(copied.grains().velocity[0], original.grains().velocity[0]);
    } else {
      EXPECT_NE(copied.grains().velocity[0], original.grains().velocity[0]) << "the spring did not matter";
    }
  }
}

}  // namespace
}  // namespace rdem
