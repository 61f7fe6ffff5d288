// DIR/summary.json round trip, and summaries written before a field existed (the sweeps
// in experiments/ were run before `viscous_damping` and the core's overlaps): they read
// with its default, while a summary missing an older field is refused as incomplete.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/compaction_summary.hpp"
#include "support/scratch_directory.hpp"

using namespace rdem;

namespace {

class CompactionSummaryFile : public support::ScratchDirectoryTest {};

CompactionSummary sample() {
  CompactionSummary s;
  s.shape = "pentagon";
  s.alpha = 2.0;
  s.np = 300;
  s.viscousDamping = 0.3;
  s.phi = 0.6873;
  s.maxOverlapOverD = 0.143;
  s.meanOverlapCoreOverD = 0.0015;
  s.maxOverlapCoreOverD = 0.018;
  s.contactsByKind = {1, 2, 3, 4};
  s.stoppedBy = "energy";
  s.steps = 63900;
  s.Zc = 12.1;
  s.stiffen = 10.0;
  s.stepsSoft = 41000;
  s.ZcSoft = 12.8;
  return s;
}

}  // namespace

TEST_F(CompactionSummaryFile, RoundTripKeepsEveryField) {
  const std::string path = write(toJson(sample()), "summary.json");
  const CompactionSummary back = readSummary(path);
  EXPECT_EQ(toJson(back), toJson(sample()));
  EXPECT_EQ(sweepRow(back), sweepRow(sample()));
}

TEST_F(CompactionSummaryFile, OlderSummaryWithoutTheDragReadsWithNoDrag) {
  nlohmann::json j = nlohmann::json::parse(toJson(sample()));
  j.erase("viscous_damping");
  j.erase("mean_overlap_core_over_d");
  j.erase("max_overlap_core_over_d");
  const CompactionSummary back = readSummary(write(j.dump(), "summary.json"));
  EXPECT_EQ(back.viscousDamping, 0.0);
  EXPECT_EQ(back.maxOverlapCoreOverD, 0.0);
  EXPECT_EQ(back.maxOverlapOverD, 0.143);
  EXPECT_EQ(back.steps, 63900);
  j.erase("phi");
  EXPECT_THROW(readSummary(write(j.dump(), "incomplete.json")), std::runtime_error);
}

// A summary written before the stiffening phase existed is of one phase at its stiffness:
// stiffen 1, and its soft phase is its final packing.
TEST_F(CompactionSummaryFile, OlderSummaryWithoutTheStiffeningReadsAsOnePhase) {
  nlohmann::json j = nlohmann::json::parse(toJson(sample()));
  for (const char* key :
       {"stiffen", "steps_soft", "phi_core_soft", "Z_soft", "Zc_soft", "isostaticity_soft", "mean_overlap_over_d_soft"})
    j.erase(key);
  const CompactionSummary back = readSummary(write(j.dump(), "summary.json"));
  EXPECT_EQ(back.stiffen, 1.0);
  EXPECT_EQ(back.ZcSoft, 12.1);
  EXPECT_EQ(back.stepsSoft, 63900);
  const CompactionSummary now = readSummary(write(toJson(sample()), "now.json"));
  EXPECT_EQ(now.ZcSoft, 12.8);
  EXPECT_EQ(now.stepsSoft, 41000);
}

// fuzz/regressions/summary/float_for_an_integer_field.json: a float where an integer is
// saved (nlohmann would cast 1e10 to int without a check) is refused, naming the field.
TEST_F(CompactionSummaryFile, AFloatForAnIntegerFieldIsRefusedNamingTheField) {
  const std::string path = (dir_ / "summary.json").string();
  rdem::CompactionSummary s;
  s.np = 300;
  rdem::writeSummary(path, s);
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  std::string json = text.str();
  const size_t at = json.find("\"np\": 300");
  ASSERT_NE(at, std::string::npos) << json;
  json.replace(at, 9, "\"np\": 1.00081e10");
  std::ofstream(path) << json;
  try {
    rdem::readSummary(path);
    FAIL() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'np'"), std::string::npos) << e.what();
  }
}
