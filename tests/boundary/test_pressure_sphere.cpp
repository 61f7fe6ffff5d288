// The pressure sphere of eq. 6 against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"
#include "simulation/simulation.hpp"

namespace rdem {
namespace {

// A grain far inside, so that the membrane has something to integrate with; it is never reached.
Simulation membraneOnly(double radius, double mass, double pressure, double terminalSpeed) {
  Simulation sim;
  Shape s = makeSphere(0.5);
  moveToPrincipalFrame(s);
  sim.addShape(s);
  sim.addGrain(0, Vec3::Zero(), Quat::Identity());
  PressureSphere p;
  p.radius = radius;
  p.mass = mass;
  p.pressure = pressure;
  p.terminalSpeed = terminalSpeed;
  sim.setPressureSphere(p);
  sim.setTimeStep(1e-3);
  sim.initialize();
  return sim;
}

// Without grains in reach, M R'' = -p 4 pi R^2 conserves (1/2) M R'^2 + p (4/3) pi R^3, so
// R'(R) = -sqrt(8 pi p (R0^3 - R^3) / (3 M)) from rest at R0.
TEST(PressureSphere, MembraneAloneFollowsTheClosedForm) {
  const double R0 = 10.0, M = 5e3, p = 2.0;
  Simulation sim = membraneOnly(R0, M, p, 0.0);
  int checked = 0;
  while (sim.pressureSphere().radius > 3.0) {
    sim.step();
    if (sim.stepCount() % 500 == 0) {
      const double R = sim.pressureSphere().radius;
      const double expected = -std::sqrt(8.0 * std::numbers::pi * p * (R0 * R0 * R0 - R * R * R) / (3.0 * M));
      // Velocity Verlet: a second-order error, (dt / collapse time)^2 ~ 1e-8 here.
      EXPECT_NEAR(sim.pressureSphere().radialVelocity, expected, 1e-6 * std::abs(expected) + 1e-9) << "R = " << R;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5);
  EXPECT_TRUE(sim.boundaryContacts().contacts().empty());
}

// With the damping, the membrane's speed under the pressure alone approaches v* from below
// and never exceeds it: R'' = -(p A / M)(1 + R'/v*), so R' -> -v*.
TEST(PressureSphere, DampedMembraneApproachesItsTerminalSpeed) {
  const double vStar = 0.5;
  Simulation sim = membraneOnly(50.0, 100.0, 1.0, vStar);
  double fastest = 0.0;
  for (int n = 0; n < 20000; ++n) {
    sim.step();
    fastest = std::max(fastest, -sim.pressureSphere().radialVelocity);
  }
  EXPECT_LE(fastest, vStar * (1.0 + 1e-9));
  EXPECT_NEAR(-sim.pressureSphere().radialVelocity, vStar, 1e-6 * vStar);
}

// The membrane against a shell of grains, as one degree of freedom: F_out = K (R0 - R) - C R'
// (springs and dashpots in parallel), with the dashpots so strong for its mass that an
// explicit half kick diverges (C dt / M = 8 > 2). The implicit half kick settles at the
// closed-form equilibrium K (R0 - R) = p 4 pi R^2 without chattering.
TEST(PressureSphere, StiffDashpotsOnALightMembraneSettleAtEquilibrium) {
  PressureSphere p;
  p.radius = 10.0;
  p.mass = 1.0;
  p.pressure = 1e-3;
  const double R0 = 10.0, K = 1e4, C = 800.0, dt = 0.01;
  ASSERT_GT(C * dt / p.mass, 2.0);
  auto evaluate = [&] {
    p.outwardForce = std::max(0.0, K * (R0 - p.radius) - C * p.radialVelocity);
    p.contactDamping = p.outwardForce > 0.0 ? C : 0.0;
    p.velocityAtForces = p.radialVelocity;
  };
  evaluate();
  std::vector<double> last;
  for (int n = 0; n < 20000; ++n) {
    p.halfKick(dt);
    p.drift(dt);
    evaluate();
    p.halfKick(dt);
    if (n >= 19990) last.push_back(p.outwardForce / (p.pressure * p.area()));
  }
  // Equilibrium radius: K (R0 - R) = 4 pi p R^2, the positive root.
  const double a = 4.0 * std::numbers::pi * p.pressure;
  const double R = (-K + std::sqrt(K * K + 4.0 * a * K * R0)) / (2.0 * a);
  EXPECT_NEAR(p.radius, R, 1e-9 * R);
  for (double balance : last) EXPECT_NEAR(balance, 1.0, 1e-6);  // every step, not every other one
}

TEST(PressureSphere, GrainAtRestAtTheCentreIsUntouched) {
  Simulation sim = membraneOnly(10.0, 1e6, 1.0, 0.0);
  for (int n = 0; n < 1000; ++n) sim.step();
  EXPECT_EQ(sim.grains().position[0], Vec3::Zero());
  EXPECT_EQ(sim.grains().velocity[0], Vec3::Zero());
  EXPECT_EQ(sim.grains().angularMomentum[0], Vec3::Zero());
  EXPECT_LT(sim.pressureSphere().radius, 10.0);  // while the membrane did move
}

// Only the vertex farthest out touches, with the normal towards the centre.
TEST(PressureSphere, ContactsAreVertexContactsPointingInward) {
  Shape rod = makeSpherocylinder(2.0, 0.5);
  moveToPrincipalFrame(rod);
  PressureSphere p;
  p.radius = 3.0;
  std::vector<const Shape*> shapes{&rod};
  PosedShapeCache cache;
  cache.reserve(shapes);
  // The principal frame puts the rod's axis along x (smallest moment): vertices at x = +-1,
  // so at x = 1.6 the far vertex is at 2.6 and overlaps by 3 - 2.6 - 0.5 = -0.1.
  cache.update(0, Vec3(1.6, 0, 0), Quat::Identity());
  std::vector<ContactGeometry> out;
  ASSERT_EQ(p.findContacts(cache.view(0), 0.0, out), 1);
  EXPECT_NEAR(out[0].overlap, 3.0 - 2.6 - 0.5, 1e-12);
  EXPECT_NEAR(out[0].normal.x(), -1.0, 1e-12);
  EXPECT_EQ(out[0].featureJ, 0);  // the membrane's one feature: the sphere itself
  EXPECT_EQ(out[0].type, ContactType::VertexBoundary);
}

}  // namespace
}  // namespace rdem
