// Spheres under a law without history take the pair path (physics/point_pair_forces.hpp): a
// force per Verlet pair, the contact records built only when asked for. The path must give
// the trajectory of the contact records' path bit for bit (the same calls on the same data,
// summed in the same order; ==, so a zero's sign aside) on one thread and on two (whose
// shares exchange the pairs between them before they sum), the records that path builds,
// the same state on any thread count, and the deep-overlap diagnostic.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <string>

#include "boundary/periodic_cell.hpp"
#include "simulation/setup.hpp"
#include "support/analytic_shapes.hpp"

using namespace rdem;

namespace {

enum class Enclosure { walls, pressureCell };

/// 600 frictionless spheres of two sizes (radii 0.5 and 0.35), thrown at random: in a box of
/// walls under gravity, or in a pressure-controlled periodic cell that presses them together
/// (contacts across its faces, and the cell driven by the grains' virial, which needs the
/// records' forces every step).
CaseDescription sphereCase(Enclosure enclosure, const ForceLaw& law) {
  CaseDescription c;
  c.shapes.push_back(support::analyticSphere(0.5));
  c.shapes.push_back(support::analyticSphere(0.35));
  c.law = law;
  c.seed = 5;
  const double side = 9.0;
  for (int shape = 0; shape < 2; ++shape) {
    RandomInsertion in;
    in.shape = shape;
    in.count = 300;
    in.region.boxMin = Vec3::Zero();
    in.region.boxMax = Vec3::Constant(side);
    in.maxSpeed = 3.0;
    c.insertions.push_back(in);
  }
  if (enclosure == Enclosure::walls) {
    c.gravity = Vec3(0, 0, -9.81);
    for (int a = 0; a < 3; ++a) {
      c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::Unit(a), Vec3::Zero()});
      c.boundaries.push_back(Wall{Vec3::Constant(side), -Vec3::Unit(a), Vec3::Zero()});
    }
  } else {
    PeriodicCell cell;
    cell.lattice.periodic = {true, true, true};
    cell.lattice.size = cell.sizeAtListBuild = Vec3::Constant(side);
    cell.pressure = 200.0;
    cell.mass = 5.0;
    cell.terminalSpeed = 5.0;
    c.boundaries.push_back(cell);
  }
  return c;
}

LinearSpringDashpot frictionlessLinear() {
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.3;
  return law;
}

HertzMindlin frictionlessHertz() {
  HertzMindlin law;
  law.youngModulus = 1e6;
  law.restitution = 0.3;
  law.referenceSpeed = 3.0;
  return law;
}

struct SphereRun {
  Simulation sim;
  explicit SphereRun(const CaseDescription& c, bool perPair) {
    setUpSimulation(c, sim);
    sim.allowForcesPerPair(perPair);
    sim.initialize();
  }
};

/// Counts the grains whose position, velocity or force differ between the two runs.
int differingGrains(const Simulation& a, const Simulation& b) {
  int differ = 0;
  for (int g = 0; g < a.grains().size(); ++g)
    differ += !(a.grains().position[g] == b.grains().position[g] && a.grains().velocity[g] == b.grains().velocity[g] &&
                a.grains().force[g] == b.grains().force[g]);
  return differ;
}

/// Counts the contacts of `a` that differ from those of `b` in grains, image, geometry, force
/// or wrench (the two arrays have the same length).
int differingContacts(const Simulation& a, const Simulation& b) {
  const std::vector<Contact>& ca = a.grainContacts().contacts();
  const std::vector<Contact>& cb = b.grainContacts().contacts();
  int differ = 0;
  for (size_t k = 0; k < ca.size(); ++k) {
    const Contact& x = ca[k];
    const Contact& y = cb[k];
    differ +=
        !(x.i == y.i && x.j == y.j && x.geometry.image == y.geometry.image && x.geometry.normal == y.geometry.normal &&
          x.geometry.point == y.geometry.point && x.geometry.overlap == y.geometry.overlap &&
          x.normalForce == y.normalForce && x.tangentialForce == y.tangentialForce &&
          a.grainContactWrenches()[k].force == b.grainContactWrenches()[k].force);
  }
  return differ;
}

/// The pair path stepped on `pairThreads` threads (on more than one, the pairs between two
/// threads' shares are evaluated apart first), the records path on two.
void expectTheRecordsPath(const CaseDescription& c, int steps, int pairThreads) {
  const int before = omp_get_max_threads();
  SphereRun pairs(c, true), records(c, false);
  for (int n = 1; n <= steps; ++n) {
    omp_set_num_threads(pairThreads);
    pairs.sim.step();
    omp_set_num_threads(2);
    records.sim.step();
    omp_set_num_threads(before);
    if (n % 100 != 0) continue;  // the records asked for now and then, as outputs do
    ASSERT_EQ(pairs.sim.grainContacts().size(), records.sim.grainContacts().size()) << "step " << n;
    ASSERT_EQ(differingContacts(pairs.sim, records.sim), 0) << "step " << n;
  }
  EXPECT_TRUE(pairs.sim.forcesPerPair());
  EXPECT_FALSE(records.sim.forcesPerPair());
  EXPECT_EQ(differingGrains(pairs.sim, records.sim), 0);
  EXPECT_EQ(pairs.sim.elasticEnergy(), records.sim.elasticEnergy());
  EXPECT_GT(pairs.sim.grainContacts().size(), 60u) << "a tenth of the spheres touch: a bed, or pressed together";
  if (pairThreads > 1) {
    EXPECT_GT(pairs.sim.neighborPairs(), 512u) << "enough pairs for the pair loop to run on threads";
  }
}

/// FNV-1a over the bytes of every grain's position and velocity, and the cell's size.
std::uint64_t stateHash(const Simulation& sim) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const double* data, size_t count) {
    const unsigned char* bytes = reinterpret_cast<const unsigned char*>(data);
    for (size_t k = 0; k < count * sizeof(double); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
  };
  for (int g = 0; g < sim.grains().size(); ++g) {
    mix(sim.grains().position[g].data(), 3);
    mix(sim.grains().velocity[g].data(), 3);
  }
  mix(sim.lattice().size.data(), 3);
  return h;
}

}  // namespace

TEST(PointPairForces, TheTrajectoryAndContactsOfTheRecordsPathInABoxOfWalls) {
  expectTheRecordsPath(sphereCase(Enclosure::walls, frictionlessLinear()), 3000, 1);
}

TEST(PointPairForces, TheTrajectoryAndContactsOfTheRecordsPathInABoxOfWallsOnTwoThreads) {
  expectTheRecordsPath(sphereCase(Enclosure::walls, frictionlessLinear()), 3000, 2);
}

TEST(PointPairForces, TheTrajectoryAndContactsOfTheRecordsPathInAPressureControlledPeriodicCell) {
  expectTheRecordsPath(sphereCase(Enclosure::pressureCell, frictionlessLinear()), 1500, 1);
}

TEST(PointPairForces, TheTrajectoryAndContactsOfTheRecordsPathUnderHertz) {
  expectTheRecordsPath(sphereCase(Enclosure::walls, frictionlessHertz()), 3000, 2);
}

TEST(PointPairForces, FrictionTakesTheRecordsPath) {
  LinearSpringDashpot law = frictionlessLinear();
  law.friction = 0.3;
  law.tangentialStiffness = 2e3;
  SphereRun run(sphereCase(Enclosure::walls, law), true);
  run.sim.step();
  EXPECT_FALSE(run.sim.forcesPerPair()) << "a tangential spring is history: it needs the records";
}

// A gravity component of -0 (a user's "-0.0", or a rotated vector's) gives a free grain a
// force of +0 along it on both paths: the paths agree on a zero's sign too, and the pair
// path's sums are never -0 (adding a non-touching pair's zero must change no bit of them).
TEST(PointPairForces, AGravityComponentOfMinusZeroGivesAFreeGrainAForceOfPlusZeroOnBothPaths) {
  for (const bool perPair : {true, false}) {
    Simulation sim;
    sim.setForceLaw(frictionlessLinear());
    sim.setGravity(Vec3(-0.0, 0.0, -9.81));
    const int sphere = sim.addShape(support::analyticSphere(0.5));
    sim.addGrain(sphere, Vec3::Zero(), Quat::Identity(), Vec3::Zero());
    sim.setTimeStep(1e-3);
    sim.allowForcesPerPair(perPair);
    sim.initialize();
    sim.step();
    const char* path = perPair ? "the pair path" : "the records path";
    EXPECT_EQ(sim.forcesPerPair(), perPair) << path;
    EXPECT_FALSE(std::signbit(sim.grains().force[0].x())) << path;
    EXPECT_EQ(sim.grains().force[0].z(), -9.81 * sim.grains().mass[0]) << path;
  }
}

TEST(PointPairForces, OneTwoAndThreeThreadsGiveTheSameStateBitForBit) {
  auto run = [](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    SphereRun r(sphereCase(Enclosure::pressureCell, frictionlessLinear()), true);
    for (int n = 0; n < 1500; ++n) r.sim.step();
    omp_set_num_threads(before);
    EXPECT_GT(r.sim.neighborPairs(), 512u) << "enough pairs for the pair loop to run on threads";
    return stateHash(r.sim);
  };
  const std::uint64_t one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(3), one);
}

// Two spheres of radius 0.5 meeting at 200 m/s with a time step far too long for the spring:
// the first step that finds them touching finds them overlapping by more than half a radius,
// which the pair loop must report (its contacts have no records for the usual scan).
TEST(PointPairForces, ADeepOverlapStopsTheRunNamingTheGrains) {
  Simulation sim;
  sim.setForceLaw(frictionlessLinear());
  const int sphere = sim.addShape(support::analyticSphere(0.5));
  sim.addGrain(sphere, Vec3(-0.6, 0, 0), Quat::Identity(), Vec3(100, 0, 0));
  sim.addGrain(sphere, Vec3(0.6, 0, 0), Quat::Identity(), Vec3(-100, 0, 0));
  sim.setTimeStep(0.0017);  // 0.34 of approach a step: overlaps of 0.14, then about 0.47
  sim.initialize();
  std::string message;
  try {
    for (int n = 0; n < 10; ++n) sim.step();
  } catch (const SimulationError& e) {
    message = e.what();
  }
  EXPECT_TRUE(sim.forcesPerPair());
  EXPECT_NE(message.find("grain 0 and grain 1 overlap by"), std::string::npos) << message;
}
