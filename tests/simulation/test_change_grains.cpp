// Simulation::changeGrains: grains removed and added between two steps (the Python module's
// add_grains and remove_grains). Exact expectations:
//  - a sphere sliding on a frictional floor carries a tangential spring; removing grain 0, a
//    free sphere far away, renumbers it and leaves its motion bit for bit that of the same
//    simulation without the far sphere (the contact and its spring follow their grain);
//  - a bad index or shape throws std::invalid_argument and changes nothing.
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

}  // namespace
}  // namespace rdem
