// Bad input to `rdem run` and `rdem shape-info`: each case must be refused with exit
// code 2, a message naming the file, the line and the key, and nothing written.
#include <gtest/gtest.h>

#include "support/run_rdem.hpp"
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using rdem::support::Outcome;
using rdem::support::runRdem;

const char* kGoodCase = R"([simulation]
duration = 0.001
gravity = [0.0, 0.0, -9.81]

[material]
density = 1000.0
kn = 1e4
en = 0.5
mu = 0.3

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
)";

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rdem_bad_input_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The good case with `from` replaced by `to` (must occur).
  std::string variant(const std::string& from, const std::string& to) {
    std::string text = kGoodCase;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return text;
  }
  /// Write `text` as a case, run it, and check the refusal.
  void expectRefused(const std::string& text, int line, const std::string& key) {
    const fs::path file = dir_ / "case.toml";
    std::ofstream(file) << text;
    const fs::path out = dir_ / "out";
    const Outcome o = runRdem("run " + file.string() + " --out " + out.string());
    EXPECT_EQ(o.exitCode, 2) << o.stderrText;
    const std::string where = file.string() + (line > 0 ? ":" + std::to_string(line) : "");
    EXPECT_NE(o.stderrText.find(where), std::string::npos) << "expected '" << where << "' in: " << o.stderrText;
    if (!key.empty()) EXPECT_NE(o.stderrText.find("'" + key + "'"), std::string::npos) << o.stderrText;
    EXPECT_FALSE(fs::exists(out)) << "output written despite bad input";
  }
  fs::path dir_;
};

}  // namespace

TEST_F(BadInput, TheGoodCaseRuns) {
  const fs::path file = dir_ / "case.toml";
  std::ofstream(file) << kGoodCase;
  const Outcome o = runRdem("run " + file.string() + " --out " + (dir_ / "out").string() + " --quiet");
  EXPECT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "final_state.toml"));
}

TEST_F(BadInput, MissingFile) {
  const Outcome o = runRdem("run " + (dir_ / "nope.toml").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.stderrText.find("nope.toml"), std::string::npos);
}

TEST_F(BadInput, TomlSyntaxError) { expectRefused(variant("en = 0.5", "en = [0.5"), 0, ""); }
TEST_F(BadInput, UnknownKey) { expectRefused(variant("mu = 0.3", "mu = 0.3\nfriction = 0.3"), 10, "material.friction"); }
TEST_F(BadInput, WrongType) { expectRefused(variant("kn = 1e4", "kn = \"stiff\""), 7, "material.kn"); }
TEST_F(BadInput, RestitutionOutOfRange) { expectRefused(variant("en = 0.5", "en = 1.5"), 8, "material.en"); }
TEST_F(BadInput, ZeroRestitution) { expectRefused(variant("en = 0.5", "en = 0.0"), 8, "material.en"); }
TEST_F(BadInput, NegativeFriction) { expectRefused(variant("mu = 0.3", "mu = -0.1"), 9, "material.mu"); }
TEST_F(BadInput, NegativeRadius) { expectRefused(variant("d = 0.01", "d = -0.01"), 14, "shape[0].d"); }
TEST_F(BadInput, AlphaBelowOne) {
  expectRefused(variant("kind = \"sphere\"\nd = 0.01", "kind = \"hexapod\"\nalpha = 0.5\nd = 0.01"), 14, "shape[0].alpha");
}
TEST_F(BadInput, UnknownShapeName) { expectRefused(variant("kind = \"sphere\"", "kind = \"dodecapod\""), 13, "shape[0].kind"); }
TEST_F(BadInput, UnknownShapeReference) { expectRefused(variant("shape = \"ball\"", "shape = \"cube\""), 17, "grain[0].shape"); }
TEST_F(BadInput, NonPlanarFace) {
  expectRefused(variant("kind = \"sphere\"\nd = 0.01",
                        "kind = \"explicit\"\nradius = 0.005\nvertices = [[0,0,0],[0.01,0,0],[0.01,0.01,0.003],[0,0.01,0]]\n"
                        "faces = [[0,1,2,3]]"),
                16, "shape[0].faces");
}
TEST_F(BadInput, ZeroLengthEdge) {
  expectRefused(variant("kind = \"sphere\"\nd = 0.01",
                        "kind = \"explicit\"\nradius = 0.005\nvertices = [[0,0,0],[0,0,0]]\nedges = [[0,1]]"),
                16, "shape[0].edges");
}
TEST_F(BadInput, ShapeInfoRejectsAlphaBelowOne) {
  const Outcome o = runRdem("shape-info --shape hexapod --alpha 0.5 --d 1");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.stderrText.find("alpha"), std::string::npos) << o.stderrText;
}
TEST_F(BadInput, ShapeInfoRejectsUnknownShape) {
  const Outcome o = runRdem("shape-info --shape blob --d 1");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.stderrText.find("blob"), std::string::npos) << o.stderrText;
}
