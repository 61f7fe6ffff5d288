// `rdem run` on hand-written Rockable confs gives exactly the result of the equivalent TOML
// case (a rod hit off-centre by a ball; a ball bouncing and sliding on a driven plate, which
// becomes a wall); a bad conf is refused with exit code 2 and nothing written; the Rockable
// output of `run --rockable` and `export-rockable` reads back.
#include <gtest/gtest.h>

#include "support/rockable_library.hpp"
#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/case_reader.hpp"
#include "io/rockable/rockable_import.hpp"
#include "io/text_tokens.hpp"

using rdem::support::Outcome;
using rdem::support::runRdem;
namespace fs = std::filesystem;

namespace {

const std::string kLibrary = rdem::support::kRockableLibrary;

// The rod spins about z while the ball comes at its tip, 0.05 off its axis: the contact
// turns and pushes both. Surfaces 0.05 apart at 2 m/s: contact after 25 ms, lasting about
// pi sqrt(m_eff / kn) = 6 ms.
const char* kCollisionConf = R"(Rockable 21-08-2022
t 0
tmax 0.05
dt 1e-5
density 0 2700
forceLaw Default
knContact 0 0 1e6
en2Contact 0 0 0.25
ktContact 0 0 2e5
muContact 0 0 0.4
gravity 0 0 0
shapeFile lib.shp
Particles 2
Rod 0 0 1   0 0 0     1 0 0    0 0 0   1 0 0 0   0 0 2   0 0 0
Ball 0 0 1  0.3 0.05 0  -1 0 0  0 0 0   1 0 0 0   0 0 0   0 0 0
)";

const char* kCollisionToml = R"([simulation]
duration = 0.05
time_step = 1e-5
gravity = [0.0, 0.0, 0.0]
contact_handover = "paper"

[material]
density = 2700.0
kn = 1e6
en = 0.5
kt = 2e5
mu = 0.4

[[shape]]
name = "Rod"
kind = "shp"
file = "lib.shp"

[[shape]]
name = "Ball"
kind = "shp"
file = "lib.shp"

[[grain]]
shape = "Rod"
position = [0.0, 0.0, 0.0]
velocity = [1.0, 0.0, 0.0]
angular_velocity = [0.0, 0.0, 2.0]

[[grain]]
shape = "Ball"
position = [0.3, 0.05, 0.0]
velocity = [-1.0, 0.0, 0.0]
)";

// The ball falls 0.09 onto the plate (0.135 s), sliding at 0.5 m/s with a spin: friction acts;
// it leaves at about 0.9 m/s, still rising at t = 0.2.
const char* kBounceConf = R"(Rockable 21-08-2022
t 0
tmax 0.2
dt 1e-4
density 0 2700
knContact 0 0 1e6
en2Contact 0 0 0.49
ktContact 0 0 2e5
muContact 0 0 0.3
gravity 0 -9.81 0
nDriven 1
shapeFile lib.shp
Particles 2
Ground 0 0 1  0 0 0    0 0 0    0 0 0  1 0 0 0  0 0 0  0 0 0
Ball 0 0 1    0 0.2 0  0.5 0 0  0 0 0  1 0 0 0  0 0 3  0 0 0
)";

// The plate's surface, y = 0.01, as a wall.
const char* kBounceToml = R"([simulation]
duration = 0.2
time_step = 1e-4
gravity = [0.0, -9.81, 0.0]

[material]
density = 2700.0
kn = 1e6
en = 0.7
kt = 2e5
mu = 0.3

[[shape]]
name = "Ball"
kind = "shp"
file = "lib.shp"

[[grain]]
shape = "Ball"
position = [0.0, 0.2, 0.0]
velocity = [0.5, 0.0, 0.0]
angular_velocity = [0.0, 0.0, 3.0]

[[wall]]
point = [0.0, 0.01, 0.0]
normal = [0.0, 1.0, 0.0]
)";

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The grains of a state file ([[grain]] tables, 17 significant digits), for exact comparison.
std::string grainSection(const std::string& state) {
  const size_t from = state.find("[[grain]]");
  const size_t to = state.find("[output]");
  EXPECT_NE(from, std::string::npos);
  return state.substr(from, to - from);
}

class RockableRun : public rdem::support::ScratchDirectoryTest {
 protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    write(kLibrary, "lib.shp");
  }
  /// Run `file` (in the scratch folder) into `out`; returns the final state's text.
  std::string run(const std::string& file, const std::string& out, const std::string& extra = "") {
    const Outcome o =
        runRdem("run " + (dir_ / file).string() + " --out " + (dir_ / out).string() + " --quiet " + extra);
    EXPECT_EQ(o.exitCode, 0) << o.stderrText;
    return readText(dir_ / out / "final_state.toml");
  }
};

}  // namespace

TEST_F(RockableRun, TwoGrainCollisionFromAConfEqualsTheTomlCase) {
  write(kCollisionConf, "conf0");
  write(kCollisionToml, "case.toml");
  const std::string fromConf = run("conf0", "out_conf");
  const std::string fromToml = run("case.toml", "out_toml");
  EXPECT_EQ(grainSection(fromConf), grainSection(fromToml));
  // Everything but the first line (which names no source) and [output] (where each run
  // wrote) is the same state.
  auto body = [](const std::string& s) { return s.substr(s.find('\n'), s.find("[output]") - s.find('\n')); };
  EXPECT_EQ(body(fromConf), body(fromToml));

  // They did collide: the ball (twice the rod's mass) lost most of its speed (a head-on hit
  // with e_n = 0.5 would leave it at rest), and the off-centre hit changed the rod's spin.
  const rdem::CaseDescription after = rdem::readCaseFile((dir_ / "out_conf" / "final_state.toml").string());
  ASSERT_EQ(after.grains.size(), 2u);
  EXPECT_GT(after.grains[1].velocity.x(), -0.5);
  EXPECT_NE(after.grains[0].angularVelocity.z(), 2.0);
}

/// The bounce conf with en2 = fl(0.7^2), whose square root is exactly 0.7 (binary64 with
/// rounding to nearest: sqrt(fl(x^2)) = x), as the TOML case's en.
static std::string bounceConf() {
  std::string text = kBounceConf;
  text.replace(text.find("0.49"), 4, rdem::shortestNumber(0.7 * 0.7));
  return text;
}

TEST_F(RockableRun, DrivenPlateIsTheWallOfTheTomlCase) {
  write(bounceConf(), "conf0");
  write(kBounceToml, "case.toml");
  const std::string fromConf = run("conf0", "out_conf");
  const std::string fromToml = run("case.toml", "out_toml");
  EXPECT_EQ(grainSection(fromConf), grainSection(fromToml));
  const rdem::CaseDescription after = rdem::readCaseFile((dir_ / "out_conf" / "final_state.toml").string());
  EXPECT_GT(after.grains[0].velocity.y(), 0.0) << "the ball should be on its way up after the bounce";
}

TEST_F(RockableRun, FinalStateInRockableFormatReadsBack) {
  write(kCollisionConf, "conf0");
  run("conf0", "out", "--rockable");
  const rdem::CaseDescription toml = rdem::readCaseFile((dir_ / "out" / "final_state.toml").string());
  const rdem::RockableImport rockable = rdem::readRockableConf((dir_ / "out" / "rockable" / "conf0").string());
  ASSERT_EQ(rockable.description.grains.size(), toml.grains.size());
  for (size_t k = 0; k < toml.grains.size(); ++k) {
    EXPECT_EQ(rockable.description.grains[k].position, toml.grains[k].position);
    EXPECT_EQ(rockable.description.grains[k].velocity, toml.grains[k].velocity);
    EXPECT_EQ(rockable.description.grains[k].angularVelocity, toml.grains[k].angularVelocity);
    // The TOML reader normalises quaternions: equal to round-off.
    EXPECT_LT(rockable.description.grains[k].orientation.angularDistance(toml.grains[k].orientation), 1e-15);
  }
  EXPECT_EQ(rockable.description.startTime, toml.startTime);
}

TEST_F(RockableRun, ExportedCaseRunsInRdem) {
  write(kBounceToml, "case.toml");
  const Outcome exported = runRdem("export-rockable " + (dir_ / "case.toml").string() + " --out " +
                                   (dir_ / "rockable").string() + " --quiet");
  ASSERT_EQ(exported.exitCode, 0) << exported.stderrText;
  for (const char* name : {"conf0", "shapes.shp", "drivingSystem.txt"})
    EXPECT_TRUE(fs::exists(dir_ / "rockable" / name));
  const Outcome o = runRdem("run " + (dir_ / "rockable" / "conf0").string() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_NE(o.stderrText.find("becomes an infinite wall"), std::string::npos) << o.stderrText;
  // --quiet: no warnings either.
  const Outcome quiet =
      runRdem("run " + (dir_ / "rockable" / "conf0").string() + " --out " + (dir_ / "out_quiet").string() + " --quiet");
  EXPECT_EQ(quiet.exitCode, 0) << quiet.stderrText;
  EXPECT_EQ(quiet.stderrText, "");
}

TEST_F(RockableRun, BadConfIsRefusedAndNothingIsWritten) {
  std::string text = kCollisionConf;
  text.replace(text.find("gravity 0 0 0"), 13, "gravity 0 0 0\nhomothetyRange 0.5 2");
  write(text, "conf0");
  const Outcome o = runRdem("run " + (dir_ / "conf0").string() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.stderrText.find((dir_ / "conf0").string() + ":12"), std::string::npos) << o.stderrText;
  EXPECT_NE(o.stderrText.find("'homothetyRange'"), std::string::npos) << o.stderrText;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(RockableRun, ExplicitFormatRefusesATomlFileAsAConf) {
  write(kCollisionToml, "case.toml");
  const Outcome o =
      runRdem("run " + (dir_ / "case.toml").string() + " --format rockable --out " + (dir_ / "out").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.stderrText.find("case.toml:1"), std::string::npos) << o.stderrText;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}
