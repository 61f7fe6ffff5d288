// Same input and seed give the same result, bit for bit; another seed gives another one.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "io/shape_input.hpp"
#include "simulation/setup.hpp"
#include "support/frictional_pour.hpp"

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
