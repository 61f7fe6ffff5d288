// The VTK hooks of the rdem binary: `compact --vtk-every` and `run` ([output] vtk_every,
// --vtk-every) write frames at step 0, every N steps and at the end without changing the
// result; bad values are refused with exit code 2 naming the option or file:line and key;
// `rdem render` draws a compaction's state.toml to a PNG.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

namespace fs = std::filesystem;
using rdem::support::Outcome;
using rdem::support::runRdem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int dataSets(const fs::path& pvd) {
  const std::string text = readText(pvd);
  int n = 0;
  for (size_t at = text.find("<DataSet "); at != std::string::npos; at = text.find("<DataSet ", at + 1)) ++n;
  return n;
}

// The stop criterion is checked every --sample-every (100) steps: this stops at step 300.
const char* kSmallCompaction = "compact --shape hexapod --alpha 1.5 --np 12 --seed 2 --max-steps 300 --quiet";

const char* kCase = R"([simulation]
duration = 0.0005
gravity = [0.0, 0.0, -9.81]

[material]
density = 1000.0
kn = 1e4

[[shape]]
name = "ball"
kind = "sphere"
d = 0.01

[[grain]]
shape = "ball"
position = [0.0, 0.0, 0.006]

[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[output]
every = 10
vtk_every = 20
)";

class VtkCommands : public rdem::support::ScratchDirectoryTest {};

}  // namespace

TEST_F(VtkCommands, CompactWritesFramesAtStartEveryNAndEndWithoutChangingTheResult) {
  const fs::path with = dir_ / "with", without = dir_ / "without";
  Outcome o = runRdem(std::string(kSmallCompaction) + " --vtk-every 120 --vtk-resolution 6 --out " + with.string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  o = runRdem(std::string(kSmallCompaction) + " --out " + without.string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  for (long step : {0, 120, 240, 300})
    for (const char* kind : {"grains", "contacts", "boundary"}) {
      char name[64];
      std::snprintf(name, sizeof name, "%s_%08ld.vtp", kind, step);
      EXPECT_TRUE(fs::exists(with / "vtk" / name)) << name;
    }
  EXPECT_EQ(dataSets(with / "vtk" / "grains.pvd"), 4);
  EXPECT_FALSE(fs::exists(without / "vtk"));
  // The same final state but for the output directory it names.
  const auto withoutDirectory = [](std::string text) { return text.substr(0, text.find("\ndirectory = ")); };
  EXPECT_EQ(withoutDirectory(readText(with / "state.toml")), withoutDirectory(readText(without / "state.toml")));
}

TEST_F(VtkCommands, RunReadsVtkEveryFromTheCaseAndTheCommandLineOverridesIt) {
  const fs::path file = dir_ / "case.toml";
  std::ofstream(file) << kCase;
  Outcome o = runRdem("run " + file.string() + " --quiet --out " + (dir_ / "a").string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  // duration / dt steps; frames at 0, every 20 and at the last step.
  EXPECT_TRUE(fs::exists(dir_ / "a" / "vtk" / "grains_00000000.vtp"));
  EXPECT_TRUE(fs::exists(dir_ / "a" / "vtk" / "grains_00000020.vtp"));
  EXPECT_TRUE(fs::exists(dir_ / "a" / "vtk" / "boundary_00000020.vtp"));
  const int frames = dataSets(dir_ / "a" / "vtk" / "grains.pvd");
  EXPECT_GE(frames, 2);
  // The final state carries the keys on, so that a continued run keeps writing frames.
  EXPECT_NE(readText(dir_ / "a" / "final_state.toml").find("vtk_every = 20"), std::string::npos);
  o = runRdem("run " + file.string() + " --quiet --vtk-every 0 --out " + (dir_ / "b").string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_FALSE(fs::exists(dir_ / "b" / "vtk"));
  o = runRdem("run " + file.string() + " --quiet --vtk-every 10 --out " + (dir_ / "c").string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_GT(dataSets(dir_ / "c" / "vtk" / "grains.pvd"), frames);
}

TEST_F(VtkCommands, BadValuesAreRefusedWithExitCode2NamingWhere) {
  const auto refusedCase = [&](const std::string& from, const std::string& to, const std::string& where) {
    std::string text = kCase;
    text.replace(text.find(from), from.size(), to);
    const fs::path file = dir_ / "bad.toml";
    std::ofstream(file) << text;
    const Outcome o = runRdem("run " + file.string() + " --out " + (dir_ / "bad_out").string());
    EXPECT_EQ(o.exitCode, 2) << o.stderrText;
    EXPECT_NE(o.stderrText.find(file.string() + ":" + where), std::string::npos) << o.stderrText;
    EXPECT_FALSE(fs::exists(dir_ / "bad_out"));
  };
  refusedCase("vtk_every = 20", "vtk_every = -1", "24: key 'output.vtk_every'");
  refusedCase("vtk_every = 20", "vtk_every = 20\nvtk_resolution = 3", "25: key 'output.vtk_resolution'");
  refusedCase("vtk_every = 20", "vtk_every = 20\nvtk_resolution = 1000", "25: key 'output.vtk_resolution'");
  refusedCase("vtk_every = 20", "vtk_every = \"often\"", "24: key 'output.vtk_every'");

  const fs::path file = dir_ / "case.toml";
  std::ofstream(file) << kCase;
  for (const std::string option : {"--vtk-every -2", "--vtk-resolution 3"}) {
    const Outcome o = runRdem("run " + file.string() + " " + option + " --out " + (dir_ / "bad_run").string());
    EXPECT_EQ(o.exitCode, 2) << option << ": " << o.stderrText;
    EXPECT_NE(o.stderrText.find(option.substr(0, option.find(' '))), std::string::npos) << o.stderrText;
    EXPECT_FALSE(fs::exists(dir_ / "bad_run"));
  }
  for (const std::string option : {"--vtk-every -1", "--vtk-resolution 2"}) {
    const Outcome o =
        runRdem(std::string(kSmallCompaction) + " " + option + " --out " + (dir_ / "bad_compact").string());
    EXPECT_EQ(o.exitCode, 2) << option << ": " << o.stderrText;
    EXPECT_NE(o.stderrText.find(option.substr(0, option.find(' '))), std::string::npos) << o.stderrText;
    EXPECT_FALSE(fs::exists(dir_ / "bad_compact"));
  }
}

TEST_F(VtkCommands, RenderDrawsTheStateOfACompactionToAPng) {
  const fs::path out = dir_ / "compaction";
  Outcome o = runRdem(std::string(kSmallCompaction) + " --out " + out.string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  o = runRdem("render " + out.string() + " --field contacts --width 400");
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  const std::string png = readText(out / "render.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // Width 400, height 0.4 x 400: the IHDR chunk's big-endian sizes at bytes 16 and 20.
  const auto be32 = [&](size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) |
           (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) | unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 400u);
  EXPECT_EQ(be32(20), 160u);
  for (const auto& entry : fs::directory_iterator(out))  // the temporary frames are gone
    EXPECT_EQ(entry.path().filename().string().find(".render"), std::string::npos) << entry.path();

  o = runRdem("render " + out.string() + " --field pressure");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.stderrText.find("--field"), std::string::npos) << o.stderrText;
  o = runRdem("render " + (dir_ / "nowhere").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.stderrText.find("state.toml"), std::string::npos) << o.stderrText;
}
