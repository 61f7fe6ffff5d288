// Binary collisions against the closed form of the clamped linear spring-dashpot (eqs. 1-2).
//
// With x the overlap depth (x = -delta_n >= 0), m the effective mass, w0 = sqrt(k_n/m),
// xi from eq. 2 and wd = w0 sqrt(1 - xi^2), the unclamped solution from x(0) = 0,
// x'(0) = v0 is x = (v0/wd) exp(-xi w0 t) sin(wd t), which returns to x = 0 at t = pi/wd
// with restitution e_n (eq. 2 inverted). The clamp f_n >= 0 (eq. 1) cuts the force when
// k x + c x' = 0, i.e. when x'' = 0. With beta = xi/sqrt(1 - xi^2) and theta = wd t, this
// happens at theta* = pi - 2 arctan(beta); there x'(theta*) = -v0 exp(-beta theta*) exactly
// (cos(theta*) - beta sin(theta*) = -1). After it the force stays zero (it keeps
// decreasing as x decreases at constant speed), so
//     effective restitution  e_eff = exp(-beta (pi - 2 arctan beta))  >=  e_n,
//     force duration         t_f   = (pi - 2 arctan beta) / wd.
// The integrator evaluates the dashpot with the half-step velocity, a lag of dt/2 in the
// damping force: an O(w0 dt) relative error in e_eff, so the tolerance is w0 dt (stated
// bound of the first-order term) and the error must shrink (first order) when dt halves.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"

using namespace rdem;

namespace {

struct CollisionResult {
  double restitution;
  double forceDuration;
};

struct ClampedTheory {
  double restitution, forceDuration, omega0;
};

ClampedTheory theory(double en, double kn, double effectiveMass) {
  LinearSpringDashpot law;
  law.restitution = en;
  const double xi = law.dampingRatio();
  const double beta = xi / std::sqrt(1.0 - xi * xi);
  const double w0 = std::sqrt(kn / effectiveMass);
  const double wd = w0 * std::sqrt(1.0 - xi * xi);
  const double theta = kPi - 2.0 * std::atan(beta);
  return {std::exp(-beta * theta), theta / wd, w0};
}

constexpr double kRadius = 0.5, kStiffness = 1e4, kSpeed = 1.0;

/// Gives `sim` the linear law (k_n = kStiffness, restitution en, frictionless) and a sphere
/// of radius kRadius; returns the sphere's shape index.
int addFrictionlessSpheres(Simulation& sim, double en) {
  LinearSpringDashpot law;
  law.normalStiffness = kStiffness;
  law.restitution = en;
  sim.setForceLaw(law);
  return sim.addShape(support::analyticSphere(kRadius));
}

/// Head-on collision of two equal spheres (relative speed kSpeed), or of one sphere with a
/// fixed wall; returns the effective restitution and how long the force acted.
CollisionResult collide(bool againstWall, double en, double stepsPerCollision) {
  Simulation sim;
  const int sphere = addFrictionlessSpheres(sim, en);
  const double m = 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const double effectiveMass = againstWall ? m : 0.5 * m;
  // Start exactly at first touch, so that contact begins on a step boundary whatever dt:
  // the dashpot force jumps at contact onset, and a random onset phase within a step
  // would add an O(w0 dt) error of erratic sign that hides the convergence order.
  const double gap = 0.0;
  if (againstWall) {
    sim.addWall(Wall{Vec3::Zero(), Vec3::UnitX(), Vec3::Zero()});
    sim.addGrain(sphere, Vec3(kRadius + gap, 0, 0), Quat::Identity(), Vec3(-kSpeed, 0, 0));
  } else {
    sim.addGrain(sphere, Vec3(-kRadius - gap, 0, 0), Quat::Identity(), Vec3(0.5 * kSpeed, 0, 0));
    sim.addGrain(sphere, Vec3(kRadius + gap, 0, 0), Quat::Identity(), Vec3(-0.5 * kSpeed, 0, 0));
  }
  const ClampedTheory t = theory(en, kStiffness, effectiveMass);
  sim.setTimeStep(kPi / t.omega0 / stepsPerCollision);
  sim.initialize();
  long forceSteps = 0;
  const long maxSteps = static_cast<long>(20 * stepsPerCollision);
  for (long s = 0; s < maxSteps; ++s) {
    sim.step();
    const auto& contacts = againstWall ? sim.boundaryContacts().contacts() : sim.grainContacts().contacts();
    for (const Contact& c : contacts)
      if (c.normalForce > 0.0) {
        ++forceSteps;
        break;
      }
  }
  const auto& v = sim.grains().velocity;
  const double relative = againstWall ? v[0].x() : v[1].x() - v[0].x();
  return {relative / kSpeed, forceSteps * sim.timeStep()};
}

class BinaryCollision : public ::testing::TestWithParam<std::tuple<bool, double>> {};

}  // namespace

TEST_P(BinaryCollision, RestitutionAndDurationMatchTheClampedClosedForm) {
  const auto [againstWall, en] = GetParam();
  const double m = 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const ClampedTheory t = theory(en, kStiffness, againstWall ? m : 0.5 * m);
  const double steps = 400.0;  // per pi/w0
  const double w0dt = kPi / steps;
  const CollisionResult coarse = collide(againstWall, en, steps);
  const CollisionResult fine = collide(againstWall, en, 2 * steps);
  const double errorCoarse = std::abs(coarse.restitution - t.restitution);
  const double errorFine = std::abs(fine.restitution - t.restitution);
  EXPECT_LT(errorCoarse, w0dt * t.restitution) << "e_n = " << en;
  if (errorCoarse > 1e-9) {
    EXPECT_LT(errorFine, 0.6 * errorCoarse) << "not converging, e_n = " << en;
  }
  // Duration: counted in whole steps (quantisation dt) plus the O(dt) lag.
  const double dt = kPi / t.omega0 / steps;
  EXPECT_NEAR(coarse.forceDuration, t.forceDuration, 2.0 * dt) << "e_n = " << en;
  // The clamp makes the effective restitution larger than e_n (except at e_n = 1).
  if (en < 1.0) {
    EXPECT_GT(t.restitution, en);
  }
}

INSTANTIATE_TEST_SUITE_P(SphereSphereAndSphereWall, BinaryCollision,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(0.1, 0.3, 0.5, 0.7, 0.9, 1.0)));

// An oblique frictionless collision of two spheres (impact parameter 0.63 d, e_n = 0.5).
// The force acts along the line of the two centres, through both: in exact arithmetic it
// exerts no torque on either sphere, and it conserves the orbital angular momentum
// sum m x × v about any point. Velocity Verlet keeps both: the kicks add m x × F dt/2 = 0
// summed over the pair (F_ij = -F_ji, both along x_i - x_j), the drifts m v dt × v = 0.
// So the angular velocities must stay exactly zero (the force loop takes a point contact's
// torque from its tangential force only), and the orbital angular momentum must be kept
// to rounding: each step rounds each grain's m x × v by a few eps |m x||v|, at most
// steps × eps × sum m |x||v| in all (|x| and |v| do not grow here).
TEST(ObliqueCollision, FrictionlessSpheresExertNoTorqueAndKeepTheOrbitalAngularMomentum) {
  Simulation sim;
  const int sphere = addFrictionlessSpheres(sim, 0.5);
  const double b = 0.6 * 2.0 * kRadius;
  sim.addGrain(sphere, Vec3(-1.2, 0.5 * b, 0.1), Quat::Identity(), Vec3(0.5 * kSpeed, 0, 0));
  sim.addGrain(sphere, Vec3(1.2, -0.5 * b, -0.1), Quat::Identity(), Vec3(-0.5 * kSpeed, 0, 0));
  const double m = 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const double w0 = std::sqrt(kStiffness / (0.5 * m));
  sim.setTimeStep(kPi / w0 / 100.0);
  sim.initialize();
  const auto orbital = [&] {
    Vec3 l = Vec3::Zero();
    for (int g = 0; g < 2; ++g) l += m * sim.grains().position[g].cross(sim.grains().velocity[g]);
    return l;
  };
  const Vec3 before = orbital();
  double scale = 0.0;
  for (int g = 0; g < 2; ++g) scale += m * sim.grains().position[g].norm() * sim.grains().velocity[g].norm();
  long touching = 0, steps = 0;
  while (sim.time() < 4.0) {
    sim.step();
    ++steps;
    if (!sim.grainContacts().contacts().empty()) ++touching;
    for (int g = 0; g < 2; ++g) ASSERT_EQ(sim.grains().angularVelocity[g], Vec3::Zero()) << "grain " << g;
  }
  EXPECT_GT(touching, 50);  // the collision happened, over more than half its 100 steps
  const Vec3& v0 = sim.grains().velocity[0];
  EXPECT_GT(std::abs(v0.y()), 0.1);  // and deflected the spheres
  EXPECT_LT((orbital() - before).norm(), steps * std::numeric_limits<double>::epsilon() * scale);
}

// A sphere striking a tilted frictionless wall obliquely: the wall's force is along its
// normal, through the sphere's centre, so the angular velocity stays exactly zero (the
// gather takes a point grain's boundary torque from the tangential force only) and the
// velocity along the wall is kept to rounding, while the normal one comes back with the
// clamped restitution of the closed form above (e_n = 0.5, 100 steps per pi/w0).
TEST(ObliqueCollision, AFrictionlessSphereLeavesATiltedWallWithoutSpinAndWithItsTangentialVelocity) {
  Simulation sim;
  const int sphere = addFrictionlessSpheres(sim, 0.5);
  const Vec3 normal = Vec3(0.3, 0.2, 1.0).normalized();
  sim.addWall(Wall{Vec3::Zero(), normal, Vec3::Zero()});
  const Vec3 along = normal.cross(Vec3::UnitX()).normalized();
  const Vec3 v0 = -0.8 * kSpeed * normal + 0.6 * kSpeed * along;
  sim.addGrain(sphere, Vec3((kRadius + 0.05) * normal), Quat::Identity(), v0);
  const double m = 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const ClampedTheory t = theory(0.5, kStiffness, m);
  const double steps = 100.0;
  sim.setTimeStep(kPi / t.omega0 / steps);
  sim.initialize();
  while (sim.time() < 1.0) {
    sim.step();
    ASSERT_EQ(sim.grains().angularVelocity[0], Vec3::Zero()) << "step " << sim.stepCount();
  }
  const Vec3& v = sim.grains().velocity[0];
  EXPECT_NEAR(v.dot(along), v0.dot(along), 1e-12);
  EXPECT_NEAR(v.cross(normal).cross(normal).norm(), v0.cross(normal).cross(normal).norm(), 1e-12);
  EXPECT_NEAR(v.dot(normal) / (0.8 * kSpeed), t.restitution, kPi / steps * t.restitution);
}
