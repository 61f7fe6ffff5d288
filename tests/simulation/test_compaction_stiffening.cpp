// The stiffened phase's set-up (simulation/compaction_case.hpp, restoreStiffened) against
// what the stiffening promises, contact by contact: k_n and k_t times F, each contact's
// tangential force unchanged (its spring F times shorter: k_t' delta_t' = k_t delta_t), the
// grains' poses and velocities unchanged, the membrane's terminal speed times sqrt(F) (its
// other state unchanged), and the time step 1/sqrt(F) of the soft one (the shortest collision
// time goes as 1/sqrt(k_n) for a fixed mass and restitution).
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/compaction_case.hpp"
#include "simulation/setup.hpp"
#include "support/hexapod_compaction.hpp"

namespace rdem {
namespace {

TEST(CompactionStiffening, EachContactKeepsItsTangentialForceAndTheStepShrinksAsOneOverTheRootOfF) {
  const double factor = 10.0, fraction = 0.08;
  const CaseDescription soft = support::hexapodCompaction(3, /*friction=*/0.5);
  Simulation sim;
  setUpSimulation(soft, sim);
  sim.setTimeStep(fraction * sim.shortestCollisionTime());
  sim.initialize();
  for (int k = 0; k < 800; ++k) sim.step();
  const RestartState before = sim.restartState();
  long springs = 0;
  for (const Contact& c : before.grainContacts) springs += c.tangentialSpring.norm() > 0.0;
  ASSERT_GT(springs, 10) << "the case must have loaded tangential springs by then";

  CaseDescription stiffCase = soft;
  stiffenCompaction(stiffCase, factor);
  Simulation stiff;
  restoreStiffened(stiff, before, stiffCase, factor, fraction);
  const RestartState after = stiff.restartState();

  const auto& softLaw = std::get<LinearSpringDashpot>(soft.law);
  const auto& stiffLaw = std::get<LinearSpringDashpot>(stiff.forceLaw());
  EXPECT_EQ(stiffLaw.normalStiffness, factor * softLaw.normalStiffness);
  EXPECT_EQ(stiffLaw.tangentialStiffness, factor * softLaw.tangentialStiffness);
  EXPECT_EQ(stiffLaw.restitution, softLaw.restitution);
  EXPECT_EQ(stiffLaw.friction, softLaw.friction);
  ASSERT_EQ(after.grainContacts.size(), before.grainContacts.size());
  for (size_t k = 0; k < before.grainContacts.size(); ++k) {
    const Vec3 forceBefore = softLaw.tangentialStiffness * before.grainContacts[k].tangentialSpring;
    const Vec3 forceAfter = stiffLaw.tangentialStiffness * after.grainContacts[k].tangentialSpring;
    EXPECT_LE((forceAfter - forceBefore).norm(), 1e-14 * (1.0 + forceBefore.norm())) << "contact " << k;
  }
  EXPECT_EQ(after.grains.position, before.grains.position);
  EXPECT_EQ(after.grains.velocity, before.grains.velocity);
  EXPECT_NEAR(stiff.timeStep(), sim.timeStep() / std::sqrt(factor), 1e-12 * sim.timeStep());
  const PressureSphere& a = sim.pressureSphere();
  const PressureSphere& b = stiff.pressureSphere();
  EXPECT_NEAR(b.terminalSpeed, a.terminalSpeed * std::sqrt(factor), 1e-12 * b.terminalSpeed);
  EXPECT_EQ(b.radius, a.radius);
  EXPECT_EQ(b.radialVelocity, a.radialVelocity);
  EXPECT_EQ(b.mass, a.mass);
}

}  // namespace
}  // namespace rdem
