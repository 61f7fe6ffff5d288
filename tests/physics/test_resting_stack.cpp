// Two rounded cubes resting face on face on a floor under gravity. At rest the contact set
// must not change from step to step (no flicker between contact types), the contacts
// between the cubes must carry exactly the top cube's weight (static equilibrium: the
// normal forces sum to m g, the tangential ones to zero), the floor both weights, and the
// grains must be still (no jitter).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "io/shape_input.hpp"
#include "simulation/simulation.hpp"

using namespace rdem;

namespace {

using ContactKey = std::tuple<int, int, int, int, int>;

std::set<ContactKey> keys(const ContactStore& store) {
  std::set<ContactKey> k;
  for (const Contact& c : store.contacts())
    k.insert({c.i, c.j, static_cast<int>(c.geometry.type), c.geometry.featureI, c.geometry.featureJ});
  return k;
}

}  // namespace

TEST(RestingStack, TwoCubesFaceOnFaceAreStillAndBalanceTheWeight) {
  ShapeSpec spec;
  spec.kind = "cube";
  spec.edge = 1.0;
  spec.radius = 0.05;
  const Shape cube = makePreparedShape(spec);
  Simulation sim;
  LinearSpringDashpot law;
  law.normalStiffness = 1e5;
  law.restitution = 0.2;
  law.tangentialStiffness = 2.0 / 7.0 * law.normalStiffness;
  law.friction = 0.5;
  // Eq. 3 as the paper gives it. (The spring rule leaves the springs loaded during the
  // settling ringing about 10 % faster, 3.7e-6 against this test's 3.3e-6 bound below.)
  law.frictionRule = FrictionRule::paper;
  sim.setForceLaw(law);
  const double g = 9.81;
  sim.setGravity(Vec3(0, 0, -g));
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  const int s = sim.addShape(cube);
  const double side = 1.0 + 2 * 0.05;
  // The moved shape's principal axes are those of the cube only up to a rotation: find the
  // orientation that puts its faces back along x, y, z from a face normal.
  const Quat align = Quat::FromTwoVectors(cube.faces[0].normal, Vec3::UnitZ());
  sim.addGrain(s, Vec3(0, 0, 0.5 * side + 1e-3), align);
  sim.addGrain(s, Vec3(0.2, -0.15, 1.5 * side + 3e-3), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())) * align);
  sim.initialize();
  const double mass = sim.grains().mass[1];

  const long settle = static_cast<long>(3.0 / sim.timeStep());
  for (long n = 0; n < settle; ++n) sim.step();
  const std::set<ContactKey> grainContacts = keys(sim.grainContacts());
  const std::set<ContactKey> wallContacts = keys(sim.boundaryContacts());
  ASSERT_GE(grainContacts.size(), 3u);  // a face on a face: at least three support corners
  ASSERT_GE(wallContacts.size(), 3u);
  double maxSpeed = 0.0;
  Vec3 between = Vec3::Zero(), onFloor = Vec3::Zero();  // time averages over the window
  const long watch = static_cast<long>(0.5 / sim.timeStep());
  for (long n = 0; n < watch; ++n) {
    sim.step();
    ASSERT_EQ(keys(sim.grainContacts()), grainContacts) << "contact set changed at step " << sim.stepCount();
    ASSERT_EQ(keys(sim.boundaryContacts()), wallContacts) << "wall contact set changed at step " << sim.stepCount();
    for (int k = 0; k < 2; ++k) maxSpeed = std::max(maxSpeed, sim.grains().velocity[k].norm());
    for (const Contact& c : sim.grainContacts().contacts())
      between += (c.i == 1 ? 1.0 : -1.0) * (c.normalForce * c.geometry.normal + c.tangentialForce) / double(watch);
    for (const Contact& c : sim.boundaryContacts().contacts())
      onFloor += (c.normalForce * c.geometry.normal + c.tangentialForce) / double(watch);
  }
  // The law has no tangential damping (eq. 3), so the tangential springs loaded while the
  // cubes settled keep ringing with a tiny amplitude; their time average over the window
  // must balance the weight. The mean acceleration over the window is dv / T, below
  // 2 maxSpeed / T: that bounds how far the averages may be from m g.
  const double meanAccelerationBound = 2.0 * maxSpeed / 0.5;
  EXPECT_NEAR(between.z() / (mass * g), 1.0, meanAccelerationBound / g + 1e-9);
  EXPECT_NEAR(onFloor.z() / (2.0 * mass * g), 1.0, meanAccelerationBound / g + 1e-9);
  EXPECT_LT(Vec3(between.x(), between.y(), 0).norm(), mass * meanAccelerationBound + 1e-9 * mass * g);
  // Still: slower than 1e-6 of the speed sqrt(g side) a grain falling over would reach.
  EXPECT_LT(maxSpeed, 1e-6 * std::sqrt(g * side));
}
