// The background drag (physics/viscous_damping) against its closed form: a free grain's
// velocity decays as v0 exp(-gamma t) and it coasts to x0 + v0 / gamma; a free asymmetric
// body's angular momentum keeps its direction and decays as L0 exp(-gamma t). The
// integrator applies it with the half-step velocity, v -> v (1 - gamma dt) per step, which
// differs from exp(-gamma dt) by (gamma dt)^2 / 2 per step: after n steps the relative
// error is at most n (gamma dt)^2 / 2, the tolerance used below.
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"

using namespace rdem;

namespace {

constexpr double kRate = 0.5, kTimeStep = 2e-3;  // gamma dt = 1e-3
constexpr long kSteps = 4000;                    // gamma t = 4

double tolerance() { return kSteps * (kRate * kTimeStep) * (kRate * kTimeStep) / 2.0; }

}  // namespace

TEST(ViscousDamping, FreeGrainSlowsExponentiallyAndCoastsToXPlusVOverGamma) {
  Simulation sim;
  const int shape = sim.addShape(support::analyticSphere(0.5));
  const Vec3 v0(0.3, -0.4, 1.2);
  sim.addGrain(shape, Vec3::Zero(), Quat::Identity(), v0);
  sim.setTimeStep(kTimeStep);
  sim.setViscousDamping(kRate);
  sim.initialize();
  for (long n = 0; n < kSteps; ++n) sim.step();
  const double t = sim.time();
  const Vec3 v = sim.grains().velocity[0];
  const Vec3 exactV = v0 * std::exp(-kRate * t);
  EXPECT_LT((v - exactV).norm() / exactV.norm(), tolerance());
  // Direction unchanged (the drag is parallel to v).
  EXPECT_LT(v.normalized().cross(v0.normalized()).norm(), 1e-12);
  const Vec3 exactX = v0 * (1.0 - std::exp(-kRate * t)) / kRate;
  EXPECT_LT((sim.grains().position[0] - exactX).norm() / exactX.norm(), tolerance());
  // Undamped, the same grain would have gone v0 t: the check above is not vacuous.
  EXPECT_GT((v0 * t - exactX).norm(), 0.5 * exactX.norm());
}

TEST(ViscousDamping, FreeAsymmetricBodyKeepsTheDirectionOfLWhileItDecays) {
  Simulation sim;
  Shape s = support::analyticSphere(0.5);
  s.inertiaPerMass = Vec3(0.1, 0.2, 0.3);  // asymmetric: omega is not parallel to L
  const int shape = sim.addShape(s);
  const Quat q0(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  sim.addGrain(shape, Vec3::Zero(), q0, Vec3::Zero(), q0 * Vec3(0.05, 2.0, 0.3));
  sim.setTimeStep(kTimeStep);
  sim.setViscousDamping(kRate);
  sim.initialize();
  const Vec3 L0 = sim.grains().angularMomentum[0];
  const double E0 = sim.kineticEnergy();
  for (long n = 0; n < kSteps; ++n) sim.step();
  const Vec3 L = sim.grains().angularMomentum[0];
  const Vec3 exactL = L0 * std::exp(-kRate * sim.time());
  EXPECT_LT((L - exactL).norm() / exactL.norm(), tolerance());
  // E = L.omega / 2 with omega proportional to |L| in a given orientation: E decays as
  // exp(-2 gamma t) (within twice the tolerance on |L|, squared).
  EXPECT_NEAR(sim.kineticEnergy() / (E0 * std::exp(-2.0 * kRate * sim.time())), 1.0, 2.0 * tolerance());
}

TEST(ViscousDamping, ZeroRateLeavesAFreeGrainUntouched) {
  Simulation sim;
  const int shape = sim.addShape(support::analyticSphere(0.5));
  const Vec3 v0(0.3, -0.4, 1.2);
  sim.addGrain(shape, Vec3::Zero(), Quat::Identity(), v0);
  sim.setTimeStep(kTimeStep);
  sim.initialize();
  for (long n = 0; n < 100; ++n) sim.step();
  EXPECT_EQ(sim.grains().velocity[0], v0);
}
