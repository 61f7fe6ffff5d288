// Checkpoints: a run saved at step K, encoded, decoded and restored into a freshly set-up
// simulation goes on bit for bit as the run that never stopped (also on another thread
// count, since results do not depend on it); a damaged or truncated file is refused.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>

#include "io/checkpoint.hpp"
#include "io/input_error.hpp"
#include "io/shape_input.hpp"
#include "simulation/compaction_case.hpp"
#include "simulation/setup.hpp"
#include "support/frictional_pour.hpp"

using namespace rdem;

namespace {

/// Frictional pentagons poured on a floor: tangential springs, walls, grain-grain contacts.
CaseDescription pour() { return support::frictionalPentagonPour(5); }

/// Frictional hexapods squeezed by the pressure sphere (eq. 6).
CaseDescription compaction() {
  CompactionSettings s;
  ShapeSpec spec;
  spec.kind = "hexapod";
  spec.alpha = 2.0;
  spec.diameter = 1.0;
  s.shape = makePreparedShape(spec);
  s.count = 60;
  s.friction = 0.3;
  s.seed = 2;
  return compactionCase(s);
}

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

void expectSameState(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.stepCount(), b.stepCount());
  ASSERT_EQ(a.time(), b.time());
  ASSERT_EQ(a.grains().size(), b.grains().size());
  for (int g = 0; g < a.grains().size(); ++g) {
    ASSERT_TRUE(sameBits(a.grains().position[g], b.grains().position[g])) << "grain " << g;
    ASSERT_TRUE(sameBits(a.grains().velocity[g], b.grains().velocity[g])) << "grain " << g;
    ASSERT_TRUE(sameBits(a.grains().angularMomentum[g], b.grains().angularMomentum[g])) << "grain " << g;
    ASSERT_EQ(std::memcmp(a.grains().orientation[g].coeffs().data(), b.grains().orientation[g].coeffs().data(), 32), 0);
    ASSERT_TRUE(sameBits(a.grains().force[g], b.grains().force[g])) << "grain " << g;
  }
  const auto& ca = a.grainContacts().contacts();
  const auto& cb = b.grainContacts().contacts();
  ASSERT_EQ(ca.size(), cb.size());
  for (size_t k = 0; k < ca.size(); ++k) ASSERT_TRUE(sameBits(ca[k].tangentialSpring, cb[k].tangentialSpring)) << k;
  if (a.hasPressureSphere()) {
    EXPECT_EQ(a.pressureSphere().radius, b.pressureSphere().radius);
    EXPECT_EQ(a.pressureSphere().radialVelocity, b.pressureSphere().radialVelocity);
  }
  EXPECT_EQ(a.neighborListBuilds(), b.neighborListBuilds());
}

void expectResumeIsExact(const CaseDescription& c, int stepsBefore, int stepsAfter, int threadsAfter) {
  Simulation straight, first;
  setUpSimulation(c, straight);
  straight.initialize();
  setUpSimulation(c, first);
  first.initialize();
  // Checkpoint at a step where grains touch each other, so that springs cross it.
  while (first.stepCount() < stepsBefore || (first.grainContacts().size() == 0 && first.stepCount() < 4 * stepsBefore))
    first.step();
  ASSERT_GT(first.grainContacts().size(), 0u) << "no contact carries a history across the checkpoint";
  stepsBefore = static_cast<int>(first.stepCount());
  Checkpoint saved{"test", "{}", first.restartState(), {}};
  const Checkpoint read = decodeCheckpoint(encodeCheckpoint(saved), "memory");

  CaseDescription bare = c;
  bare.insertions.clear();
  bare.grains.clear();
  Simulation resumed;
  setUpSimulation(bare, resumed);
  resumed.restore(read.simulation);

  const int before = omp_get_max_threads();
  for (int n = 0; n < stepsBefore + stepsAfter; ++n) straight.step();
  omp_set_num_threads(threadsAfter);
  for (int n = 0; n < stepsAfter; ++n) resumed.step();
  omp_set_num_threads(before);
  // Frictional contacts kept their springs across the checkpoint (else forces differ).
  bool sliding = false;
  for (const Contact& k : straight.grainContacts().contacts()) sliding |= k.tangentialSpring.norm() > 0.0;
  EXPECT_TRUE(sliding);
  expectSameState(straight, resumed);
}

}  // namespace

TEST(Checkpoint, PourResumedGoesOnBitForBit) { expectResumeIsExact(pour(), 3000, 2000, 1); }

TEST(Checkpoint, CompactionResumedOnTwoThreadsGoesOnBitForBit) { expectResumeIsExact(compaction(), 2000, 2000, 2); }

TEST(Checkpoint, StopCriterionWindowAndOptionsSurvive) {
  Simulation sim;
  setUpSimulation(pour(), sim);
  sim.initialize();
  Checkpoint c{"compact", "{\"np\": 40}", sim.restartState(), {{{100, 1.5}, {200, 2.25}}, 0.125, "max_steps"}};
  const Checkpoint r = decodeCheckpoint(encodeCheckpoint(c), "memory");
  EXPECT_EQ(r.command, "compact");
  EXPECT_EQ(r.options, c.options);
  EXPECT_EQ(r.stop.samples, c.stop.samples);
  EXPECT_EQ(r.stop.elasticChange, 0.125);
  EXPECT_EQ(r.stop.reason, "max_steps");
}

TEST(Checkpoint, DamagedOrTruncatedFilesAreRefused) {
  Simulation sim;
  setUpSimulation(pour(), sim);
  sim.initialize();
  const std::string bytes = encodeCheckpoint(Checkpoint{"run", "{}", sim.restartState(), {}});
  auto refused = [](const std::string& b, const std::string& why) {
    try {
      decodeCheckpoint(b, "ck.bin");
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "ck.bin");
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  EXPECT_TRUE(refused(bytes.substr(0, bytes.size() / 2), "checksum"));
  std::string flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x10;
  EXPECT_TRUE(refused(flipped, "checksum"));
  EXPECT_TRUE(refused("RDEMCKP", "not an rdem checkpoint"));
  EXPECT_TRUE(refused("hello, world, this is not a checkpoint", "not an rdem checkpoint"));
  EXPECT_FALSE(refused(bytes, ""));
}

TEST(Checkpoint, RestoreRefusesAStateOfOtherShapes) {
  Simulation sim;
  setUpSimulation(pour(), sim);
  sim.initialize();
  const RestartState state = sim.restartState();
  CaseDescription other = pour();
  other.insertions.clear();
  other.density = 2.0;  // same shapes, other grain masses
  Simulation wrong;
  setUpSimulation(other, wrong);
  EXPECT_THROW(wrong.restore(state), std::invalid_argument);
}

namespace {

std::uint64_t fnv1a(const std::string& bytes) {  // the checksum's published definition
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

/// A checkpoint file from its bytes without the checksum: marked `version` and closed with
/// the checksum (to build older layouts, or mislabelled ones, from a current encoding).
std::string asVersion(std::string body, std::uint32_t version) {
  std::memcpy(body.data() + 8, &version, sizeof version);
  const std::uint64_t sum = fnv1a(body);
  body.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return body;
}

}  // namespace

// Version 1 files (written before the membrane's implicit half kick) have no contact
// damping and no R' of the forces after the membrane's six doubles. Built here from a
// version 3 encoding by dropping those 16 bytes and the wall time: it reads with damping 0
// and R' of the forces = R', and every other field as written.
TEST(Checkpoint, VersionOneFilesReadWithoutTheMembraneDampingFields) {
  Simulation sim;
  setUpSimulation(compaction(), sim);
  sim.initialize();
  for (int n = 0; n < 200; ++n) sim.step();
  RestartState state = sim.restartState();
  ASSERT_TRUE(state.sphere.has_value());
  // Values that occur nowhere else in the file, to find the two fields by their bytes.
  state.sphere->contactDamping = 12345.678901;
  state.sphere->velocityAtForces = -8765.4321012;
  const std::string v2 = encodeCheckpoint(Checkpoint{"compact", "{}", state, {}, 0.0});
  char pattern[16];
  std::memcpy(pattern, &state.sphere->contactDamping, 8);
  std::memcpy(pattern + 8, &state.sphere->velocityAtForces, 8);
  const size_t at = v2.find(std::string(pattern, 16));
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(v2.find(std::string(pattern, 16), at + 1), std::string::npos);
  // Drop the membrane's two fields, and version 3's wall time (the 8 bytes before the checksum).
  const std::string v1 = asVersion(v2.substr(0, at) + v2.substr(at + 16, v2.size() - 16 - at - 16), 1);

  const Checkpoint read = decodeCheckpoint(v1, "v1.bin");
  ASSERT_TRUE(read.simulation.sphere.has_value());
  EXPECT_EQ(read.simulation.sphere->contactDamping, 0.0);
  EXPECT_EQ(read.simulation.sphere->velocityAtForces, state.sphere->radialVelocity);
  EXPECT_EQ(read.simulation.sphere->radius, state.sphere->radius);
  EXPECT_EQ(read.simulation.sphere->outwardForce, state.sphere->outwardForce);
  EXPECT_EQ(read.simulation.step, state.step);
  EXPECT_EQ(read.simulation.grainContacts.size(), state.grainContacts.size());
  // The same bytes still marked version 2 are refused (the checksum is right, the layout not).
  EXPECT_THROW(decodeCheckpoint(asVersion(v1.substr(0, v1.size() - 8), 2), "v1.bin"), InputError);
}

TEST(Checkpoint, WallTimeOfTheEarlierLegsSurvives) {
  Simulation sim;
  setUpSimulation(pour(), sim);
  sim.initialize();
  const Checkpoint r = decodeCheckpoint(encodeCheckpoint(Checkpoint{"compact", "{}", sim.restartState(), {}, 1234.5}), "memory");
  EXPECT_EQ(r.wallSeconds, 1234.5);
}

// Version 2 files end with the stop criterion's reason: they read with a wall time of 0 and
// every other field as written.
TEST(Checkpoint, VersionTwoFilesReadWithoutTheWallTime) {
  Simulation sim;
  setUpSimulation(compaction(), sim);
  sim.initialize();
  for (int n = 0; n < 200; ++n) sim.step();
  const Checkpoint saved{"compact", "{\"np\": 60}", sim.restartState(), {{{100, 1.5}}, 0.25, "energy"}, 99.0};
  const std::string v3 = encodeCheckpoint(saved);
  const std::string v2 = asVersion(v3.substr(0, v3.size() - 16), 2);  // without the wall time
  const Checkpoint read = decodeCheckpoint(v2, "v2.bin");
  EXPECT_EQ(read.wallSeconds, 0.0);
  EXPECT_EQ(read.stop.reason, "energy");
  EXPECT_EQ(read.stop.elasticChange, 0.25);
  EXPECT_EQ(read.options, saved.options);
  EXPECT_EQ(read.simulation.step, saved.simulation.step);
  EXPECT_EQ(read.simulation.sphere->velocityAtForces, saved.simulation.sphere->velocityAtForces);
  // The same bytes marked version 3 are refused: the wall time is missing.
  EXPECT_THROW(decodeCheckpoint(asVersion(v2.substr(0, v2.size() - 8), 3), "v2.bin"), InputError);
}
