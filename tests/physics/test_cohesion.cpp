// Cohesion (physics/cohesion.hpp): a constant pull f_c within a cut-off gap d_c, added to the
// linear law. Closed forms:
//  - a sphere touching the underside of a ceiling, under gravity g, stays when f_c > m g
//    (it settles at the overlap (f_c - m g) / k_n) and falls when f_c < m g: it then leaves
//    the contact at once (the law has no force at a gap) and crosses the range with the
//    constant acceleration g - f_c/m, in t = sqrt(2 d_c / (g - f_c/m)), after which it falls
//    freely. The pull-off force is so bracketed within 1 % on either side of m g.
//  - an elastic impact (e_n = 1) is conservative: the pull does work f_c d_c on the way in
//    and takes it back on the way out, so the rebound speed equals the impact speed. The pull
//    switches on and off between steps, an energy error of at most f_c v dt per crossing.
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"
#include "support/frictional_pour.hpp"
#include "support/resume_check.hpp"

using namespace rdem;

namespace {

constexpr double kG = 9.81, kRadius = 0.5, kNormalStiffness = 1e5, kRange = 0.01;

/// A sphere touching the ceiling z = 0 from below, at rest, pulled by f_c = ratio m g.
void hang(Simulation& sim, double ratio, double restitution) {
  const Shape ball = support::analyticSphere(kRadius);
  const double mass = ball.volume;
  LinearSpringDashpot law;
  law.normalStiffness = kNormalStiffness;
  law.restitution = restitution;
  sim.setForceLaw(law);
  sim.setCohesion(Cohesion{ratio * mass * kG, kRange});
  sim.setGravity(Vec3(0, 0, -kG));
  sim.addWall(Wall{Vec3::Zero(), -Vec3::UnitZ(), Vec3::Zero()});
  sim.addGrain(sim.addShape(ball), Vec3(0, 0, -kRadius), Quat::Identity());
  sim.initialize();
}

}  // namespace

TEST(Cohesion, ASphereHangsUnderACeilingWhenThePullExceedsItsWeight) {
  Simulation sim;
  hang(sim, 1.01, 0.3);
  const double mass = sim.grains().mass[0];
  const double contactTime = sim.shortestCollisionTime();
  while (sim.time() < 200.0 * contactTime) sim.step();
  // Settled at the overlap where k_n delta = f_c - m g (the dashpot has damped the ringing
  // by e_n^(2 t / t_c) ~ 1e-100 of its start).
  const double overlap = (1.01 - 1.0) * mass * kG / kNormalStiffness;
  EXPECT_NEAR(sim.grains().position[0].z(), -kRadius + overlap, 1e-9 * overlap);
  EXPECT_LT(std::abs(sim.grains().velocity[0].z()), 1e-12);
  ASSERT_EQ(sim.boundaryContacts().size(), 1u);
  EXPECT_NEAR(sim.boundaryContacts().contacts()[0].normalForce, -mass * kG, 1e-9 * mass * kG);
}

TEST(Cohesion, ASphereFallsWhenItsWeightExceedsThePullAndCrossesTheRangeInTheClosedFormTime) {
  Simulation sim;
  hang(sim, 0.99, 0.3);
  const double acceleration = kG * (1.0 - 0.99);
  const double expected = std::sqrt(2.0 * kRange / acceleration);
  double crossed = -1.0;
  while (crossed < 0.0) {
    sim.step();
    if (-kRadius - sim.grains().position[0].z() >= kRange) crossed = sim.time();
    ASSERT_LT(sim.time(), 2.0 * expected) << "never left the range";
  }
  // Velocity Verlet is exact under a constant force: the crossing is found within a step.
  EXPECT_NEAR(crossed, expected, 1.01 * sim.timeStep());
  const double speed = -sim.grains().velocity[0].z();
  for (int n = 0; n < 100; ++n) sim.step();  // beyond the range: free fall
  EXPECT_NEAR(-sim.grains().velocity[0].z() - speed, kG * 100 * sim.timeStep(), 1e-9);
  EXPECT_EQ(sim.boundaryContacts().size(), 0u);
}

TEST(Cohesion, AnElasticImpactGivesBackTheWorkOfThePull) {
  const Shape ball = support::analyticSphere(kRadius);
  const double mass = ball.volume, v0 = 0.5;
  for (double pull : {0.0, 0.5, 2.0}) {  // times m v0^2 / d_c: weak, and strong beside the impact energy
    Simulation sim;
    LinearSpringDashpot law;
    law.normalStiffness = kNormalStiffness;
    law.restitution = 1.0;
    sim.setForceLaw(law);
    const double force = pull * mass * v0 * v0 / kRange;
    sim.setCohesion(Cohesion{force, kRange});
    sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
    sim.addGrain(sim.addShape(ball), Vec3(0, 0, kRadius + 2 * kRange), Quat::Identity(), Vec3(0, 0, -v0));
    sim.initialize();
    const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
    double fastest = v0;
    while (sim.grains().position[0].z() < kRadius + 2 * kRange || sim.grains().velocity[0].z() < 0.0) {
      sim.step();
      fastest = std::max(fastest, sim.grains().velocity[0].norm());
      ASSERT_LT(sim.time(), 10.0) << "stuck";
    }
    const double contactTime = kPi / std::sqrt(kNormalStiffness / mass);
    const double dt = sim.timeStep();
    const double budget = 2.0 * force * fastest * dt + std::pow(kPi * dt / contactTime, 2) * e0;
    EXPECT_NEAR(sim.kineticEnergy(), e0, budget) << "pull " << pull;
  }
}

TEST(Cohesion, ACohesivePourRestartsBitForBitOnAnotherThreadCount) {
  // Contacts within the range that do not touch are saved and restored like the others.
  CaseDescription c = support::frictionalPentagonPour(5);
  c.cohesion = Cohesion{0.02, 0.005};
  support::expectResumeIsExact(c, 3000, 2000, 2);
  c.contactHandover = ContactHandover::paper;
  support::expectResumeIsExact(c, 3000, 2000, 2);
}
