// Rockable configuration files: a hand-written conf and shape library (after the files of
// richefeu/rockable's examples, e.g. examples/helloworld) read into an rdem case; the export
// read back to the same grains bit for bit; one test per kind of bad input, each checking the
// file, the line and the key the error names.
#include <gtest/gtest.h>

#include "support/mixed_shapes.hpp"
#include "support/rockable_library.hpp"
#include "support/scratch_directory.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "io/input_error.hpp"
#include "io/rockable/rockable_conf.hpp"
#include "io/rockable/rockable_export.hpp"
#include "io/rockable/rockable_import.hpp"
#include "io/shape_input.hpp"
#include "simulation/setup.hpp"

using namespace rdem;
namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// A rod (segment of length 0.2, R = 0.05), a ball (R = 0.1) and a ground plate (the y = 0
// plane, R = 0.01), in their principal frames; and a cube left to Rockable's Monte Carlo
// integration (preCompDone n).
const std::string kLibrary = std::string(rdem::support::kRockableLibrary) + R"(<
name Cube
radius 0.01
preCompDone n
nv 8
0 0 0
0.1 0 0
0.1 0.1 0
0 0.1 0
0 0 0.1
0.1 0 0.1
0.1 0.1 0.1
0 0.1 0.1
ne 0
nf 6
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 2 3 7 6
4 1 2 6 5
4 0 4 7 3
>
)";

// Line k of the conf is conf()[k - 1].
std::vector<std::string> conf() {
  return {
      "Rockable 21-08-2022",                                                                                  // 1
      "# a ground plate, a rod and a ball",                                                                   // 2
      "t 0.5",                                                                                                // 3
      "tmax 1.5",                                                                                             // 4
      "dt 1e-5",                                                                                              // 5
      "interVerlet 0.01",                                                                                     // 6
      "interConf 0.1",                                                                                        // 7
      "DVerlet 0.02",                                                                                         // 8
      "dVerlet 0.01",                                                                                         // 9
      "density 0 2700",                                                                                       // 10
      "density 1 2700",                                                                                       // 11
      "forceLaw Default",                                                                                     // 12
      "knContact 0 1 1e6",                                                                                    // 13
      "en2Contact 0 1 0.25",                                                                                  // 14
      "ktContact 0 1 2e5",                                                                                    // 15
      "muContact 0 1 0.4",                                                                                    // 16
      "knContact 1 1 1e6",                                                                                    // 17
      "en2Contact 1 1 0.25",                                                                                  // 18
      "ktContact 1 1 2e5",                                                                                    // 19
      "muContact 1 1 0.4",                                                                                    // 20
      "krContact 1 1 1e7",                                                                                    // 21
      "murContact 1 1 0",                                                                                     // 22
      "gravity 0 -9.81 0",                                                                                    // 23
      "nDriven 1",                                                                                            // 24
      "shapeFile lib.shp",                                                                                    // 25
      "Particles 4",                                                                                          // 26
      "#name group cluster homothety pos vel acc Q vrot arot",                                                // 27
      "Ground 0 0 1  0 0 0  0 0 0  0 0 0  1 0 0 0  0 0 0  0 0 0",                                             // 28
      "Rod 1 0 1  0 0.5 0  1 2 3  0 -9.81 0  0.7071067811865476 0 0 0.7071067811865476  0.1 0.2 0.3  0 0 0",  // 29
      "!Ball 1 0 1  9 9 9  0 0 0  0 0 0  1 0 0 0  0 0 0  0 0 0",        // 30: disabled, counts in N
      "Ball 1 5 1  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0",  // 31
      "Interactions 1",                                                 // 32
      "1 2 0 0 0  1 0 0  -0.001  0 0 0  0 0 0  10  0 0 0  0 0 0  100",  // 33
      "Interfaces 0",                                                   // 34
  };
}

std::vector<std::string> replaced(std::vector<std::string> lines, int line, const std::string& text) {
  lines.at(line - 1) = text;
  return lines;
}
std::vector<std::string> removed(std::vector<std::string> lines, int line) {
  lines.erase(lines.begin() + (line - 1));
  return lines;
}
std::vector<std::string> inserted(std::vector<std::string> lines, int before, const std::string& text) {
  lines.insert(lines.begin() + (before - 1), text);
  return lines;
}

using support::mentions;

class RockableConfReader : public support::ScratchDirectoryTest {
 protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    library_ = write(kLibrary, "lib.shp");
  }
  RockableImport read(const std::vector<std::string>& lines) const {
    return readRockableConf(write(join(lines), "conf0"));
  }

  /// Reading must fail with an InputError naming this file ("conf0" or another file of the
  /// scratch folder), line and key.
  void expectError(const std::vector<std::string>& lines, int line, const std::string& key,
                   const std::string& file = "conf0") const {
    const std::string path = write(join(lines), "conf0");
    const std::string named = (dir_ / file).string();
    try {
      readRockableConf(path);
      ADD_FAILURE() << "no error for:\n" << join(lines);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), named) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      const std::string what = e.what();
      EXPECT_NE(what.find(named + (line > 0 ? ":" + std::to_string(line) : std::string(":"))), std::string::npos)
          << what;
      EXPECT_NE(what.find("key '" + key + "'"), std::string::npos) << what;
    }
  }
  std::string library_;
};

}  // namespace

TEST_F(RockableConfReader, HeaderKeysAndParticlesMapToTheCase) {
  const RockableImport imported = read(conf());
  const CaseDescription& c = imported.description;
  EXPECT_EQ(c.startTime, 0.5);
  EXPECT_EQ(c.duration, 1.5 - 0.5);
  EXPECT_EQ(c.timeStep, 1e-5);
  EXPECT_EQ(c.startStep, 50000);
  EXPECT_EQ(c.gravity, Vec3(0, -9.81, 0));
  EXPECT_EQ(c.density, 2700.0);
  const auto& law = std::get<LinearSpringDashpot>(c.law);
  EXPECT_EQ(law.normalStiffness, 1e6);
  EXPECT_EQ(law.restitution, 0.5);  // en2Contact 0.25 is e_n squared
  EXPECT_EQ(law.tangentialStiffness, 2e5);
  EXPECT_EQ(law.friction, 0.4);

  // Ground is driven (nDriven 1): a wall. The disabled line and the comment line are skipped.
  ASSERT_EQ(c.grains.size(), 2u);
  ASSERT_EQ(c.shapes.size(), 2u);
  EXPECT_EQ(c.shapes[c.grains[0].shape].name, "Rod");
  EXPECT_EQ(c.shapes[c.grains[1].shape].name, "Ball");
  EXPECT_EQ(c.grains[0].position, Vec3(0, 0.5, 0));
  EXPECT_EQ(c.grains[0].velocity, Vec3(1, 2, 3));
  EXPECT_EQ(c.grains[0].angularVelocity, Vec3(0.1, 0.2, 0.3));  // world frame, as Rockable's vrot
  EXPECT_EQ(c.grains[1].position, Vec3(0.5, 0.3, 0.1));
  EXPECT_EQ(c.grains[1].angularVelocity, Vec3(0, 0, 4));

  // The plate's surface on the grains' side: its plane y = 0 plus its radius.
  const std::vector<Wall> walls = boundariesOfType<Wall>(c.boundaries);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_EQ(walls[0].normal, Vec3(0, 1, 0));
  EXPECT_EQ(walls[0].point.y(), 0.01);
  EXPECT_EQ(walls[0].velocity, Vec3::Zero());

  EXPECT_TRUE(mentions(imported.warnings, "interVerlet (line 6)"));
  EXPECT_TRUE(mentions(imported.warnings, "dVerlet (line 9)"));
  EXPECT_TRUE(mentions(imported.warnings, "cluster"));
  EXPECT_TRUE(mentions(imported.warnings, "1 contact histories are not carried over"));
  EXPECT_TRUE(mentions(imported.warnings, "infinite wall"));
}

TEST_F(RockableConfReader, QuaternionIsScalarFirstAndMapsTheShapeFrameToTheWorld) {
  // Q = (cos 45°, 0, 0, sin 45°): a quarter turn about z, so the rod's axis x becomes y.
  const CaseDescription c = read(conf()).description;
  const Quat& q = c.grains[0].orientation;
  EXPECT_EQ(q.w(), 0.7071067811865476);
  EXPECT_EQ(q.x(), 0.0);
  EXPECT_EQ(q.y(), 0.0);
  EXPECT_EQ(q.z(), 0.7071067811865476);
  const Shape& rod = c.shapes[c.grains[0].shape];
  const Vec3 tip = c.grains[0].position + q * rod.vertices[1];  // Rockable's Particle::GlobVertex
  // |q|^2 = 1 to 2 eps: the rotated half length 0.1 is off by 0.1 (2 eps) plus the rounding
  // of its products (another 2 eps), so tip = (0, 0.6, 0) to 0.1 x 4 eps and a few ulps of 0.6.
  EXPECT_NEAR(tip.x(), 0.0, 0.1 * 4 * std::numeric_limits<double>::epsilon());
  EXPECT_NEAR(tip.y(), 0.6, 4 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(tip.z(), 0.0);
}

TEST_F(RockableConfReader, DampingEqualsRockables) {
  // Rockable (AddOrRemoveInteractions): logen = log(en2)/2, rate = -logen / sqrt(logen^2 + pi^2).
  // rdem's eq. 2 with en = sqrt(en2) gives the same ratio up to the rounding of log and sqrt
  // (a few ulps; 8 allowed).
  for (const char* en2 : {"0.02", "0.25", "0.81"}) {
    const CaseDescription c = read(replaced(replaced(conf(), 14, std::string("en2Contact 0 1 ") + en2), 18,
                                            std::string("en2Contact 1 1 ") + en2))
                                  .description;
    const double logen = 0.5 * std::log(std::stod(en2));
    const double rockable = -logen / std::sqrt(logen * logen + kPi * kPi);
    EXPECT_NEAR(std::get<LinearSpringDashpot>(c.law).dampingRatio(), rockable,
                8 * std::numeric_limits<double>::epsilon() * rockable)
        << en2;
  }
  // en2ContactFromViscRate sets en2 = exp(-rate pi / sqrt(1 - rate^2)), the e_n of that damping
  // ratio rather than its square, so Rockable then damps with a smaller ratio (0.155 for 0.3):
  // rdem does as Rockable does.
  const CaseDescription c =
      read(replaced(replaced(conf(), 14, "en2ContactFromViscRate 0 1 0.3"), 18, "en2ContactFromViscRate 1 1 0.3"))
          .description;
  const double en2 = std::exp(-0.3 * kPi / std::sqrt(1.0 - 0.3 * 0.3));
  const double logen = 0.5 * std::log(en2);
  const double rockable = -logen / std::sqrt(logen * logen + kPi * kPi);
  EXPECT_NEAR(std::get<LinearSpringDashpot>(c.law).dampingRatio(), rockable,
              8 * std::numeric_limits<double>::epsilon() * rockable);
  EXPECT_LT(rockable, 0.2);
  // en2 >= 1: Rockable does not damp at all.
  const CaseDescription elastic =
      read(replaced(replaced(conf(), 14, "en2Contact 0 1 1"), 18, "en2Contact 1 1 1")).description;
  EXPECT_EQ(std::get<LinearSpringDashpot>(elastic.law).dampingRatio(), 0.0);
}

TEST_F(RockableConfReader, HomothetyScalesTheShapeAsRockableScalesTheMass) {
  const CaseDescription c =
      read(replaced(conf(), 31, "Ball 1 0 2  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0")).description;
  const Shape& ball = c.shapes[c.grains[1].shape];
  EXPECT_EQ(ball.name, "Ball@2");
  EXPECT_EQ(ball.radius, 0.2);
  const double h = 2.0, volume = 0.004188790204786391;
  EXPECT_EQ(ball.volume, h * h * h * volume);  // Rockable: mass = (h h h V) density
  EXPECT_EQ(ball.inertiaPerMass, (h * h) * Vec3(0.004, 0.004, 0.004));
}

TEST_F(RockableConfReader, RockableDefaultsWhenKeysAreAbsent) {
  // Without t, tmax, dt and gravity, Rockable runs from 0 to 1 with dt 1e-6 under (0, -9.81, 0).
  const RockableImport imported = read(removed(removed(removed(removed(conf(), 23), 5), 4), 3));
  EXPECT_EQ(imported.description.startTime, 0.0);
  EXPECT_EQ(imported.description.duration, 1.0);
  EXPECT_EQ(imported.description.timeStep, 1e-6);
  EXPECT_EQ(imported.description.gravity, Vec3(0, -9.81, 0));
  EXPECT_TRUE(mentions(imported.warnings, "key 'dt': not given"));
  EXPECT_TRUE(mentions(imported.warnings, "key 'gravity': not given"));
}

TEST_F(RockableConfReader, LastValueOfARepeatedKeyWinsAsInRockable) {
  const RockableImport imported = read(inserted(conf(), 32, "tmax 2.5"));
  EXPECT_EQ(imported.description.duration, 2.5 - 0.5);
  EXPECT_TRUE(mentions(imported.warnings, "given again (first on line 4)"));
}

TEST_F(RockableConfReader, DrivenPlateMovesAsTheDrivingSystemSays) {
  write("# the ground slides\nControl _x_Vel_ 0 0.5\nControl _z_Vel_ 0 -0.25\n", "drivingSystem.txt");
  const CaseDescription c = read(conf()).description;
  const std::vector<Wall> walls = boundariesOfType<Wall>(c.boundaries);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_EQ(walls[0].velocity, Vec3(0.5, 0, -0.25));
}

TEST_F(RockableConfReader, WhatTheNewestRockableWritesInEveryConfLoadsWithOneWarning) {
  // saveConf of the newest Rockable: parallel_mode always, the periodic cell's switch and
  // the barriers off (Rockable tests barrier > 0 and usePeriodicCell == 1), bond keys.
  std::vector<std::string> lines = conf();
  for (const char* line : {"parallel_mode DefaultParallelMode", "bondStiffnessPerInterface 1", "usePeriodicCell 0",
                           "numericalDampingCoeff 0", "VelocityBarrier 0", "AngularVelocityBarrier -1",
                           "VelocityBarrierExponent 1", "AngularVelocityBarrierExponent 1", "gcInnerBond 0 1 0.5",
                           "velocityBarrier 0", "SpringJoints 0", "SoftParticles 0"})
    lines = inserted(lines, 12, line);
  const RockableImport imported = read(lines);
  EXPECT_EQ(imported.description.grains.size(), 2u);
  int ignoredLines = 0;
  for (const std::string& w : imported.warnings)
    if (w.find("keys without effect") != std::string::npos) ++ignoredLines;
  EXPECT_EQ(ignoredLines, 1);  // one warning names them all
  EXPECT_TRUE(mentions(imported.warnings, "parallel_mode (line 23)"));
  EXPECT_TRUE(mentions(imported.warnings, "AngularVelocityBarrier (line 18)"));
}

TEST_F(RockableConfReader, EveryRefusedKeywordIsListedInOneError) {
  // Three keys that change the physics and one unknown word: one error, the first named as
  // its file, line and key, each of the others on its own line.
  std::vector<std::string> lines = conf();
  lines = inserted(lines, 12, "VelocityBarrier 0.5");
  lines = inserted(lines, 13, "h 1 0 0 0 1 0 0 0 1");
  lines = inserted(lines, 14, "frobnicate 3 4");
  lines = inserted(lines, 15, "Tempo NDCoeff linear 0 1 0 0.1");
  const std::string path = write(join(lines), "conf0");
  try {
    readRockableConf(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.key(), "VelocityBarrier");
    const std::string what = e.what();
    for (const std::string& expected :
         {path + ":13: key 'h'", path + ":14: key 'frobnicate'", path + ":15: key 'Tempo'"})
      EXPECT_NE(what.find("\n" + expected), std::string::npos) << expected << " in\n" << what;
  }
}

TEST_F(RockableConfReader, LooksLikeRockableByItsFirstWord) {
  EXPECT_TRUE(startsLikeRockableConf(write(join(conf()), "conf0")));
  EXPECT_FALSE(startsLikeRockableConf(write("[simulation]\nduration = 1\n", "case.toml")));
}

// ---- bad input: file, line and key ----

TEST_F(RockableConfReader, NotARockableFile) { expectError(replaced(conf(), 1, "Rockabl 21-08-2022"), 1, "Rockable"); }
TEST_F(RockableConfReader, UnknownKey) { expectError(inserted(conf(), 12, "frobnicate 3"), 12, "frobnicate"); }
TEST_F(RockableConfReader, BadNumber) { expectError(replaced(conf(), 5, "dt 1e-5x"), 5, "dt"); }
TEST_F(RockableConfReader, MissingValueAtTheEnd) { expectError({"Rockable 21-08-2022", "tmax"}, 2, "tmax"); }
TEST_F(RockableConfReader, BadNumberInAParticleLine) {
  expectError(replaced(conf(), 31, "Ball 1 5 1  0.5 0.3 zero  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0"), 31, "Particles");
}
TEST_F(RockableConfReader, ShortParticleLine) {
  // 21 values instead of 22: the next line's shape name is not a number.
  expectError(replaced(conf(), 29, "Rod 1 0 1  0 0.5 0  1 2 3  0 -9.81 0  1 0 0 0  0.1 0.2 0.3  0 0"), 29, "Particles");
}
TEST_F(RockableConfReader, MissingParticleLinesAtTheEnd) {
  std::vector<std::string> lines = conf();
  lines.resize(29);  // the file ends after Ground and Rod
  expectError(lines, 26, "Particles");
}
TEST_F(RockableConfReader, MissingParticleLinesBeforeTheNextKeyword) {
  expectError(replaced(conf(), 26, "Particles 5"), 26, "Particles");
}
TEST_F(RockableConfReader, MissingShapeInTheLibrary) {
  expectError(replaced(conf(), 31, "Cone 1 0 1  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0"), 31, "Particles");
}
TEST_F(RockableConfReader, MissingShapeFile) { expectError(removed(conf(), 25), 25, "shapeFile"); }
TEST_F(RockableConfReader, ShapeFileThatDoesNotExist) {
  expectError(replaced(conf(), 25, "shapeFile nope.shp"), 25, "shapeFile");
}
TEST_F(RockableConfReader, ShapeWithoutPrecomputedMassIsRefused) {
  // The library's block of Cube opens on line 44.
  expectError(replaced(conf(), 31, "Cube 1 0 1  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0"), 44, "preCompDone",
              "lib.shp");
}
TEST_F(RockableConfReader, OtherForceLaw) { expectError(replaced(conf(), 12, "forceLaw Avalanche"), 12, "forceLaw"); }
TEST_F(RockableConfReader, OtherIntegrator) {
  expectError(inserted(conf(), 12, "Integrator Beeman"), 12, "Integrator");
}
TEST_F(RockableConfReader, GroupsOfDifferentDensitiesBecomeMaterialsAndSharedShapesAreCopied) {
  // A second ball (line 30, enabled) in group 1 and the first ball in group 2 of density 2500:
  // groups 0 (the ground), 1 and 2 become three materials, the ball's shape one per group.
  std::vector<std::string> lines =
      replaced(conf(), 31, "Ball 2 5 1  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0");
  lines = replaced(lines, 30, "Ball 1 0 1  9 9 9  0 0 0  0 0 0  1 0 0 0  0 0 0  0 0 0");
  lines = inserted(lines, 12, "density 2 2500");
  for (const char* pair : {"0 2", "1 2"})
    for (const char* line : {"knContact %s 1e6", "en2Contact %s 0.25", "ktContact %s 2e5", "muContact %s 0.4"}) {
      std::string text = line;
      text.replace(text.find("%s"), 2, pair);
      lines = inserted(lines, 14, text);
    }
  const CaseDescription c = read(lines).description;
  ASSERT_EQ(c.materialNames, (std::vector<std::string>{"group 0", "group 1", "group 2"}));
  ASSERT_EQ(c.moreMaterials.size(), 2u);
  EXPECT_EQ(c.moreMaterials[0].density, 2700.0);
  EXPECT_EQ(c.moreMaterials[1].density, 2500.0);
  EXPECT_EQ(c.boundaryMaterial, std::vector<int>{0});  // the ground plate
  ASSERT_EQ(c.grains.size(), 3u);                      // rod, ball of group 1, ball of group 2
  const Shape& ball1 = c.shapes[c.grains[1].shape];
  const Shape& ball2 = c.shapes[c.grains[2].shape];
  EXPECT_EQ(ball1.name, "Ball");
  EXPECT_EQ(ball2.name, "Ball@group 2");
  EXPECT_EQ(ball2.volume, ball1.volume);
  EXPECT_EQ(c.shapeMaterial[c.grains[1].shape], 1);
  EXPECT_EQ(c.shapeMaterial[c.grains[2].shape], 2);
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  EXPECT_EQ(sim.shapeDensity(c.grains[2].shape), 2500.0);
  EXPECT_EQ(sim.grains().mass[2], 2500.0 * ball2.volume);
}
TEST_F(RockableConfReader, DensityAfterParticles) {
  expectError(inserted(conf(), 32, "density 1 2500"), 32, "density");
}
TEST_F(RockableConfReader, NoDensityForTheGrains) { expectError(removed(conf(), 11), 28, "density"); }
TEST_F(RockableConfReader, GroupPairsWithDifferentStiffnessBecomeMaterialPairs) {
  // Groups 1 1 at 2e6, the ground's groups 0 1 at 1e6: two materials and the pair's law.
  const CaseDescription c = read(replaced(conf(), 17, "knContact 1 1 2e6")).description;
  ASSERT_EQ(c.materialNames.size(), 2u);
  EXPECT_EQ(std::get<LinearSpringDashpot>(c.moreMaterials.at(0).law).normalStiffness, 2e6);
  ASSERT_EQ(c.materialPairs.size(), 1u);
  EXPECT_EQ(std::get<LinearSpringDashpot>(c.materialPairs[0].law).normalStiffness, 1e6);
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  ASSERT_EQ(sim.materials().count, 2);
  EXPECT_EQ(std::get<LinearSpringDashpot>(sim.materials().pairLaws[0 * 2 + 1]).normalStiffness, 1e6);
  EXPECT_EQ(std::get<LinearSpringDashpot>(sim.materials().pairLaws[1 * 2 + 1]).normalStiffness, 2e6);
}
TEST_F(RockableConfReader, ATouchingGroupPairWithoutParameters) {
  // Ball in group 2: groups 0 2 and 1 2 can touch and have no knContact.
  expectError(replaced(replaced(conf(), 10, "density 2 2500"), 31,
                       "Ball 2 5 1  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0"),
              26, "knContact");
}
TEST_F(RockableConfReader, NoRestitution) {
  // Rockable would damp critically (en2 = 0): not representable.
  expectError(removed(removed(conf(), 18), 14), 24, "en2Contact");
}
TEST_F(RockableConfReader, ResistantMomentOnSomeGroupPairsOnly) {
  // Groups 1 1 get a moment, the ground-rod pair 0 1 none: rdem has one for every contact.
  expectError(replaced(conf(), 22, "murContact 1 1 0.01"), 22, "murContact");
}
TEST_F(RockableConfReader, ResistantMomentBecomesRollingAndTwistingSprings) {
  // krContact alone (line 21, murContact 0) has no effect in Rockable: no resistance.
  EXPECT_FALSE(read(conf()).description.rolling.active());
  std::vector<std::string> lines = replaced(conf(), 22, "murContact 1 1 0.01");
  lines = inserted(inserted(lines, 20, "krContact 0 1 1e7"), 21, "murContact 0 1 0.01");
  const RollingResistance r = read(lines).description.rolling;
  for (const AngularSpringLaw* spring : {&r.rolling, &r.twisting}) {
    EXPECT_EQ(spring->stiffness, 1e7);
    EXPECT_EQ(spring->frictionLength, 0.01);
    EXPECT_EQ(spring->friction, 0.0);
    EXPECT_EQ(spring->damping, 0.0);  // Rockable's moment has no damper
  }
}
TEST_F(RockableConfReader, NumericalDamping) {
  expectError(inserted(conf(), 12, "numericalDampingCoeff 0.1"), 12, "numericalDampingCoeff");
}
TEST_F(RockableConfReader, Bonds) { expectError(replaced(conf(), 34, "Interfaces 2"), 34, "Interfaces"); }
TEST_F(RockableConfReader, TruncatedInteractions) {
  expectError(replaced(conf(), 33, "1 2 0 0 0  1 0 0"), 33, "Interactions");
}
TEST_F(RockableConfReader, InteractionsThatEndTheFileEarly) {
  std::vector<std::string> lines = conf();
  lines.resize(32);  // "Interactions 1" and nothing after it
  expectError(lines, 32, "Interactions");
}
TEST_F(RockableConfReader, DrivenBodyThatIsNotAPlate) {
  expectError(replaced(conf(), 28, "Ball 0 0 1  0 -1 0  0 0 0  0 0 0  1 0 0 0  0 0 0  0 0 0"), 28, "nDriven");
}
TEST_F(RockableConfReader, GrainsOnBothSidesOfADrivenPlate) {
  expectError(replaced(conf(), 31, "Ball 1 5 1  0.5 -0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0"), 28, "nDriven");
}
TEST_F(RockableConfReader, DrivenPlateWithAVelocityButNoControl) {
  expectError(replaced(conf(), 28, "Ground 0 0 1  0 0 0  1 0 0  0 0 0  1 0 0 0  0 0 0  0 0 0"), 28, "Particles");
}
TEST_F(RockableConfReader, DrivingSystemWithARotation) {
  write("Control _x_Vel_ 0 0.5\nControl _xrot_Vel_ 0 1\n", "drivingSystem.txt");
  expectError(conf(), 2, "Control", "drivingSystem.txt");
}
TEST_F(RockableConfReader, DrivingSystemOnAFreeGrain) {
  write("Control _y_Vel_ 1 0.5\n", "drivingSystem.txt");
  expectError(conf(), 1, "Control", "drivingSystem.txt");
}
TEST_F(RockableConfReader, HomothetyMustBePositive) {
  expectError(replaced(conf(), 31, "Ball 1 5 0  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0"), 31, "Particles");
}
TEST_F(RockableConfReader, NegativeGroup) {
  expectError(replaced(conf(), 31, "Ball -1 5 1  0.5 0.3 0.1  -1 0 0  0 0 0  1 0 0 0  0 0 4  0 0 0"), 31, "Particles");
}
TEST_F(RockableConfReader, TmaxBeforeT) { expectError(replaced(conf(), 4, "tmax 0.25"), 4, "tmax"); }

// ---- export ----

namespace {

class RockableConfWriter : public support::ScratchDirectoryTest {};

/// Hexapods, rounded cubes and plates poured above a floor, next to a moving wall, run for a
/// few steps so that contacts, rotations and forces are not trivial.
CaseDescription pouringCase() {
  CaseDescription c;
  c.shapes = support::hexapodPlateAndCube();
  c.duration = 0.1;
  c.gravity = Vec3(0, 0, -9.81);
  c.law = LinearSpringDashpot{1e4, 0.3, 3e3, 0.5};
  for (int k = 0; k < 3; ++k) {
    RandomInsertion in;
    in.shape = k;
    in.count = 4;
    in.region.boxMin = Vec3(-1.5, -1.5, 0.1);
    in.region.boxMax = Vec3(1.5, 1.5, 2.5);
    in.maxSpeed = 1.0;
    in.maxAngularSpeed = 2.0;
    c.insertions.push_back(in);
  }
  c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  c.boundaries.push_back(Wall{Vec3(-2.5, 0, 0), Vec3::UnitX(), Vec3(0.1, 0, 0.02)});
  c.sourceFile = "pouring.toml";
  return c;
}

}  // namespace

TEST_F(RockableConfWriter, RockableExportReadsBackToTheSameGrainsBitForBit) {
  const CaseDescription c = pouringCase();
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  for (int n = 0; n < 3000; ++n) sim.step();
  ASSERT_GT(sim.grainContacts().size() + sim.boundaryContacts().size(), 0u) << "make the test see contacts";

  const std::vector<std::string> files = writeRockableExport(dir_.string(), makeRockableExport(sim, c));
  ASSERT_EQ(files.size(), 3u);
  const RockableImport back = readRockableConf((dir_ / kRockableConfName).string());
  const CaseDescription& b = back.description;

  EXPECT_EQ(b.timeStep, sim.timeStep());
  EXPECT_EQ(b.startTime, sim.time());
  EXPECT_EQ(b.gravity, sim.gravity());
  EXPECT_EQ(b.density, sim.density());
  const auto& law = std::get<LinearSpringDashpot>(sim.forceLaw());
  const auto& lawBack = std::get<LinearSpringDashpot>(b.law);
  EXPECT_EQ(lawBack.normalStiffness, law.normalStiffness);
  EXPECT_EQ(lawBack.restitution, law.restitution);  // sqrt(fl(en^2)) == en in binary floating point
  EXPECT_EQ(lawBack.tangentialStiffness, law.tangentialStiffness);
  EXPECT_EQ(lawBack.friction, law.friction);

  const GrainSet& g = sim.grains();
  ASSERT_EQ(static_cast<int>(b.grains.size()), g.size());
  for (int k = 0; k < g.size(); ++k) {
    const GrainPlacement& p = b.grains[k];
    const Shape& s = b.shapes[p.shape];
    const Shape& original = sim.shapes()[g.shape[k]];
    EXPECT_EQ(s.name, original.name);
    EXPECT_EQ(p.position, g.position[k]);
    EXPECT_EQ(p.velocity, g.velocity[k]);
    EXPECT_EQ(p.angularVelocity, g.angularVelocity[k]);
    EXPECT_EQ(p.orientation.coeffs(), g.orientation[k].coeffs());
    EXPECT_EQ(s.radius, original.radius);
    EXPECT_EQ(s.volume, original.volume);
    EXPECT_EQ(s.inertiaPerMass, original.inertiaPerMass);
    EXPECT_EQ(s.solid, original.solid);
    ASSERT_EQ(s.vertexCount(), original.vertexCount());
    for (int v = 0; v < s.vertexCount(); ++v) EXPECT_EQ(s.vertices[v], original.vertices[v]);
    EXPECT_EQ(s.edges, original.edges);
  }

  // Walls come back as the same planes; the normal goes through a rotation to the plate's
  // frame and back (error a few ulps), and the point is another point of the plane, whose
  // distance to the original plane is the plate radius re-added: rounding of size |x| eps.
  const std::vector<Wall> original = boundariesOfType<Wall>(sim.boundaries());
  const std::vector<Wall> returned = boundariesOfType<Wall>(b.boundaries);
  ASSERT_EQ(returned.size(), original.size());
  for (size_t w = 0; w < returned.size(); ++w) {
    const Wall& a = original[w];
    const Wall& r = returned[w];
    EXPECT_LT((r.normal - a.normal).norm(), 8 * std::numeric_limits<double>::epsilon());
    const double scale = std::max({1.0, a.point.norm(), r.point.norm()}) * 100.0;  // the plate reaches 100 grain sizes
    EXPECT_LT(std::abs((r.point - a.point).dot(a.normal)), 8 * std::numeric_limits<double>::epsilon() * scale);
    EXPECT_EQ(r.velocity, a.velocity);
  }
}

TEST_F(RockableConfWriter, ThePressureSphereIsDroppedAndSaid) {
  CaseDescription c = pouringCase();
  c.boundaries.clear();
  PressureSphere sphere;
  sphere.radius = 5.0;
  sphere.mass = 1.0;
  sphere.pressure = 1.0;
  c.boundaries.push_back(sphere);
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  const RockableExport e = makeRockableExport(sim, c);
  ASSERT_EQ(e.dropped.size(), 1u);
  EXPECT_NE(e.dropped[0].find("pressure-controlled sphere"), std::string::npos);
  EXPECT_NE(e.conf.find("# Not representable in Rockable, dropped: rdem's pressure-controlled sphere"),
            std::string::npos);
  EXPECT_NE(e.conf.find("nDriven 0\n"), std::string::npos);
}

TEST_F(RockableConfWriter, ShapeNamesThatAConfCannotHoldAreRefused) {
  CaseDescription c = pouringCase();
  c.shapes[0].name = "#hex";
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  EXPECT_THROW(makeRockableExport(sim, c), InputError);
}

TEST_F(RockableConfWriter, ARockableMomentWritesAndReadsBackOtherResistancesAndCohesionAreRefused) {
  CaseDescription c = pouringCase();
  AngularSpringLaw moment;  // the import's mapping of krContact, murContact
  moment.frictionLength = 0.002;
  moment.stiffness = 0.5;
  moment.damping = 0.0;
  c.rolling.rolling = c.rolling.twisting = moment;
  {
    Simulation sim;
    setUpSimulation(c, sim);
    sim.initialize();
    writeRockableExport(dir_.string(), makeRockableExport(sim, c));
    const RollingResistance back = readRockableConf((dir_ / kRockableConfName).string()).description.rolling;
    EXPECT_EQ(back.rolling.frictionLength, 0.002);
    EXPECT_EQ(back.twisting.stiffness, 0.5);
  }
  auto refused = [&](const CaseDescription& d, const std::string& key) {
    Simulation sim;
    setUpSimulation(d, sim);
    sim.initialize();
    try {
      makeRockableExport(sim, d);
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  CaseDescription damped = c;
  damped.rolling.rolling.damping = 0.3;
  refused(damped, "rolling_friction");
  CaseDescription rollingOnly = c;
  rollingOnly.rolling.twisting = AngularSpringLaw{};
  refused(rollingOnly, "rolling_friction");
  CaseDescription cohesive = pouringCase();
  cohesive.cohesion = Cohesion{0.01, 0.0};
  refused(cohesive, "cohesion");
}
