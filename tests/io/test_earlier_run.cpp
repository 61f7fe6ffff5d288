// An output folder holds one run (io/earlier_run): a fresh run removes what an earlier run
// of the same command wrote there and nothing else, and refuses a folder holding the other
// command's results without removing anything.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/earlier_run.hpp"
#include "io/input_error.hpp"

namespace fs = std::filesystem;

namespace {

class EarlierRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rdem_earlier_run_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "vtk");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void touch(const std::string& name) { std::ofstream(dir_ / name) << "x\n"; }
  fs::path dir_;
};

TEST_F(EarlierRun, ARunRemovesAnEarlierRunsResultsOnly) {
  for (const char* f :
       {"timeseries.csv", "timeseries.csv.partial", "final_state.toml", "vtk/grains.pvd", "case.toml", "notes.txt"})
    touch(f);
  EXPECT_TRUE(rdem::clearEarlierRun(dir_.string(), "run"));
  for (const char* gone : {"timeseries.csv", "timeseries.csv.partial", "final_state.toml", "vtk"})
    EXPECT_FALSE(fs::exists(dir_ / gone)) << gone;
  EXPECT_TRUE(fs::exists(dir_ / "case.toml"));
  EXPECT_TRUE(fs::exists(dir_ / "notes.txt"));
  EXPECT_FALSE(rdem::clearEarlierRun(dir_.string(), "run"));  // nothing left to remove
}

TEST_F(EarlierRun, ACompactionRemovesAnEarlierCompactionsResults) {
  for (const char* f : {"timeseries.csv", "state.toml", "summary.json"}) touch(f);
  EXPECT_TRUE(rdem::clearEarlierRun(dir_.string(), "compact"));
  for (const char* gone : {"timeseries.csv", "state.toml", "summary.json"}) EXPECT_FALSE(fs::exists(dir_ / gone));
}

TEST_F(EarlierRun, TheOtherCommandsResultsAreRefusedAndKept) {
  touch("summary.json");
  touch("timeseries.csv");
  try {
    rdem::clearEarlierRun(dir_.string(), "run");
    FAIL() << "a compaction's folder was taken for a run";
  } catch (const rdem::InputError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(std::string(e.what()).find("rdem compact"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(dir_ / "summary.json"));
  EXPECT_TRUE(fs::exists(dir_ / "timeseries.csv"));
  fs::remove(dir_ / "summary.json");
  touch("final_state.toml");
  EXPECT_THROW(rdem::clearEarlierRun(dir_.string(), "compact"), rdem::InputError);
  EXPECT_TRUE(fs::exists(dir_ / "final_state.toml"));
}

}  // namespace
