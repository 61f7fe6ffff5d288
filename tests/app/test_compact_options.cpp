// Bad options to `rdem compact` and `rdem sweep` are refused with exit code 2 and a message
// naming the option, before any work is done (no output directory is created).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include "io/input_error.hpp"
#include "run/compaction_options.hpp"
#include "support/run_rdem.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using rdem::support::Outcome;
using rdem::support::runRdem;

struct BadOption {
  const char* arguments;
  const char* named;  // what the message must mention
};

// The parameter as gtest lists it (--gtest_list_tests), in place of its bytes.
void PrintTo(const BadOption& b, std::ostream* os) { *os << "rdem " << b.arguments; }

class CompactBadOptions : public ::testing::TestWithParam<BadOption> {};

TEST_P(CompactBadOptions, RefusedBeforeAnyWork) {
  const fs::path out = fs::temp_directory_path() / ("rdem_compact_bad_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const Outcome o = runRdem(std::string(GetParam().arguments) + " --out " + out.string());
  EXPECT_EQ(o.exitCode, 2) << o.stderrText;
  EXPECT_NE(o.stderrText.find(GetParam().named), std::string::npos) << o.stderrText;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    Options, CompactBadOptions,
    ::testing::Values(
        BadOption{"compact --shape sphere --pressure -1", "--pressure"},
        BadOption{"compact --shape hexapod --alpha 0.5", "alpha"}, BadOption{"compact --shape sphere --np 0", "--np"},
        BadOption{"compact --shape sphere --np -5", "--np"}, BadOption{"compact --shape trapezoid", "trapezoid"},
        BadOption{"compact --shape sphere --en 1.5", "--en"}, BadOption{"compact --shape sphere --mu -0.1", "--mu"},
        BadOption{"compact --shape sphere --viscous-damping -1", "--viscous-damping"},
        BadOption{"compact --shape sphere --stiffen 0.5", "--stiffen"},
        BadOption{"sweep --shape hexapod --alpha 1,0.5 --np 10", "alpha"},
        BadOption{"compact --shape-file /nonexistent.shp --name x", "/nonexistent.shp"},
        BadOption{"compact --shape sphere --pressure inf", "--pressure"},
        BadOption{"compact --shape sphere --alpha -1", "--alpha"},
        BadOption{"compact --shape sphere --edge 2", "--edge"},
        BadOption{"compact --shape hexapod --alpha 2 --size 1 1 1", "--size"},
        BadOption{"compact --shape sphere --threads 2147483647", "--threads"},
        BadOption{"compact --shape sphere --np 2000000000", "--np"}));

TEST(CompactBadOutput, UnwritableDirectoryIsRefused) {
  // A path below a regular file can never be created, even by root.
  const fs::path file = fs::temp_directory_path() / ("rdem_compact_file_" + std::to_string(::getpid()));
  std::ofstream(file) << "x";
  const Outcome o = runRdem("compact --shape sphere --np 10 --out " + (file / "sub").string());
  EXPECT_EQ(o.exitCode, 2) << o.stderrText;
  EXPECT_NE(o.stderrText.find("--out"), std::string::npos) << o.stderrText;
  fs::remove(file);
}

}  // namespace

// Saved options (checkpoints) written before an output cadence existed still resume with
// its default; a missing physical option is refused.
TEST(CompactOptionsJson, MissingCadencesTakeTheirDefaultsMissingPhysicsIsRefused) {
  rdem::CompactionOptions o;
  o.np = 123;
  o.vtkEvery = 50;
  nlohmann::json j = nlohmann::json::parse(o.toJson());
  j.erase("vtk_every");
  const rdem::CompactionOptions back = rdem::CompactionOptions::fromJson(j.dump(), "ck");
  EXPECT_EQ(back.np, 123);
  EXPECT_EQ(back.vtkEvery, rdem::CompactionOptions{}.vtkEvery);
  // The drag came after the first checkpoints; those ran without it.
  o.viscousDamping = 0.5;
  nlohmann::json withDrag = nlohmann::json::parse(o.toJson());
  EXPECT_EQ(rdem::CompactionOptions::fromJson(withDrag.dump(), "ck").viscousDamping, 0.5);
  withDrag.erase("viscous_damping");
  EXPECT_EQ(rdem::CompactionOptions::fromJson(withDrag.dump(), "ck").viscousDamping, 0.0);
  j.erase("np");
  EXPECT_THROW(rdem::CompactionOptions::fromJson(j.dump(), "ck"), rdem::InputError);
}

// Options read back from a checkpoint are blamed on it and on their saved key, not on the
// command line.
TEST(CompactOptionsJson, InvalidSavedOptionsAreBlamedOnTheCheckpoint) {
  rdem::CompactionOptions o;
  o.pressure = -1.0;
  const rdem::CompactionOptions back = rdem::CompactionOptions::fromJson(o.toJson(), "DIR/checkpoint.bin");
  try {
    back.toRun(back.alpha, back.seed, "DIR");
    FAIL() << "a negative pressure was accepted";
  } catch (const rdem::InputError& e) {
    EXPECT_EQ(e.file(), "DIR/checkpoint.bin");
    EXPECT_EQ(e.key(), "pressure");
  }
}
