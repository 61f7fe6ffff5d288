// Same input and seed give the same result, bit for bit; another seed gives another one.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"
#include "io/shape_input.hpp"
#include "simulation/setup.hpp"
#include "support/frictional_pour.hpp"
#include "support/resume_check.hpp"

using namespace rdem;

namespace {

CaseDescription pour(std::uint64_t seed) { return support::frictionalPentagonPour(seed); }

/// FNV-1a over the bytes of every grain's position, orientation and velocities.
std::uint64_t stateHash(const Simulation& sim) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const double* data, size_t count) {
    const unsigned char* bytes = reinterpret_cast<const unsigned char*>(data);
    for (size_t k = 0; k < count * sizeof(double); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
  };
  const GrainSet& g = sim.grains();
  for (int i = 0; i < g.size(); ++i) {
    mix(g.position[i].data(), 3);
    mix(g.orientation[i].coeffs().data(), 4);
    mix(g.velocity[i].data(), 3);
    mix(g.angularMomentum[i].data(), 3);
  }
  return h;
}

/// stateHash mixed with every boundary's archived fields (their motion and state).
std::uint64_t stateAndBoundariesHash(const Simulation& sim) {
  std::uint64_t h = stateHash(sim);
  for (const Boundary& b : sim.boundaries())
    for (double v : archivedFields(b)) {
      const unsigned char* bytes = reinterpret_cast<const unsigned char*>(&v);
      for (size_t k = 0; k < sizeof v; ++k) h = (h ^ bytes[k]) * 1099511628211ull;
    }
  return h;
}

/// `skinRatio` > 0: the Verlet skin in units of the smallest sweeping radius.
std::uint64_t runAndHash(std::uint64_t seed, double skinRatio = 0.0, bool skipCandidates = true) {
  Simulation sim;
  CaseDescription c = pour(seed);
  if (skinRatio > 0.0) {
    double radius = 1e300;
    for (const Shape& s : c.shapes) radius = std::min(radius, s.radius);
    c.neighborSkin = skinRatio * radius;
  }
  setUpSimulation(c, sim);
  sim.setCandidateSkipping(skipCandidates);
  sim.initialize();
  for (int n = 0; n < 3000; ++n) sim.step();
  EXPECT_GT(sim.grainContacts().size() + sim.boundaryContacts().size(), 0u);
  return stateHash(sim);
}

}  // namespace

TEST(Determinism, SameSeedSameStateBitForBit) {
  const std::uint64_t a = runAndHash(7), b = runAndHash(7), c = runAndHash(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// The narrow phase and the force law run on several threads; the contacts are gathered in
// the same order and the forces summed on one thread, so the state is the same bit for
// bit whatever the thread count.
TEST(Determinism, OneAndTwoThreadsGiveTheSameStateBitForBit) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::uint64_t one = runAndHash(7);
  omp_set_num_threads(2);
  const std::uint64_t two = runAndHash(7);
  omp_set_num_threads(3);  // more threads than cores, and uneven slices
  const std::uint64_t three = runAndHash(7);
  omp_set_num_threads(before);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
}

// The Verlet skin decides how often the lists are rebuilt, never which contacts exist, and
// the tangential springs are carried over whether the lists were rebuilt or not: any skin
// gives the same trajectory bit for bit (frictional plates: contacts come and go with
// their history).
TEST(Determinism, TheVerletSkinDoesNotChangeTheTrajectory) {
  const std::uint64_t reference = runAndHash(7);
  EXPECT_EQ(runAndHash(7, 0.05), reference);
  EXPECT_EQ(runAndHash(7, 2.0), reference);
}

// Passing over the candidates that cannot touch yet (CandidateSkips) changes which feature
// pairs the narrow phase examines, never which contacts it finds: the trajectory is the
// same bit for bit with skips and without, at a thin skin (many rebuilds) and a thick one
// (long runs between rebuilds, where skips matter most).
TEST(Determinism, SkippingCandidatesDoesNotChangeTheTrajectory) {
  EXPECT_EQ(runAndHash(7, 0.0, true), runAndHash(7, 0.0, false));
  EXPECT_EQ(runAndHash(7, 2.0, true), runAndHash(7, 2.0, false));
}

// Every kind of wall at once (boundary/boundary.hpp): frictional plates poured into a box of
// fixed, moving and servo walls (stress- and force-targeted, gain- and mass-driven). The
// boundaries' loads are summed in fixed blocks, so their motion, and the grains', is the same
// bit for bit on any thread count.
TEST(Determinism, ABoxOfEveryKindOfWallGivesTheSameStateOnOneTwoAndThreeThreads) {
  auto run = [](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    CaseDescription c = pour(7);
    c.boundaries.push_back(Wall{Vec3(-1.5, 0, 0), Vec3::UnitX(), Vec3::Zero()});
    c.boundaries.push_back(Wall{Vec3(0, -1.5, 0), Vec3::UnitY(), Vec3(0, 0.5, 0)});
    c.boundaries.push_back(ServoWall{
        .point = Vec3(1.5, 0, 0), .normal = -Vec3::UnitX(), .targetStress = 2.0, .gain = 0.2, .maxSpeed = 2.0});
    c.boundaries.push_back(ServoWall{
        .point = Vec3(0, 1.5, 0), .normal = -Vec3::UnitY(), .targetStress = 2.0, .mass = 0.05, .maxSpeed = 2.0});
    c.boundaries.push_back(ServoWall{
        .point = Vec3(0, 0, 2.2), .normal = -Vec3::UnitZ(), .targetForce = 5.0, .gain = 0.5, .maxSpeed = 2.0});
    Simulation sim;
    setUpSimulation(c, sim);
    sim.initialize();
    for (int n = 0; n < 8000; ++n) sim.step();  // 0.65 s: the servo walls and the lid reach the grains
    omp_set_num_threads(before);
    std::set<int> touched;
    for (const Contact& contact : sim.boundaryContacts().contacts()) touched.insert(contact.j);
    EXPECT_EQ(touched.size(), sim.boundaries().size()) << "every wall must carry grains by the end";
    return stateAndBoundariesHash(sim);
  };
  const std::uint64_t one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(3), one);
}

// A pressure-controlled periodic cell of 600 frictional hexapods: contacts across the faces,
// the cell's size driven by the grains' virial (a deterministic sum) and the grains scaled
// with it; the same state and cell, bit for bit, on one, two and three threads.
TEST(Determinism, APressureControlledPeriodicCellGivesTheSameStateOnOneTwoAndThreeThreads) {
  auto run = [](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    CaseDescription c;
    c.shapes.push_back(makeHexapod(0.5, 0.2));
    moveToPrincipalFrame(c.shapes.back());
    LinearSpringDashpot law;
    law.normalStiffness = 1e4;
    law.restitution = 0.5;
    law.friction = 0.3;
    law.tangentialStiffness = 2e3;
    c.law = law;
    PeriodicCell cell;
    cell.lattice.periodic = {true, true, true};
    cell.lattice.size = cell.sizeAtListBuild = Vec3::Constant(12.0);
    cell.pressure = 50.0;
    cell.mass = 5.0;
    cell.terminalSpeed = 5.0;
    c.boundaries.push_back(cell);
    RandomInsertion in;
    in.shape = 0;
    in.count = 600;
    in.region.boxMax = Vec3::Constant(12.0);
    in.maxSpeed = in.maxAngularSpeed = 3.0;
    c.insertions.push_back(in);
    c.seed = 11;
    Simulation sim;
    setUpSimulation(c, sim);
    sim.initialize();
    long acrossFaces = 0;
    for (int n = 0; n < 4000; ++n) {
      sim.step();
      for (const Contact& k : sim.grainContacts().contacts()) acrossFaces += !isOrigin(k.geometry.image);
    }
    omp_set_num_threads(before);
    EXPECT_GT(acrossFaces, 0);
    EXPECT_GT(sim.grainContacts().size(), 50u) << "the cell has pressed the grains together";
    EXPECT_GT(sim.neighborPairs(), 512u) << "enough pairs for the contact search to run on threads";
    return stateAndBoundariesHash(sim);
  };
  const std::uint64_t one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(3), one);
}
