// Grains on an incline of angle theta (gravity tilted, wall horizontal) against the
// closed forms of Coulomb friction with a tangential spring (eq. 3):
//  - a flat-bottomed block stays put iff tan(theta) <= mu, and otherwise slides with
//    a = g (sin theta - mu cos theta);
//  - a solid sphere rolls without slipping with a = 5/7 g sin theta iff
//    tan(theta) <= 7/2 mu (the friction it needs, 2/7 m g sin theta, is then below
//    mu m g cos theta), and otherwise slides with a = g (sin theta - mu cos theta) while
//    its spin accelerates at 5/2 mu g cos theta / R.
// Error budget (stated, not tuned): the contact point sits |delta|/2 inside the surface
// (relative lever-arm error ~ m g / (k_n R) = 1e-5 here); the tangential spring rings
// with amplitude ~ f_t / k_t, which shifts the mean acceleration over a run of duration T
// by ~ 4 f_t / (k_t m T^2) (~1e-5 relative); time stepping adds O(w0 dt). Tolerance: 1e-3.
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"

using namespace rdem;

namespace {

constexpr double kG = 9.81, kNormalStiffness = 1e6;

struct InclineRun {
  double acceleration;  // along the slope: least-squares fit of x(t) over the second half
  double displacement;  // along the slope at the end
  double secondHalfDisplacement;
  double angularVelocity;  // about the axis across the slope (y) at the end
};

InclineRun slide(const Shape& shape, double restHeight, double theta, double mu, double duration,
                 FrictionRule rule = FrictionRule::spring) {
  Simulation sim;
  LinearSpringDashpot law;
  law.normalStiffness = kNormalStiffness;
  law.tangentialStiffness = 2.0 / 7.0 * kNormalStiffness;
  law.restitution = 0.3;
  law.friction = mu;
  law.frictionRule = rule;
  sim.setForceLaw(law);
  sim.setGravity(kG * Vec3(std::sin(theta), 0, -std::cos(theta)));
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  const int s = sim.addShape(shape);
  sim.addGrain(s, Vec3(0, 0, restHeight), Quat::Identity());
  sim.initialize();
  // The tangential springs start unstretched, so the grain first slips a little until
  // they load (a velocity offset of order g sin(theta) sqrt(m/k_t)); fitting
  // x = x0 + v0 t + a t^2/2 over the second half of the run keeps that out of `a`, and
  // averages the ringing of the springs.
  const long steps = static_cast<long>(duration / sim.timeStep());
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double halfway = 0.0;
  for (long n = 0; n < steps; ++n) {
    sim.step();
    if (2 * n == steps || 2 * n == steps - 1) halfway = sim.grains().position[0].x();
    if (2 * n >= steps) {
      const double t = sim.time();
      const Eigen::Vector3d basis(1.0, t, 0.5 * t * t);
      normal += basis * basis.transpose();
      rhs += basis * sim.grains().position[0].x();
    }
  }
  const Eigen::Vector3d fit = normal.ldlt().solve(rhs);
  const double x = sim.grains().position[0].x();
  return {fit.z(), x, x - halfway, sim.grains().angularVelocity[0].y()};
}

/// Rest height of a grain whose n lowest vertices carry its weight on the wall.
double restHeight(double vertexHeight, double radius, double mass, double theta, int supports) {
  return vertexHeight + radius - mass * kG * std::cos(theta) / (supports * kNormalStiffness);
}

/// The rounded unit cube a user would put on a slope, with the sharp cube's inertia.
Shape roundedCube() {
  Shape cube = makeBox(Vec3(1.0, 1.0, 1.0), 0.05);
  cube.volume = 1.0;
  cube.inertiaPerMass = Vec3::Constant(1.0 / 6.0);
  return cube;
}

}  // namespace

TEST(Incline, SpringRuleHoldsARoundedCubeBelowTheFrictionAngleForHundredsOfCollisionTimes) {
  // 16 degrees with mu = 0.3 (friction angle 16.7 degrees). The spring rule holds the cube:
  // released with unstretched springs, it overshoots past the threshold and slips a little
  // (a few static stretches), then its four contacts' springs only ring, so the displacement
  // of the second half stays within twice the static stretch m g sin(theta) / (4 k_t),
  // whatever the duration (2 s: some 640 collision times of k_n and the cube's mass).
  const double mu = 0.3, theta = 16.0 * kPi / 180.0, mass = 1.0, duration = 2.0;
  const double staticStretch = mass * kG * std::sin(theta) / (4.0 * 2.0 / 7.0 * kNormalStiffness);
  const InclineRun run = slide(roundedCube(), restHeight(0.5, 0.05, mass, theta, 4), theta, mu, duration);
  EXPECT_LT(std::abs(run.secondHalfDisplacement), 2.0 * staticStretch);
}

TEST(Incline, PaperRuleLetsARoundedCubeCreepBelowTheFrictionAngle) {
  // The same cube with eq. 3's rule: the rear contacts, unloaded by the tipping moment of
  // friction, reach the threshold while their springs ring, and the rule turns their force
  // along the ringing's velocity; the cube creeps downhill at a steady rate (README,
  // "Friction rules", gives the measured rate). Asserted so that the README stays true.
  const double mu = 0.3, theta = 16.0 * kPi / 180.0, mass = 1.0, duration = 2.0;
  const double staticStretch = mass * kG * std::sin(theta) / (4.0 * 2.0 / 7.0 * kNormalStiffness);
  const InclineRun run =
      slide(roundedCube(), restHeight(0.5, 0.05, mass, theta, 4), theta, mu, duration, FrictionRule::paper);
  std::printf("paper rule, 16 degrees, mu 0.3: %.3g of displacement in %.1f s (%.3g in the second half)\n",
              run.displacement, duration, run.secondHalfDisplacement);
  EXPECT_GT(run.secondHalfDisplacement, 10.0 * staticStretch);
}

TEST(Incline, SpringRuleSlidesARoundedCubeAboveTheFrictionAngleAtGSinMinusMuCos) {
  const double mu = 0.3, theta = std::atan(1.2 * mu), mass = 1.0;
  const InclineRun run = slide(roundedCube(), restHeight(0.5, 0.05, mass, theta, 4), theta, mu, 1.0);
  EXPECT_NEAR(run.acceleration / (kG * (std::sin(theta) - mu * std::cos(theta))), 1.0, 1e-3);
}

TEST(Incline, BlockSticksBelowTheFrictionAngleAndSlidesAbove) {
  // A flat rounded plate lying on its large face; its inertia is a stand-in (the sharp
  // box's): a block that neither tips nor spins does not feel it. The plate is thin so
  // that the friction's tipping moment barely unloads the rear contacts (a tall block's
  // rear contacts would slip locally and creep before it holds).
  Shape block = makeBox(Vec3(1.0, 1.0, 0.1), 0.05);
  block.volume = 1.0 * 1.0 * 0.1;
  block.inertiaPerMass = Vec3((1.0 + 0.01) / 12.0, (1.0 + 0.01) / 12.0, 2.0 / 12.0);
  const double mu = 0.5, mass = block.volume;
  for (double ratio : {0.9, 1.1}) {
    const double theta = std::atan(ratio * mu);
    const double duration = 1.0;
    const InclineRun run = slide(block, restHeight(0.05, 0.05, mass, theta, 4), theta, mu, duration);
    if (ratio < 1.0) {
      // Stuck. Released with unstretched springs, the plate overshoots to twice the
      // static stretch (beyond the Coulomb threshold at 0.9 mu), slips a little, then
      // holds: afterwards it only rings about its rest position, with a peak-to-peak
      // amplitude below twice the static stretch of the springs holding m g sin(theta).
      const double staticStretch = mass * kG * std::sin(theta) / (4.0 * 2.0 / 7.0 * kNormalStiffness);
      EXPECT_LT(std::abs(run.secondHalfDisplacement), 2.0 * staticStretch);
      EXPECT_LT(std::abs(run.displacement), 10.0 * staticStretch);
      EXPECT_LT(std::abs(run.acceleration), 1e-4 * kG);
    } else {
      const double expected = kG * (std::sin(theta) - mu * std::cos(theta));
      EXPECT_NEAR(run.acceleration / expected, 1.0, 1e-3);
    }
  }
}

TEST(Incline, SphereRollsWithoutSlippingUpToSevenHalvesMu) {
  const double radius = 0.5;
  Shape ball = support::analyticSphere(radius);
  const double mass = ball.volume;
  const double mu = 0.3;
  const double theta = std::atan(0.9 * 3.5 * mu);  // below the rolling limit
  const InclineRun run = slide(ball, restHeight(0.0, radius, mass, theta, 1), theta, mu, 1.0);
  EXPECT_NEAR(run.acceleration / (5.0 / 7.0 * kG * std::sin(theta)), 1.0, 1e-3);
  // Rolling without slipping: v = omega R (about +y for motion along +x).
  const double v = 5.0 / 7.0 * kG * std::sin(theta) * 1.0;
  EXPECT_NEAR(run.angularVelocity * radius / v, 1.0, 1e-2);
}

TEST(Incline, SphereSlidesBeyondSevenHalvesMu) {
  const double radius = 0.5;
  Shape ball = support::analyticSphere(radius);
  const double mass = ball.volume;
  const double mu = 0.1;
  const double theta = std::atan(1.2 * 3.5 * mu);  // beyond the rolling limit
  const double duration = 1.0;
  const InclineRun run = slide(ball, restHeight(0.0, radius, mass, theta, 1), theta, mu, duration);
  EXPECT_NEAR(run.acceleration / (kG * (std::sin(theta) - mu * std::cos(theta))), 1.0, 1e-3);
  const double spinRate = 2.5 * mu * kG * std::cos(theta) / radius;  // d(omega)/dt
  EXPECT_NEAR(run.angularVelocity / (spinRate * duration), 1.0, 1e-3);
}
