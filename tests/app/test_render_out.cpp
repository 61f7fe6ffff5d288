// `rdem render --out PATH` writes only pictures: a path that is not a regular file, a file that
// is not a PNG (a run's final state, say), a name longer than a file system takes, or a folder
// that does not exist are refused with exit 2 before any work, and nothing is touched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

namespace fs = std::filesystem;
using rdem::support::runRdem;

namespace {

// The folder holds a state (its content is not read: --out is checked first).
class RenderOut : public rdem::support::ScratchDirectoryTest {
 protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    write("# a state\n", "state.toml");
  }
  void expectRefused(const std::string& out, const std::string& why) {
    const auto o = runRdem("render " + dir_.string() + " --out '" + out + "'");
    EXPECT_EQ(o.exitCode, 2) << o.stderrText;
    EXPECT_NE(o.stderrText.find("--out"), std::string::npos) << o.stderrText;
    EXPECT_NE(o.stderrText.find(why), std::string::npos) << o.stderrText;
  }
};

TEST_F(RenderOut, AFileThatIsNotAPictureIsNotOverwritten) {
  const std::string state = write("# a run's final state\n", "final_state.toml");
  expectRefused(state, "not a PNG");
  std::stringstream text;
  text << std::ifstream(state).rdbuf();
  EXPECT_EQ(text.str(), "# a run's final state\n");
}

TEST_F(RenderOut, WhatIsNotARegularFileIsRefused) {
  expectRefused("/dev/null", "not a regular file");
  fs::create_directories(dir_ / "folder");
  expectRefused((dir_ / "folder").string(), "not a regular file");
}

TEST_F(RenderOut, NamesTooLongOrInMissingFoldersAreRefused) {
  expectRefused((dir_ / (std::string(300, 'a') + ".png")).string(), "longer than 255");
  expectRefused((dir_ / "nowhere" / "x.png").string(), "does not exist");
}

}  // namespace
