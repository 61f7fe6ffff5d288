// Checkpoints: a run saved at step K, encoded, decoded and restored into a freshly set-up
// simulation goes on bit for bit as the run that never stopped (also on another thread
// count, since results do not depend on it); a damaged or truncated file is refused.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/checkpoint.hpp"
#include "io/input_error.hpp"
#include "io/shape_input.hpp"
#include "simulation/compaction_case.hpp"
#include "simulation/setup.hpp"
#include "support/frictional_pour.hpp"
#include "support/hexapod_compaction.hpp"
#include "support/resume_check.hpp"

using namespace rdem;

namespace {

/// Frictional pentagons poured on a floor: tangential springs, walls, grain-grain contacts.
CaseDescription pour() { return support::frictionalPentagonPour(5); }

/// Frictional hexapods squeezed by the pressure sphere (eq. 6).
CaseDescription compaction() { return support::hexapodCompaction(2, 0.3); }

}  // namespace

TEST(Checkpoint, PourResumedGoesOnBitForBit) { support::expectResumeIsExact(pour(), 3000, 2000, 1); }

TEST(Checkpoint, CompactionResumedOnTwoThreadsGoesOnBitForBit) {
  support::expectResumeIsExact(compaction(), 2000, 2000, 2);
}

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

// Files that rdem wrote before version 4 (the binary of commit 04fa69e, tests/io/data/):
// checkpoint_v3_compaction.bin, `rdem compact --shape hexapod --alpha 2 --np 60 --mu 0.3
// --seed 2 --max-steps 300 --checkpoint-every 300` (the membrane, at step 300), and
// checkpoint_v3_walls.bin, `rdem run checkpoint_v3_walls_case.toml --max-steps 8000
// --checkpoint-every 8000` (six cubes on a floor, a second wall moving at 0.01 along x).
namespace {

const std::string kData = std::string(RDEM_SOURCE_DIR) + "/tests/io/data/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

// Version 3 held the walls, then an optional sphere; version 4 reads them, in that order,
// as its one list of boundaries, and both old vertex-boundary contact types as one.
TEST(Checkpoint, VersionThreeFilesReadTheirWallsThenTheirSphereAsTheBoundaries) {
  const Checkpoint walls = readCheckpoint(kData + "checkpoint_v3_walls.bin");
  const RestartState& w = walls.simulation;
  ASSERT_EQ(w.boundaries.size(), 2u);
  const Wall& floor = std::get<Wall>(w.boundaries[0]);
  const Wall& pusher = std::get<Wall>(w.boundaries[1]);
  EXPECT_EQ(floor.normal, Vec3::UnitZ());
  EXPECT_EQ(pusher.normal, Vec3::UnitX());
  EXPECT_EQ(pusher.velocity, Vec3(0.01, 0, 0));
  // The wall moved from x = -0.03 at 0.01 for the run's time: 8 000 additions of v dt to a
  // coordinate of size 0.03, each rounded by at most half an ulp of 0.03 (3.5e-18), so
  // 2.8e-14 at most; the time's own 8 000 additions add 0.01 x 8 000 x half an ulp of 0.1.
  ASSERT_EQ(w.step, 8000);
  const double halfUlp003 = 0.5 * (std::nextafter(0.03, 1.0) - 0.03),
               halfUlp01 = 0.5 * (std::nextafter(0.1, 1.0) - 0.1);
  EXPECT_NEAR(pusher.point.x(), -0.03 + 0.01 * w.time, 8000 * (halfUlp003 + 0.01 * halfUlp01));
  ASSERT_GT(w.boundaryContacts.size(), 0u);
  for (const Contact& c : w.boundaryContacts) {
    EXPECT_EQ(c.geometry.type, ContactType::VertexBoundary);
    EXPECT_TRUE(c.j == 0 || c.j == 1) << c.j;
  }

  const Checkpoint compaction = readCheckpoint(kData + "checkpoint_v3_compaction.bin");
  const RestartState& c = compaction.simulation;
  EXPECT_EQ(compaction.command, "compact");
  EXPECT_EQ(c.step, 300);
  ASSERT_EQ(c.boundaries.size(), 1u);
  const PressureSphere& sphere = std::get<PressureSphere>(c.boundaries[0]);
  EXPECT_GT(sphere.radius, 0.0);
  EXPECT_GT(sphere.pressure, 0.0);
  ASSERT_GT(c.boundaryContacts.size(), 0u);
  for (const Contact& k : c.boundaryContacts) {
    EXPECT_EQ(k.geometry.type, ContactType::VertexBoundary);  // VertexSphere (7) in version 3
    EXPECT_EQ(k.j, 0);
  }
  EXPECT_GT(compaction.wallSeconds, 0.0);
}

// Version 2 files end with the stop criterion's reason: they read with a wall time of 0 and
// every other field as written.
TEST(Checkpoint, VersionTwoFilesReadWithoutTheWallTime) {
  const std::string v3 = slurp(kData + "checkpoint_v3_compaction.bin");
  const Checkpoint saved = decodeCheckpoint(v3, "v3.bin");
  const std::string v2 = asVersion(v3.substr(0, v3.size() - 16), 2);  // without the wall time
  const Checkpoint read = decodeCheckpoint(v2, "v2.bin");
  EXPECT_EQ(read.wallSeconds, 0.0);
  EXPECT_EQ(read.stop.reason, saved.stop.reason);
  EXPECT_EQ(read.stop.samples, saved.stop.samples);
  EXPECT_EQ(read.options, saved.options);
  EXPECT_EQ(read.simulation.step, saved.simulation.step);
  EXPECT_EQ(std::get<PressureSphere>(read.simulation.boundaries[0]).velocityAtForces,
            std::get<PressureSphere>(saved.simulation.boundaries[0]).velocityAtForces);
  // The same bytes marked version 3 are refused: the wall time is missing.
  EXPECT_THROW(decodeCheckpoint(asVersion(v2.substr(0, v2.size() - 8), 3), "v2.bin"), InputError);
}

// Version 1 files (written before the membrane's implicit half kick) have no contact
// damping and no R' of the forces after the membrane's six doubles. Built from the version 3
// file by dropping those 16 bytes and the wall time: it reads with damping 0 and R' of the
// forces = R', and every other field as written.
TEST(Checkpoint, VersionOneFilesReadWithoutTheMembraneDampingFields) {
  const std::string v3 = slurp(kData + "checkpoint_v3_compaction.bin");
  const Checkpoint saved = decodeCheckpoint(v3, "v3.bin");
  const PressureSphere& sphere = std::get<PressureSphere>(saved.simulation.boundaries[0]);
  char pattern[16];
  std::memcpy(pattern, &sphere.contactDamping, 8);
  std::memcpy(pattern + 8, &sphere.velocityAtForces, 8);
  const size_t at = v3.find(std::string(pattern, 16));
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(v3.find(std::string(pattern, 16), at + 1), std::string::npos);
  // Drop the membrane's two fields, and version 3's wall time (the 8 bytes before the checksum).
  const std::string v1 = asVersion(v3.substr(0, at) + v3.substr(at + 16, v3.size() - 16 - at - 16), 1);

  const Checkpoint read = decodeCheckpoint(v1, "v1.bin");
  const PressureSphere& back = std::get<PressureSphere>(read.simulation.boundaries.at(0));
  EXPECT_EQ(back.contactDamping, 0.0);
  EXPECT_EQ(back.velocityAtForces, sphere.radialVelocity);
  EXPECT_EQ(back.radius, sphere.radius);
  EXPECT_EQ(back.outwardForce, sphere.outwardForce);
  EXPECT_EQ(read.simulation.step, saved.simulation.step);
  EXPECT_EQ(read.simulation.grainContacts.size(), saved.simulation.grainContacts.size());
  // The same bytes still marked version 2 are refused (the checksum is right, the layout not).
  EXPECT_THROW(decodeCheckpoint(asVersion(v1.substr(0, v1.size() - 8), 2), "v1.bin"), InputError);
}

TEST(Checkpoint, WallTimeOfTheEarlierLegsSurvives) {
  Simulation sim;
  setUpSimulation(pour(), sim);
  sim.initialize();
  const Checkpoint r =
      decodeCheckpoint(encodeCheckpoint(Checkpoint{"compact", "{}", sim.restartState(), {}, 1234.5}), "memory");
  EXPECT_EQ(r.wallSeconds, 1234.5);
}

// A checkpoint whose checksum is right but whose content does not fit the case (a contact
// naming a grain or a feature that does not exist, a time step that is not a number) is
// refused on restore, before anything is dereferenced.
TEST(Checkpoint, RestoreRefusesIndicesAndValuesThatDoNotFit) {
  Simulation sim;
  setUpSimulation(pour(), sim);
  sim.initialize();
  while (sim.grainContacts().size() == 0 || sim.boundaryContacts().size() == 0) sim.step();
  const RestartState good = sim.restartState();
  CaseDescription bare = pour();
  bare.insertions.clear();
  const auto refused = [&](RestartState s, const std::string& why) {
    Simulation other;
    setUpSimulation(bare, other);
    try {
      other.restore(s);
      ADD_FAILURE() << "restored: " << why;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  RestartState s = good;
  s.grainContacts[0].j = 99999;
  refused(s, "grain contact 0");
  s = good;
  s.grainContacts[0].geometry.featureJ = 1000;
  refused(s, "grain contact 0");
  s = good;
  s.boundaryContacts[0].j = 7;
  refused(s, "boundary contact 0");
  s = good;
  s.timeStep = std::nan("");
  refused(s, "time step");
  s = good;
  s.grains.orientation[3].coeffs() *= 2.0;
  refused(s, "grain 3");
  s = good;
  s.grainContactGroups.back() += 1;
  refused(s, "contact groups");
  Simulation fine;
  setUpSimulation(bare, fine);
  EXPECT_NO_THROW(fine.restore(good));
}

// Version 6 archives the periodic cell's normal-stress control after its earlier fields; a
// version 5 file (built from a current encoding by dropping those two doubles) reads with the
// control off and every other field as written.
TEST(Checkpoint, VersionFiveFilesReadAPeriodicCellWithoutItsNormalStressControl) {
  Simulation sim;
  sim.setForceLaw(LinearSpringDashpot{});
  ShapeSpec ball;
  ball.kind = "sphere";
  ball.radius = 0.5;
  const int sphere = sim.addShape(makePreparedShape(ball));
  PeriodicCell cell;
  cell.lattice.periodic = {true, true, true};
  cell.lattice.size = Vec3(4.0, 5.0, 6.0);
  cell.lattice.shearRate = 0.25;
  sim.addBoundary(cell);
  sim.addGrain(sphere, Vec3(1.0, 1.0, 1.0), Quat::Identity());
  sim.initialize();
  const std::string bytes = encodeCheckpoint(Checkpoint{"run", "{}", sim.restartState(), {}});
  // Without the checksum and the (empty) phase of version 7: a string's 8-byte length.
  std::string body = bytes.substr(0, bytes.size() - 8 - 8);
  const std::string name = PeriodicCell::name;
  const size_t fields = archivedFields(Boundary(PeriodicCell{})).size();  // doubles, the new two last
  const size_t at = body.find(name);
  ASSERT_NE(at, std::string::npos);
  body.erase(at + name.size() + (fields - 2) * sizeof(double), 2 * sizeof(double));
  const Checkpoint read = decodeCheckpoint(asVersion(body, 5), "v5.bin");
  const PeriodicCell& back = std::get<PeriodicCell>(read.simulation.boundaries[0]);
  EXPECT_EQ(back.normalStress, 0.0);
  EXPECT_EQ(back.lattice.size, cell.lattice.size);
  EXPECT_EQ(back.lattice.shearRate, 0.25);
  EXPECT_EQ(read.simulation.grains.position, sim.grains().position);
  // The same bytes marked version 6 are refused: the control's fields are missing.
  EXPECT_THROW(decodeCheckpoint(asVersion(body, 6), "v5.bin"), InputError);
}

// Version 7 keeps the phase of a command of several phases (a compaction's soft-phase record,
// run/compaction_run.cpp) as its last field; a version 6 file is the same bytes without it,
// and reads as the first phase.
TEST(Checkpoint, ThePhaseRoundTripsAndVersionSixFilesReadWithoutOne) {
  Simulation sim;
  sim.setForceLaw(LinearSpringDashpot{});
  ShapeSpec ball;
  ball.kind = "sphere";
  ball.radius = 0.5;
  sim.addGrain(sim.addShape(makePreparedShape(ball)), Vec3(1.0, 1.0, 1.0), Quat::Identity());
  sim.initialize();
  Checkpoint saved{"compact", "{}", sim.restartState(), {}};
  saved.phase = R"({"stiffened":true,"Zc_soft":12.5})";
  const std::string bytes = encodeCheckpoint(saved);
  EXPECT_EQ(decodeCheckpoint(bytes, "v7.bin").phase, saved.phase);
  saved.phase.clear();
  const std::string firstPhase = encodeCheckpoint(saved);
  const Checkpoint v6 = decodeCheckpoint(asVersion(firstPhase.substr(0, firstPhase.size() - 8 - 8), 6), "v6.bin");
  EXPECT_TRUE(v6.phase.empty());
  EXPECT_EQ(v6.simulation.grains.position, sim.grains().position);
  // A version 7 file without its phase is short: refused.
  EXPECT_THROW(decodeCheckpoint(asVersion(firstPhase.substr(0, firstPhase.size() - 8 - 8), 7), "v7.bin"), InputError);
}
