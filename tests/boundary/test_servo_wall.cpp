// Servo walls (boundary/servo_wall.hpp) against closed forms:
//  - one sphere (radius R) between a fixed floor and a servo lid with target force F, no
//    gravity: at rest both contacts carry F and overlap by F / k_n, so the sphere's centre is at
//    R - F / k_n and the lid at 2 (R - F / k_n);
//  - a box of spheres (five fixed walls, a servo lid, no gravity) squeezed to rest: the lid
//    holds its target within 1 %, and the grains' average stress sigma_zz over the box equals
//    the lid's F / A. Summed over the grains, V sigma_zz is the walls' (floor and lid carry
//    F each, their contact points H - |delta| apart, H the floor-lid distance) plus
//    sum (x_g - x0)_z R_g,z of the residual forces, so
//    |sigma_zz / (F/A) - 1| <= delta_max / H + sum |x_g - x0| |R_g| / (F H) + p_kinetic A / F;
//  - the same box with three servo walls at target stresses (sigma_x = sigma_y = sigma_3,
//    sigma_z = 2 sigma_3, a triaxial state): each holds sigma times its current face within 1 %,
//    and the grains' sigma_aa equals it within the budget above, axis by axis;
//  - a wall driven by its mass M under a target force F and touching nothing moves as
//    x = F t^2 / (2M), v = F t / M, which velocity Verlet integrates exactly (to rounding);
//  - driven by its mass, the lid squeezing one sphere rests at the closed-form positions above;
//  - a box of mass-driven stress-controlled walls restarts from a checkpoint bit for bit;
//  - a gain G above 1 / C (C its contacts' summed dashpot) still rests at the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "analysis/stress_fabric.hpp"
#include "boundary/wall_box.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"
#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"
#include "support/resume_check.hpp"

using namespace rdem;

namespace {

constexpr double kRadius = 0.5, kStiffness = 1e4;

LinearSpringDashpot law() {
  LinearSpringDashpot l;
  l.normalStiffness = kStiffness;
  l.restitution = 0.2;
  return l;
}

/// 4 x 4 x 4 spheres on a jittered grid of pitch `spacing`, from the origin.
void addSphereGrid(Simulation& sim, double spacing) {
  const int s = sim.addShape(support::analyticSphere(kRadius));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        sim.addGrain(s,
                     Vec3(spacing * (i + 0.5) + jitter(rng), spacing * (j + 0.5) + jitter(rng),
                          spacing * (k + 0.5) + jitter(rng)),
                     Quat::Identity());
}

/// What the servo lid squeezes in the one-sphere tests: a sphere of radius R resting on a fixed
/// floor at z = 0, under law(), no gravity.
void addSphereOnAFloor(Simulation& sim) {
  sim.setForceLaw(law());
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  sim.addGrain(sim.addShape(support::analyticSphere(kRadius)), Vec3(0, 0, kRadius), Quat::Identity());
}

/// A servo lid at height `z`, facing down, with the target force `target`.
ServoWall lidAt(double z, double target) {
  ServoWall lid;
  lid.point = Vec3(0, 0, z);
  lid.normal = -Vec3::UnitZ();
  lid.targetForce = target;
  return lid;
}

/// Steps `sim` 20 000 times, then expects the closed-form rest of the sphere squeezed by its
/// lid (boundary `lid`) with `target`: the lid pushes with it, both contacts overlap by
/// F / k_n, the sphere's centre is at R - F / k_n and the lid at 2 (R - F / k_n). Returns the
/// lid at rest.
const ServoWall& expectSqueezedToTheClosedFormRest(Simulation& sim, int lid, double target) {
  for (int n = 0; n < 20000; ++n) sim.step();
  const ServoWall& held = std::get<ServoWall>(sim.boundaries()[lid]);
  const double overlap = target / kStiffness;
  EXPECT_NEAR(held.pushingForce, target, 1e-6 * target);
  EXPECT_NEAR(sim.grains().position[0].z(), kRadius - overlap, 1e-9);
  EXPECT_NEAR(held.point.z(), 2.0 * (kRadius - overlap), 1e-9);
  return held;
}

}  // namespace

TEST(ServoWall, ASphereSqueezedBetweenAFloorAndAServoLidRestsAtTheClosedFormPositions) {
  const double target = 20.0;
  Simulation fresh;
  addSphereOnAFloor(fresh);
  const double timeStep = fresh.shortestCollisionTime() / 25.0;
  ServoWall lid = lidAt(2.0 * kRadius + 0.01, target);
  // Slow against the contact (K = k_n / 2, two springs in series): its time 1 / (G K) = 500 dt,
  // ten contact durations (25 dt each), so that the sphere follows quasi-statically.
  lid.gain = 0.002 / (0.5 * kStiffness * timeStep);
  lid.maxSpeed = 0.05;
  const int id = fresh.addBoundary(lid);
  fresh.setTimeStep(timeStep);
  fresh.initialize();
  EXPECT_NEAR(expectSqueezedToTheClosedFormRest(fresh, id, target).speed, 0.0, 1e-9);
}

TEST(ServoWall, ABoxSqueezedByAServoLidHoldsItsTargetAndTheGrainsCarryItsStress) {
  const double spacing = 1.005, side = 4.0 * spacing, target = 50.0;
  Simulation sim;
  sim.setForceLaw(law());
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitX(), Vec3::Zero()});
  sim.addWall(Wall{Vec3(side, 0, 0), -Vec3::UnitX(), Vec3::Zero()});
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()});
  sim.addWall(Wall{Vec3(0, side, 0), -Vec3::UnitY(), Vec3::Zero()});
  addSphereGrid(sim, spacing);
  const double timeStep = sim.shortestCollisionTime() / 25.0;
  ServoWall lid = lidAt(side, target);
  // 16 columns of four spheres on the floor: K = 16 k_n / 5 (five springs in series each);
  // G K dt = 0.002, the servo's time ten contact durations of a column.
  lid.gain = 0.002 / (16.0 / 5.0 * kStiffness * timeStep);
  lid.maxSpeed = 0.5;
  const int id = sim.addBoundary(lid);
  sim.setTimeStep(timeStep);
  sim.setViscousDamping(0.5);
  sim.initialize();
  for (int n = 0; n < 40000; ++n) sim.step();

  const ServoWall& held = std::get<ServoWall>(sim.boundaries()[id]);
  EXPECT_NEAR(held.pushingForce, target, 0.01 * target);
  const double volume = averagingVolume(sim);
  const double height = held.point.z();
  EXPECT_NEAR(volume, side * side * height, 1e-12 * volume);
  const StressAndFabric sf = stressAndFabric(sim, volume);
  const double wallStress = held.pushingForce / (side * side);
  double deepest = 0.0, residual = 0.0;
  for (const Contact& c : sim.boundaryContacts().contacts()) deepest = std::max(deepest, -c.geometry.overlap);
  const Vec3 x0(0.5 * side, 0.5 * side, 0.5 * height);
  for (int g = 0; g < sim.grains().size(); ++g)
    residual += (sim.grains().position[g] - x0).norm() * sim.grains().force[g].norm();
  const double budget =
      deepest / height + residual / (held.pushingForce * height) + sf.kineticStress.trace() / 3.0 / wallStress;
  EXPECT_NEAR(sf.stress()(2, 2) / wallStress, 1.0, budget);
  EXPECT_LT(budget, 0.02) << "the budget must be able to tell";
  RecordProperty("stress_over_wall_stress", std::to_string(sf.stress()(2, 2) / wallStress));
  RecordProperty("budget", std::to_string(budget));
}

TEST(ServoWall, ABoxOfStressControlledWallsHoldsATriaxialStateAndTheGrainsCarryIt) {
  const double spacing = 1.005, side = 4.0 * spacing, lateral = 3.0;
  const Vec3 targetStress(lateral, lateral, 2.0 * lateral);
  Simulation sim;
  sim.setForceLaw(law());
  for (int axis = 0; axis < 3; ++axis) sim.addWall(Wall{Vec3::Zero(), Vec3::Unit(axis), Vec3::Zero()});
  addSphereGrid(sim, spacing);
  const double timeStep = sim.shortestCollisionTime() / 25.0;
  std::array<int, 3> servo;
  for (int axis = 0; axis < 3; ++axis) {
    ServoWall w;
    w.point = side * Vec3::Unit(axis);
    w.normal = -Vec3::Unit(axis);
    w.targetStress = targetStress[axis];
    w.gain = 0.002 / (16.0 / 5.0 * kStiffness * timeStep);  // as the lid above: 16 columns of 5 springs
    w.maxSpeed = 0.5;
    servo[axis] = sim.addBoundary(w);
  }
  sim.setTimeStep(timeStep);
  sim.setViscousDamping(0.5);
  sim.initialize();
  for (int n = 0; n < 40000; ++n) sim.step();

  const Vec3 extent = wallBoxOf(sim.boundaries()).extent();
  const StressAndFabric sf = stressAndFabric(sim, averagingVolume(sim));
  EXPECT_NEAR(sf.volume, extent.prod(), 1e-12 * sf.volume);
  Vec3 deepest = Vec3::Zero();  // per axis, over the contacts of the walls across it
  double residual = 0.0;
  for (const Contact& c : sim.boundaryContacts().contacts())
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(c.geometry.normal[axis]) == 1.0) deepest[axis] = std::max(deepest[axis], -c.geometry.overlap);
  const Vec3 x0 = 0.5 * extent;
  for (int g = 0; g < sim.grains().size(); ++g)
    residual += (sim.grains().position[g] - x0).norm() * sim.grains().force[g].norm();
  for (int axis = 0; axis < 3; ++axis) {
    const ServoWall& held = std::get<ServoWall>(sim.boundaries()[servo[axis]]);
    const double face = extent.prod() / extent[axis];
    EXPECT_NEAR(held.targetForce, targetStress[axis] * face, 1e-12 * held.targetForce) << "axis " << axis;
    EXPECT_NEAR(held.pushingForce / face, targetStress[axis], 0.01 * targetStress[axis]) << "axis " << axis;
    const double wallStress = held.pushingForce / face;
    // The walls' contact points lie |delta| closer than the walls (the term that dominates);
    // 1e-12 for the rounding of the sums over the 250 contacts.
    const double budget = deepest[axis] / extent[axis] + residual / (held.pushingForce * extent[axis]) +
                          sf.kineticStress.trace() / 3.0 / wallStress + 1e-12;
    EXPECT_NEAR(sf.stress()(axis, axis) / wallStress, 1.0, budget) << "axis " << axis;
    EXPECT_LT(budget, 0.02) << "the budget must be able to tell";
  }
  EXPECT_NEAR(sf.deviatoricStress(), lateral, 0.02 * lateral) << "q = sigma_1 - sigma_3";
}

TEST(ServoWall, AMassDrivenWallTouchingNothingMovesAsVelocityVerletIntegratesAConstantForce) {
  Simulation sim;
  sim.setForceLaw(law());
  sim.addGrain(sim.addShape(support::analyticSphere(kRadius)), Vec3::Zero(), Quat::Identity());
  ServoWall lid;
  lid.point = Vec3(0, 0, 100.0);
  lid.normal = -Vec3::UnitZ();
  lid.targetForce = 3.0;
  lid.mass = 1.5;
  const int id = sim.addBoundary(lid);
  const double dt = sim.shortestCollisionTime() / 25.0;
  sim.setTimeStep(dt);
  sim.initialize();
  const int steps = 5000;
  for (int n = 0; n < steps; ++n) sim.step();
  const ServoWall& moved = std::get<ServoWall>(sim.boundaries()[id]);
  const double t = steps * dt, a = lid.targetForce / lid.mass;
  EXPECT_NEAR(moved.speed, a * t, 1e-12 * a * t);
  EXPECT_NEAR(100.0 - moved.point.z(), 0.5 * a * t * t, 1e-10 * 0.5 * a * t * t);
  EXPECT_GT(100.0 - moved.point.z(), 1.0) << "it must have moved measurably";
  EXPECT_LT(100.0 - moved.point.z(), 99.0 - kRadius) << "it must not have reached the grain";
}

TEST(ServoWall, AMassDrivenLidSqueezingASphereRestsAtTheClosedFormPositions) {
  const double target = 20.0;
  Simulation sim;
  addSphereOnAFloor(sim);
  ServoWall lid = lidAt(2.0 * kRadius + 0.01, target);
  lid.mass = sim.grains().mass[0];  // the dashpots, set from the grain's mass, damp it as well
  lid.maxSpeed = 0.05;
  const int id = sim.addBoundary(lid);
  sim.setTimeStep(sim.shortestCollisionTime() / 25.0);
  sim.initialize();
  EXPECT_NEAR(expectSqueezedToTheClosedFormRest(sim, id, target).speed, 0.0, 1e-9);
}

TEST(ServoWall, ABoxOfMassDrivenStressControlledWallsRestartsBitForBit) {
  CaseDescription c;
  c.shapes.push_back(makeSphere(kRadius));
  moveToPrincipalFrame(c.shapes.back());
  LinearSpringDashpot l = law();
  l.tangentialStiffness = 0.4 * kStiffness;
  l.friction = 0.5;
  c.law = l;
  const double pitch = 1.02, side = 2.0 * pitch;
  for (int k = 0; k < 8; ++k) {
    const Vec3 at = pitch * Vec3(0.5 + (k & 1), 0.5 + ((k >> 1) & 1), 0.5 + (k >> 2)) + 0.004 * Vec3(k % 3, k % 2, 0.0);
    c.grains.push_back(GrainPlacement{0, at, Quat::Identity(), 0.05 * Vec3(k % 2, 0.0, 1.0), Vec3::Zero()});
  }
  for (int axis = 0; axis < 3; ++axis) {
    c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::Unit(axis), Vec3::Zero()});
    ServoWall w;
    w.point = (side + 0.02) * Vec3::Unit(axis);
    w.normal = -Vec3::Unit(axis);
    w.targetStress = 2.0 * (axis + 1);
    w.mass = 2.0;
    w.maxSpeed = 0.3;
    c.boundaries.push_back(w);
  }
  Simulation probe;
  setUpSimulation(c, probe);
  probe.initialize();
  for (int n = 0; n < 300; ++n) probe.step();
  std::set<int> touched;
  for (const Contact& contact : probe.boundaryContacts().contacts())
    if (std::holds_alternative<ServoWall>(probe.boundaries()[contact.j])) touched.insert(contact.j);
  ASSERT_EQ(touched.size(), 3u) << "at the checkpoint every servo wall must be pushed by grains";
  support::expectResumeIsExact(c, 300, 200, 2);
}

// With its contacts' dashpots C taken explicitly, a servo of gain G C > 1 overcorrects every
// step (the speed it sets changes the dashpot force by more than the error it corrects) and
// chatters; taken at the new speed it settles like a slow one, at the same closed-form rest.
TEST(ServoWall, AGainAboveOneOverTheDashpotsStillRestsAtTheClosedFormPositions) {
  const double target = 20.0;
  Simulation sim;
  addSphereOnAFloor(sim);
  const double timeStep = sim.shortestCollisionTime() / 25.0;
  ServoWall lid = lidAt(2.0 * kRadius - 1e-4, target);
  const int id = sim.addBoundary(lid);
  sim.setTimeStep(timeStep);
  sim.initialize();
  sim.step();
  const double dashpots = std::get<ServoWall>(sim.boundaries()[id]).contactDamping;
  ASSERT_GT(dashpots, 0.0);
  // G C = 5, G K dt = 5 (K / C) dt = 0.1 or so (K = k_n / 2): stable for its springs.
  Simulation high;
  addSphereOnAFloor(high);
  lid.gain = 5.0 / dashpots;
  ASSERT_LT(lid.gain * 0.5 * kStiffness * timeStep, 0.5);
  const int highId = high.addBoundary(lid);
  high.setTimeStep(timeStep);
  high.initialize();
  expectSqueezedToTheClosedFormRest(high, highId, target);
}
