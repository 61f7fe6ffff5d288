// Torque-free rotation of an asymmetric rigid body (I1 < I2 < I3) against the closed-form
// solution of Euler's equations (Landau & Lifshitz, Mechanics, section 37): with energy E
// and |L|, for L^2 > 2 E I2 the body-frame omega_2 = A sn(lambda t, k), of period
// 4 K(k) / lambda, lambda = sqrt((I3 - I2)(L^2 - 2 E I1) / (I1 I2 I3)),
// k^2 = (I2 - I1)(2 E I3 - L^2) / ((I3 - I2)(L^2 - 2 E I1)). A body spun close to its
// intermediate axis therefore flips over periodically (the Dzhanibekov effect).
// The splitting integrator keeps the world angular momentum exactly (each sub-step is an
// exact flow) and the energy within O((omega dt)^2), without drift.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "io/shape_input.hpp"
#include "physics/integrator.hpp"
#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"

using namespace rdem;

namespace {

double completeEllipticK(double k) {  // K(k) = pi / (2 AGM(1, sqrt(1 - k^2)))
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double m = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = m;
  }
  return kPi / (2.0 * a);
}

struct RunResult {
  double halfPeriod;             // mean time between sign changes of omega_2
  int flips;                     // sign changes of omega_2
  double angularMomentumDrift;   // max |L(t) - L(0)| / |L(0)|
  double energyError;            // max |E(t) - E(0)| / E(0)
  double minIntermediateAlongL;  // min over time of (world intermediate axis) . L/|L|
  double minMajorAlongL;         // min over time of (world major axis) . L/|L|
};

const Vec3 kInertiaPerMass(0.1, 0.2, 0.3);

RunResult spin(double dt, double duration, const Vec3& omegaBody) {
  Simulation sim;
  Shape s = support::analyticSphere(0.5);
  s.inertiaPerMass = kInertiaPerMass;  // an asymmetric body: only the inertia matters here
  const int shape = sim.addShape(s);
  const Quat q0(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  sim.addGrain(shape, Vec3::Zero(), q0, Vec3::Zero(), q0 * omegaBody);
  sim.setTimeStep(dt);
  sim.initialize();
  const GrainSet& g = sim.grains();
  const Vec3 L0 = g.angularMomentum[0];
  const double E0 = sim.kineticEnergy();
  const Vec3 direction = L0.normalized();
  RunResult r{0, 0, 0, 0, 1.0, 1.0};
  double previous = omegaBody.y(), firstCrossing = -1, lastCrossing = -1;
  const long steps = static_cast<long>(duration / dt);
  for (long n = 0; n < steps; ++n) {
    sim.step();
    const Vec3 omegaInBody = g.orientation[0].conjugate() * g.angularVelocity[0];
    if ((omegaInBody.y() > 0) != (previous > 0)) {
      // linear interpolation of the crossing time
      const double t = sim.time() - dt * omegaInBody.y() / (omegaInBody.y() - previous);
      if (firstCrossing < 0) firstCrossing = t;
      lastCrossing = t;
      ++r.flips;
    }
    previous = omegaInBody.y();
    r.angularMomentumDrift = std::max(r.angularMomentumDrift, (g.angularMomentum[0] - L0).norm() / L0.norm());
    r.energyError = std::max(r.energyError, std::abs(sim.kineticEnergy() - E0) / E0);
    r.minIntermediateAlongL = std::min(r.minIntermediateAlongL, (g.orientation[0] * Vec3::UnitY()).dot(direction));
    r.minMajorAlongL = std::min(r.minMajorAlongL, (g.orientation[0] * Vec3::UnitZ()).dot(direction));
  }
  r.halfPeriod = r.flips > 1 ? (lastCrossing - firstCrossing) / (r.flips - 1) : 0.0;
  return r;
}

}  // namespace

TEST(FreeRotation, AsymmetricBodyFlipsWithTheEllipticPeriodAndConservesLAndE) {
  const Vec3 omega(0.05, 2.0, 0.3);  // close to the intermediate axis, L^2 > 2 E I2
  const double m = 4.0 / 3.0 * kPi * 0.125;
  const Vec3 I = m * kInertiaPerMass;
  const Vec3 L = I.cwiseProduct(omega);
  const double twoE = L.dot(omega), L2 = L.squaredNorm();
  ASSERT_GT(L2, twoE * I.y());
  const double lambda = std::sqrt((I.z() - I.y()) * (L2 - twoE * I.x()) / (I.x() * I.y() * I.z()));
  const double k = std::sqrt((I.y() - I.x()) * (twoE * I.z() - L2) / ((I.z() - I.y()) * (L2 - twoE * I.x())));
  const double halfPeriod = 2.0 * completeEllipticK(k) / lambda;

  const double omegaMax = omega.norm();
  const double dt = 2e-3 / omegaMax;  // omega dt = 2e-3
  const RunResult r = spin(dt, 12.0 * halfPeriod, omega);
  EXPECT_GE(r.flips, 11);
  // Started along L, the intermediate axis turns over to point against it.
  EXPECT_LT(r.minIntermediateAlongL, -0.9);
  // Splitting error in the rotation rate is O((omega dt)^2) = 4e-6 relative; the crossing
  // times are interpolated to O(dt^2). Tolerance: 1e-4 relative.
  EXPECT_NEAR(r.halfPeriod / halfPeriod, 1.0, 1e-4);
  EXPECT_LT(r.angularMomentumDrift, 1e-12);
  EXPECT_LT(r.energyError, 10.0 * (omegaMax * dt) * (omegaMax * dt));
  // Second order: halving dt divides the energy error by about 4.
  const RunResult fine = spin(0.5 * dt, 12.0 * halfPeriod, omega);
  EXPECT_LT(fine.energyError, 0.35 * r.energyError);
}

TEST(FreeRotation, SpinAboutTheMajorAxisIsStable) {
  const Vec3 omega(0.02, 0.03, 2.0);
  const double dt = 2e-3 / omega.norm();
  const RunResult r = spin(dt, 200.0, omega);
  // The major axis stays within a small cone around L (half-angle < 3 degrees here).
  EXPECT_GT(r.minMajorAlongL, std::cos(3.0 * kPi / 180.0));
  EXPECT_LT(r.angularMomentumDrift, 1e-12);
}

TEST(FreeRotation, SphericalTopTurnsAtConstantOmegaExactly) {
  // Equal moments (a sphere, a hexapod, a cube): omega = L / I stays constant and the
  // orientation after time t is the rotation by |omega| t about omega, whatever dt.
  const Vec3 inertia = Vec3::Constant(0.4);
  const Vec3 momentum(0.3, -0.2, 0.5);
  const Quat start(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const double dt = 0.013;
  const int steps = 5000;
  Quat q = start;
  for (int n = 0; n < steps; ++n) freeRotation(q, momentum, inertia, dt);
  const Vec3 omega = momentum / 0.4;
  const Quat exact = Quat(Eigen::AngleAxisd(omega.norm() * dt * steps, omega.normalized())) * start;
  EXPECT_LT(q.angularDistance(exact), 1e-10);
}

TEST(FreeRotation, HexapodsAndCubesAreRecognisedAsSphericalTops) {
  // Their three moments are equal by symmetry (three orthogonal arms; a cube's octahedral
  // group); the quadrature gives them equal to its accuracy, and they must take the
  // spherical-top path. A pentagonal plate (two equal moments, one different) must not.
  for (double alpha : {1.5, 3.0, 5.0, 9.0}) {
    ShapeSpec spec;
    spec.kind = "hexapod";
    spec.alpha = alpha;
    spec.diameter = 1.0;
    EXPECT_TRUE(isIsotropic(makePreparedShape(spec).inertiaPerMass)) << "hexapod alpha " << alpha;
  }
  ShapeSpec cube;
  cube.kind = "cube";
  cube.edge = 1.0;
  cube.radius = 0.1;
  EXPECT_TRUE(isIsotropic(makePreparedShape(cube).inertiaPerMass));
  ShapeSpec plate;
  plate.kind = "pentagon";
  plate.alpha = 1.5;
  plate.diameter = 1.0;
  EXPECT_FALSE(isIsotropic(makePreparedShape(plate).inertiaPerMass));
}
