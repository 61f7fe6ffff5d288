// Inlets and outlets (boundary/inlet.hpp, boundary/outlet.hpp; stage 2b of Simulation::step).
// Closed forms:
//  - an inlet of `batch` grains every `interval` from `start`, `total` in all, has poured
//    min(total, batch (floor((t - start) / interval) + 1)) grains at time t >= start;
//  - velocity Verlet is exact under a constant force: a grain released at rest at height z0
//    is at z0 - g (n dt)^2 / 2 after n steps, and a grain entering at x0 as one that drifted
//    there with velocity v0 is at x0 + v0 k dt + g dt^2 k(k+1)/2 after k more steps (the
//    half-step velocity after k steps is v0 + k g dt). So a free grain reaches an outlet's top
//    z_top at the first step n with g (n dt)^2 / 2 >= z0 - z_top, the step it is taken at;
//  - grains that neither touch nor see the grains that come and go (beyond the neighbour
//    search) move bit for bit as they would without them: their contacts and springs are
//    carried across the renumbering;
//  - a run with an inlet and an outlet restarts bit for bit.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "geometry/shape_generators.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/state_writer.hpp"
#include "simulation/setup.hpp"
#include "support/analytic_shapes.hpp"
#include "support/resume_check.hpp"

namespace rdem {
namespace {

constexpr double kG = 9.81, kRadius = 0.5;

LinearSpringDashpot law(double friction = 0.0) {
  LinearSpringDashpot l;
  l.normalStiffness = 1e5;
  l.restitution = 0.5;
  l.friction = friction;
  l.tangentialStiffness = friction > 0.0 ? 2.0 / 7.0 * l.normalStiffness : 0.0;
  return l;
}

TEST(Inlet, PoursItsBatchesOnScheduleAndEachGrainFallsAsVelocityVerletGives) {
  Simulation sim;
  sim.setForceLaw(law());
  sim.setGravity(Vec3(0, 0, -kG));
  const int sphere = sim.addShape(support::analyticSphere(kRadius));
  const double dt = 1e-3;
  sim.setTimeStep(dt);
  Inlet inlet;
  inlet.shape = sphere;
  inlet.region.boxMin = Vec3(0, 0, 10);
  inlet.region.boxMax = Vec3(8, 8, 11.5);
  inlet.batch = 7;
  // Batch times half a step away from any step's time, so that rounding of t cannot move one.
  inlet.start = 10.5 * dt;
  inlet.interval = 100.5 * dt;
  inlet.total = 40;  // 5 full batches and one of 5
  // Faster down than the region is tall per interval: a batch has left the region when the
  // next comes, and each grain falls faster than every later one, so none ever meet.
  // No random part (the next test has one): grains of one batch then move together.
  inlet.velocity = Vec3(0, 0, -20.0);
  inlet.maxAngularSpeed = 3.0;
  sim.addBoundary(inlet);
  sim.initialize();
  std::vector<long> enteredAt;
  std::vector<Vec3> enteredAtPosition, enteredWithVelocity;
  for (int n = 1; n <= 800; ++n) {
    sim.step();
    const double t = sim.time();
    const long batches = t < inlet.start ? 0 : static_cast<long>(std::floor((t - inlet.start) / inlet.interval)) + 1;
    const long expected = std::min<long>(40, 7 * batches);
    ASSERT_EQ(sim.grains().size(), expected) << "step " << n;
    const GrainSet& g = sim.grains();
    while (static_cast<long>(enteredAt.size()) < g.size()) {
      const int k = static_cast<int>(enteredAt.size());
      enteredAt.push_back(n);
      enteredAtPosition.push_back(g.position[k]);
      // After the step that placed it: v0 + g dt / 2 (the closing half kick).
      enteredWithVelocity.push_back(g.velocity[k] - Vec3(0, 0, -kG) * 0.5 * dt);
      const Vec3 x = g.position[k];
      for (int a = 0; a < 3; ++a) {  // bounding sphere inside the region
        EXPECT_GE(x[a] - kRadius, inlet.region.boxMin[a]);
        EXPECT_LE(x[a] + kRadius, inlet.region.boxMax[a]);
      }
      EXPECT_LE((enteredWithVelocity.back() - inlet.velocity).norm(), inlet.maxSpeed * (1 + 1e-12));
    }
    ASSERT_EQ(sim.grainContacts().size(), 0u) << "grains placed overlapping, or meeting, at step " << n;
    for (int k = 0; k < g.size(); ++k) {
      const double steps = static_cast<double>(n - enteredAt[k]);
      const Vec3 expectedX = enteredAtPosition[k] + enteredWithVelocity[k] * steps * dt +
                             Vec3(0, 0, -kG) * dt * dt * steps * (steps + 1) / 2;
      ASSERT_LE((g.position[k] - expectedX).norm(), 1e-12 * (1.0 + 20.0 * steps * dt))
          << "grain " << k << ", step " << n;
    }
  }
  const Inlet& after = std::get<Inlet>(sim.boundaries()[0]);
  EXPECT_EQ(after.inserted, 40.0);
  EXPECT_EQ(after.batches, 6.0);
  EXPECT_EQ(after.missed, 0.0);
  EXPECT_TRUE(sim.validate().empty());
}

TEST(Inlet, ABatchWithoutRoomPlacesWhatFitsAndTheNextOnesMakeUpForIt) {
  Simulation sim;
  sim.setForceLaw(law());
  const int sphere = sim.addShape(support::analyticSphere(kRadius));
  sim.setTimeStep(1e-3);
  Inlet inlet;
  inlet.shape = sphere;
  inlet.region.boxMin = Vec3(0, 0, 0);
  inlet.region.boxMax = Vec3(2, 2, 1);  // room for four spheres of diameter 1 side by side
  inlet.batch = 10;
  inlet.interval = 0.05;
  inlet.total = 30;
  inlet.maxAttempts = 2000;
  inlet.velocity = Vec3(0, 0, 40.0);  // each batch leaves before the next: 2 per interval
  inlet.maxSpeed = 0.5;
  sim.addBoundary(inlet);
  sim.initialize();
  for (int n = 0; n < 70; ++n) sim.step();
  const Inlet& after = std::get<Inlet>(sim.boundaries()[0]);
  EXPECT_EQ(after.batches, 2.0);
  EXPECT_LE(after.inserted, 8.0);  // four at most per batch, the region's capacity
  EXPECT_GE(after.inserted, 2.0);
  EXPECT_EQ(after.inserted + after.missed, 20.0);
  EXPECT_EQ(sim.grains().size(), static_cast<int>(after.inserted));
  // The random part of the velocity is within max_speed of the inlet's (after the step that
  // placed it, and the one after: no gravity, no contact).
  for (int g = 0; g < sim.grains().size(); ++g)
    EXPECT_LE((sim.grains().velocity[g] - inlet.velocity).norm(), inlet.maxSpeed * (1 + 1e-12));
}

TEST(Outlet, TakesEachGrainAtTheFirstStepItsCentreIsInside) {
  Simulation sim;
  sim.setForceLaw(law());
  sim.setGravity(Vec3(0, 0, -kG));
  const int sphere = sim.addShape(support::analyticSphere(kRadius));
  const double dt = 1e-3, top = 0.0;
  sim.setTimeStep(dt);
  Outlet outlet;
  outlet.region.boxMin = Vec3(-100, -100, -50);
  outlet.region.boxMax = Vec3(100, 100, top);
  sim.addBoundary(outlet);
  // Grain k starts where it crosses the top half a step after step n_k: z0 = g dt^2 (n_k + 1/2)^2 / 2.
  const std::vector<int> crossing = {400, 37, 250, 120, 120, 600, 3};
  for (size_t k = 0; k < crossing.size(); ++k) {
    const double n = crossing[k] + 0.5;
    sim.addGrain(sphere, Vec3(3.0 * static_cast<double>(k), 0, top + 0.5 * kG * dt * dt * n * n), Quat::Identity());
  }
  sim.initialize();
  const double mass = sim.grains().mass[0];
  for (int n = 1; n <= 700; ++n) {
    sim.step();
    // The grains left: those not yet past the top, in their order.
    std::vector<size_t> left;
    for (size_t k = 0; k < crossing.size(); ++k)
      if (crossing[k] + 1 > n) left.push_back(k);
    ASSERT_EQ(sim.grains().size(), static_cast<int>(left.size())) << "step " << n;
    const double fallen = 0.5 * kG * std::pow(n * dt, 2);
    for (size_t g = 0; g < left.size(); ++g) {
      const double nk = crossing[left[g]] + 0.5;
      ASSERT_EQ(sim.grains().position[g].x(), 3.0 * static_cast<double>(left[g])) << "step " << n;
      ASSERT_NEAR(sim.grains().position[g].z(), top + 0.5 * kG * dt * dt * nk * nk - fallen, 1e-10) << "step " << n;
    }
    const Outlet& now = std::get<Outlet>(sim.boundaries()[0]);
    ASSERT_EQ(now.removed, static_cast<double>(crossing.size() - left.size()));
    ASSERT_NEAR(now.removedMass, now.removed * mass, 1e-12 * mass * 10);
  }
}

/// Two frictional cubes, one on the other, at rest on a plane under gravity tilted below the
/// friction angle (the springs hold them), at x ~ 0; optionally a grain falling far away into
/// an outlet (grain 0, so that the cubes' indices shift when it goes) and an inlet pouring
/// far away.
Simulation stackedCubes(bool othersComeAndGo) {
  Simulation sim;
  sim.setForceLaw(law(0.5));
  const double theta = 0.3;  // tan 0.3 = 0.31 < 0.5
  sim.setGravity(kG * Vec3(std::sin(theta), 0, -std::cos(theta)));
  sim.setTimeStep(2e-4);
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  const int cube = sim.addShape([] {
    Shape c = makeBox(Vec3(1.0, 1.0, 1.0), 0.05);
    c.volume = 1.0;
    c.inertiaPerMass = Vec3::Constant(1.0 / 6.0);
    return c;
  }());
  const int sphere = sim.addShape(support::analyticSphere(kRadius));
  if (othersComeAndGo) {
    sim.addGrain(sphere, Vec3(-40, 0, 1.5), Quat::Identity());
    Outlet outlet;  // around the falling sphere only
    outlet.region.boxMin = Vec3(-42, -2, 0);
    outlet.region.boxMax = Vec3(-38, 2, 1.0);
    sim.addBoundary(outlet);
    Inlet inlet;  // its grains land on the plane far from the cubes and the outlet
    inlet.shape = sphere;
    inlet.region.boxMin = Vec3(-65, -5, 1);
    inlet.region.boxMax = Vec3(-55, 5, 2);
    inlet.batch = 3;
    inlet.start = 0.05;
    inlet.interval = 0.1;
    inlet.total = 12;
    sim.addBoundary(inlet);
  }
  sim.addGrain(cube, Vec3(0, 0, 0.55 - 1e-5), Quat::Identity());
  sim.addGrain(cube, Vec3(0, 0, 1.65 - 3e-5), Quat::Identity());
  sim.initialize();
  return sim;
}

TEST(GrainExchange, GrainsApartMoveBitForBitAsIfNoneCameOrWentTheirSpringsKept) {
  Simulation alone = stackedCubes(false), shared = stackedCubes(true);
  bool removed = false, poured = false;
  for (int n = 0; n < 3000; ++n) {
    alone.step();
    shared.step();
    int firstCube = -1;
    for (int g = 0; g < shared.grains().size(); ++g)
      if (shared.grains().shape[g] == 0) {
        firstCube = g;
        break;
      }
    ASSERT_GE(firstCube, 0);
    removed |= std::get<Outlet>(shared.boundaries()[1]).removed > 0.0;
    poured |= std::get<Inlet>(shared.boundaries()[2]).inserted > 0.0;
    for (int c = 0; c < 2; ++c) {
      ASSERT_TRUE(support::sameBits(alone.grains().position[c], shared.grains().position[firstCube + c]))
          << "cube " << c << ", step " << n;
      ASSERT_TRUE(support::sameBits(alone.grains().angularMomentum[c], shared.grains().angularMomentum[firstCube + c]))
          << "cube " << c << ", step " << n;
    }
  }
  EXPECT_TRUE(removed && poured) << "nothing came or went";
  EXPECT_EQ(std::get<Outlet>(shared.boundaries()[1]).removed, 1.0);
  // The springs hold the cubes: one grain contact and the wall's, loaded.
  bool loaded = false;
  for (const Contact& c : alone.grainContacts().contacts()) loaded |= c.tangentialSpring.norm() > 0.0;
  EXPECT_TRUE(loaded);
  EXPECT_LT(alone.grains().velocity[0].norm(), 1e-3);
  EXPECT_TRUE(shared.validate().empty());
}

constexpr const char* kPouringCase = R"(
[simulation]
duration = 1.0
time_step = 2e-4
gravity = [0, 0, -9.81]
seed = 5

[material]
density = 1.0
kn = 2e5
en = 0.4
mu = 0.4

[[shape]]
name = "hexapod"
kind = "hexapod"
alpha = 3.0
d = 0.4

[[wall]]
point = [0, 0, 0]
normal = [-0.6, 0, 1]

[[inlet]]
shape = "hexapod"
box_min = [-2, -2, 2]
box_max = [2, 2, 4]
batch = 4
interval = 0.05
total = 60
velocity = [0, 0, -4]
max_speed = 0.5
max_angular_speed = 2

[[outlet]]
box_min = [-20, -20, -10]
box_max = [-1, 20, 1]
)";

TEST(GrainExchange, APourThroughAnOutletRestartsBitForBit) {
  const CaseDescription c = readCaseText(kPouringCase, "pouring.toml");
  // Grains come and go after the checkpoint (step 2500), when some have landed: checked first.
  Simulation probe;
  setUpSimulation(c, probe);
  probe.initialize();
  double insertedAt = 0, removedAt = 0;
  for (int n = 1; n <= 4500; ++n) {
    probe.step();
    if (n == 2500) {
      insertedAt = std::get<Inlet>(probe.boundaries()[1]).inserted;
      removedAt = std::get<Outlet>(probe.boundaries()[2]).removed;
    }
  }
  ASSERT_GT(insertedAt, 0.0);
  ASSERT_GT(std::get<Inlet>(probe.boundaries()[1]).inserted, insertedAt);
  ASSERT_GT(std::get<Outlet>(probe.boundaries()[2]).removed, removedAt) << "no grain left after the checkpoint";
  support::expectResumeIsExact(c, 2500, 2000, 1);
}

TEST(GrainExchange, TheStateWriterGivesBackTheInletsAndOutletsWithTheirCounts) {
  const CaseDescription c = readCaseText(kPouringCase, "pouring.toml");
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  for (int n = 0; n < 1200; ++n) sim.step();
  const CaseDescription again = readCaseText(formatState(sim, c), "state.toml");
  ASSERT_EQ(again.boundaries.size(), sim.boundaries().size());
  // The inlet and the outlet (the wall's normal is normalised again when read, to the last bit).
  for (size_t b = 1; b < again.boundaries.size(); ++b)
    EXPECT_EQ(archivedFields(again.boundaries[b]), archivedFields(sim.boundaries()[b])) << "boundary " << b;
  EXPECT_EQ(again.grains.size(), static_cast<size_t>(sim.grains().size()));
}

}  // namespace
}  // namespace rdem
