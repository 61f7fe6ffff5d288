// `mpirun -n N rdem run CASE` (app/ranks.hpp, distributed/distributed_run.hpp): the run over
// ranks writes what one process writes. Without periodic axes the trajectory over ranks is one
// process's bit for bit (README "Across MPI ranks"), and rank 0's observers read the whole
// state gathered at their steps, so the time series, the VTK frames and the final state are
// one process's files byte for byte; the one column that differs, neighbor_pairs, counts the
// Verlet list's pairs, which each build of the lists (at other steps over ranks) sets.
// A checkpoint written on N ranks resumes on M; a signal to one rank stops every rank after
// the same step, saved; a blow-up on a rank names the grains as one process does and ends
// every rank; a command that cannot run over ranks is refused before anything is written.
// `mpirun -n N rdem compact` writes one process's summary, time series (but neighbor_pairs)
// and state, also as a sweep point (--continue, which skips it once done); so does a run whose
// inlet pours grains that an outlet takes away.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

namespace fs = std::filesystem;
using rdem::support::Outcome;
using rdem::support::runRdem;

namespace {

// 150 hexapods poured into a box under gravity: by step 15 000, about 290 grain contacts
// and 80 wall contacts, their springs handed between ranks as the grains fall.
const std::string kCase = std::string(RDEM_SOURCE_DIR) + "/examples/hexapods_in_a_box/case.toml";
constexpr long kSteps = 15000;

#ifdef RDEM_MPIEXEC
const std::string kMpiEnvironment =
    "env OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1 ";

std::string onRanks(int ranks, const std::string& arguments) {
  return kMpiEnvironment + RDEM_MPIEXEC + " --oversubscribe -n " + std::to_string(ranks) + " " + RDEM_BINARY + " " +
         arguments;
}

Outcome runOnRanks(int ranks, const std::string& arguments) {
  const fs::path err = fs::temp_directory_path() / ("rdem_mpi_stderr_" + std::to_string(::getpid()) + ".txt");
  const int status = std::system((onRanks(ranks, arguments) + " > /dev/null 2> " + err.string()).c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}
#endif

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The time series without its neighbor_pairs column (found by its header).
std::string withoutNeighborPairs(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  int dropped = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    if (dropped < 0)
      for (size_t k = 0; k < fields.size(); ++k)
        if (fields[k] == "neighbor_pairs") dropped = static_cast<int>(k);
    EXPECT_GE(dropped, 0) << p << " has no neighbor_pairs column";
    for (size_t k = 0; k < fields.size(); ++k)
      if (static_cast<int>(k) != dropped) out += fields[k] + ",";
    out += "\n";
  }
  return out;
}

/// The final state without the line naming its output directory.
std::string withoutDirectory(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("directory =", 0) != 0) out += line + "\n";
  return out;
}

/// A compaction's summary without its wall-time fields.
std::string withoutTimings(const fs::path& summary) {
  std::ifstream in(summary);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("wall_seconds") == std::string::npos && line.find("grain_steps_per_second") == std::string::npos)
      out += line + "\n";
  return out;
}

long lastStepOf(const fs::path& timeseries) {
  std::ifstream in(timeseries);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  return std::stol(last.substr(0, last.find(',')));
}

/// The newest process whose command line is the rdem binary with `arguments` (a rank; mpirun's
/// own command line starts with mpirun), from /proc; 0 if none.
pid_t newestRankOf(const std::string& arguments) {
  pid_t newest = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string line = read(entry.path() / "cmdline");
    std::replace(line.begin(), line.end(), '\0', ' ');
    if (line.rfind(std::string(RDEM_BINARY) + " " + arguments, 0) == 0)
      newest = std::max<pid_t>(newest, std::stoi(name));
  }
  return newest;
}

class RunOverRanks : public rdem::support::ScratchDirectoryTest {
 protected:
  void SetUp() override {
#ifndef RDEM_MPIEXEC
    GTEST_SKIP() << "built without MPI";
#endif
    ScratchDirectoryTest::SetUp();
  }
  /// One process's run of kSteps steps (frames every 5 000), into `one`.
  fs::path oneProcess(const std::string& extra = "") {
    const fs::path out = dir_ / "one";
    const Outcome o = runRdem("run " + kCase + " --quiet --max-steps " + std::to_string(kSteps) + " --out " +
                              out.string() + " " + extra);
    EXPECT_EQ(o.exitCode, 0) << o.stderrText;
    return out;
  }
};

#ifdef RDEM_MPIEXEC

TEST_F(RunOverRanks, WritesTheTimeSeriesFramesAndFinalStateOfOneProcessOnTwoAndThreeRanks) {
  const fs::path one = oneProcess("--vtk-every 5000");
  // The reference has what the test claims to compare: contacts between grains and with walls.
  const std::string series = read(one / "timeseries.csv");
  ASSERT_FALSE(series.empty());
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const fs::path out = dir_ / ("ranks" + std::to_string(ranks));
    const Outcome o = runOnRanks(ranks, "run " + kCase + " --quiet --vtk-every 5000 --max-steps " +
                                            std::to_string(kSteps) + " --out " + out.string());
    ASSERT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_EQ(withoutNeighborPairs(out / "timeseries.csv"), withoutNeighborPairs(one / "timeseries.csv"));
    EXPECT_EQ(withoutDirectory(out / "final_state.toml"), withoutDirectory(one / "final_state.toml"));
    int frames = 0;
    for (const auto& entry : fs::directory_iterator(one / "vtk")) {
      ++frames;
      EXPECT_EQ(read(out / "vtk" / entry.path().filename()), read(entry.path())) << entry.path().filename();
    }
    EXPECT_EQ(frames, 3 * (1 + 4));  // grains, contacts, boundary: steps 0, 5 000, 10 000, 15 000 and .pvd
  }
}

TEST_F(RunOverRanks, ACheckpointOfTwoRanksResumesOnThreeAndOneOfThreeInOneProcess) {
  const fs::path one = oneProcess();
  const std::string half = " --max-steps " + std::to_string(kSteps / 2) + " --checkpoint-every 2500 --quiet";
  const std::string rest = " --max-steps " + std::to_string(kSteps) + " --quiet";
  const fs::path twoThenThree = dir_ / "two_then_three", threeThenOne = dir_ / "three_then_one";
  ASSERT_EQ(runOnRanks(2, "run " + kCase + " --out " + twoThenThree.string() + half).exitCode, 0);
  ASSERT_FALSE(fs::exists(twoThenThree / "final_state.toml.partial"));
  const Outcome resumed = runOnRanks(3, "run --resume " + twoThenThree.string() + rest);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.stderrText;
  ASSERT_EQ(runOnRanks(3, "run " + kCase + " --out " + threeThenOne.string() + half).exitCode, 0);
  ASSERT_EQ(runRdem("run --resume " + threeThenOne.string() + rest).exitCode, 0);
  for (const fs::path& run : {twoThenThree, threeThenOne}) {
    EXPECT_EQ(withoutDirectory(run / "final_state.toml"), withoutDirectory(one / "final_state.toml")) << run;
    EXPECT_EQ(withoutNeighborPairs(run / "timeseries.csv"), withoutNeighborPairs(one / "timeseries.csv")) << run;
  }
}

TEST_F(RunOverRanks, ASignalToOneRankStopsEveryRankSavedAndTheRunResumesAsStraight) {
  // The case run long enough to be signalled midway (its duration x 10).
  std::string text = read(kCase);
  text = std::regex_replace(text, std::regex("duration = 0\\.5 "), "duration = 5.0 ");
  const std::string longCase = write(text, "long.toml");
  const fs::path out = dir_ / "signalled";
  const pid_t launcher = fork();
  if (launcher == 0) {
    const std::string command = "exec " +
                                onRanks(2, "run " + longCase + " --progress-interval 0.2 --out " + out.string()) +
                                " >/dev/null 2>" + out.string() + ".stderr";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Once the run has taken steps (a progress line in its log), SIGTERM to one rank only: the
  // newest process of the launch.
  const fs::path log = out.string() + ".stderr";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (read(log).find("steps/s") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_NE(read(log).find("steps/s"), std::string::npos) << read(log);
  const pid_t rank = newestRankOf("run " + longCase);
  ASSERT_GT(rank, 0) << "no rank found";
  ASSERT_EQ(::kill(rank, SIGTERM), 0);
  int status = 0;
  waitpid(launcher, &status, 0);
  const std::string said = read(log);
  EXPECT_NE(WEXITSTATUS(status), 0) << said;
  std::smatch at;
  ASSERT_TRUE(std::regex_search(said, at, std::regex("interrupted by signal 15 at step ([0-9]+)"))) << said;
  const long step = std::stol(at[1]);
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out / "final_state.toml"));
  // Resumed on 3 ranks to a few thousand steps further (a row of the time series: every 500),
  // it ends as one process straight there.
  const long end = (step / 500 + 6) * 500;
  ASSERT_EQ(runOnRanks(3, "run --resume " + out.string() + " --quiet --max-steps " + std::to_string(end)).exitCode, 0);
  const fs::path straight = dir_ / "straight";
  ASSERT_EQ(runRdem("run " + longCase + " --quiet --max-steps " + std::to_string(end) + " --out " + straight.string())
                .exitCode,
            0);
  EXPECT_EQ(lastStepOf(out / "timeseries.csv"), end);
  EXPECT_EQ(withoutDirectory(out / "final_state.toml"), withoutDirectory(straight / "final_state.toml"));
  EXPECT_EQ(withoutNeighborPairs(out / "timeseries.csv"), withoutNeighborPairs(straight / "timeseries.csv"));
}

TEST_F(RunOverRanks, ABlowUpOnARankNamesTheGrainsAsOneProcessAndEndsEveryRank) {
  // A time step of 0.8 collision times: two grains overlap by more than half their radius.
  std::string text = read(kCase);
  text = std::regex_replace(text, std::regex("time_step = 0\\.0 "), "time_step = 0.0003 ");
  const std::string coarse = write(text, "coarse.toml");
  const Outcome alone = runRdem("run " + coarse + " --quiet --allow-large-time-step --out " + (dir_ / "a").string());
  ASSERT_EQ(alone.exitCode, 1) << alone.stderrText;
  std::smatch diagnostic;
  ASSERT_TRUE(std::regex_search(alone.stderrText, diagnostic, std::regex("simulation stopped: step [^\n]*")));
  const Outcome ranks =
      runOnRanks(2, "run " + coarse + " --quiet --allow-large-time-step --out " + (dir_ / "b").string());
  EXPECT_EQ(ranks.exitCode, 1);
  EXPECT_NE(ranks.stderrText.find(diagnostic.str()), std::string::npos) << ranks.stderrText;
}

TEST_F(RunOverRanks, CompactWritesTheSummaryOfOneProcessThroughBothPhasesOnTwoAndThreeRanks) {
  // The paper's radial compaction (eq. 6) of 200 frictional hexapods, its soft phase to the
  // criterion then the stiffened one (x 10): the membrane is driven by the load summed over
  // every rank's contacts in one process's order, so the packing is one process's.
  const std::string args = "compact --np 200 --shape hexapod --alpha 1.5 --seed 3 --quiet --out ";
  const fs::path one = dir_ / "one";
  const Outcome alone = runRdem(args + one.string());
  ASSERT_EQ(alone.exitCode, 0) << alone.stderrText;
  const std::string summary = read(one / "summary.json");
  ASSERT_NE(summary.find("\"steps_soft\""), std::string::npos) << "no stiffened phase to cross";
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const fs::path out = dir_ / ("ranks" + std::to_string(ranks));
    // On 2 ranks as a sweep point's line (--continue): the folder is locked by rank 0 alone.
    const std::string point = ranks == 2 ? " --continue" : "";
    const Outcome o = runOnRanks(ranks, args + out.string() + point);
    ASSERT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_EQ(withoutTimings(out / "summary.json"), withoutTimings(one / "summary.json"));
    EXPECT_EQ(withoutNeighborPairs(out / "timeseries.csv"), withoutNeighborPairs(one / "timeseries.csv"));
    EXPECT_EQ(withoutDirectory(out / "state.toml"), withoutDirectory(one / "state.toml"));
  }
  // The point done: --continue over ranks finds its summary and leaves it as it was.
  const fs::path done = dir_ / "ranks2";
  const std::string before = read(done / "summary.json");
  const Outcome again = runOnRanks(2, args + done.string() + " --continue");
  ASSERT_EQ(again.exitCode, 0) << again.stderrText;
  EXPECT_NE(again.stderrText.find("already done, skipped"), std::string::npos) << again.stderrText;
  EXPECT_EQ(read(done / "summary.json"), before);
}

// Spheres poured by an inlet down a tilted floor into an outlet: the time series (its
// grains, inserted, removed and removed_mass columns among them) and the final state over 2
// and 3 ranks are one process's.
TEST_F(RunOverRanks, APourIntoAnOutletWritesOneProcesssFiles) {
  const fs::path caseFile = dir_ / "pour.toml";
  std::ofstream(caseFile) << R"([simulation]
duration = 2.5
gravity = [0, 0, -9.81]
seed = 2

[material]
density = 1.0
kn = 2000.0
en = 0.5
mu = 0.2

[[shape]]
name = "ball"
kind = "sphere"
radius = 0.25

[[wall]]
point = [0, 0, 0]
normal = [0.34290, 0, 0.93937]

[[wall]]
point = [0, -1.5, 0]
normal = [0, 1, 0]

[[wall]]
point = [0, 1.5, 0]
normal = [0, -1, 0]

[[inlet]]
shape = "ball"
box_min = [-2.0, -1.4, 1.0]
box_max = [0.0, 1.4, 2.0]
batch = 15
interval = 0.2

[[outlet]]
box_min = [1.5, -10, -10]
box_max = [10, 10, 10]

[output]
every = 500
)";
  const fs::path one = dir_ / "one";
  const Outcome serial = runRdem("run " + caseFile.string() + " --quiet --out " + one.string());
  ASSERT_EQ(serial.exitCode, 0) << serial.stderrText;
  {  // the last row: grains were poured and taken away
    std::ifstream in(one / "timeseries.csv");
    std::string header, line, last;
    std::getline(in, header);
    while (std::getline(in, line)) last = line;
    std::vector<std::string> names, values;
    std::stringstream h(header), v(last);
    for (std::string f; std::getline(h, f, ',');) names.push_back(f);
    for (std::string f; std::getline(v, f, ',');) values.push_back(f);
    ASSERT_EQ(names.size(), values.size());
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k] == "inserted" || names[k] == "removed") {
        EXPECT_GT(std::stod(values[k]), 20.0) << names[k];
      }
  }
  for (int ranks : {2, 3}) {
    const fs::path out = dir_ / ("ranks" + std::to_string(ranks));
    const Outcome o = runOnRanks(ranks, "run " + caseFile.string() + " --quiet --out " + out.string());
    ASSERT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_EQ(withoutNeighborPairs(out / "timeseries.csv"), withoutNeighborPairs(one / "timeseries.csv"));
    EXPECT_EQ(withoutDirectory(out / "state.toml"), withoutDirectory(one / "state.toml"));
  }
}

TEST_F(RunOverRanks, WhatRanksCannotRunIsRefusedBeforeAnythingIsWritten) {
  const fs::path out = dir_ / "out";
  const Outcome render = runOnRanks(2, "render " + (dir_ / "nothing").string() + " --out " + out.string());
  EXPECT_EQ(render.exitCode, 2);
  EXPECT_NE(render.stderrText.find("'rdem render' does not run on several MPI ranks"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  // Bad input: one message (rank 0's), not one per rank.
  const Outcome missing = runOnRanks(3, "run " + (dir_ / "nope.toml").string());
  EXPECT_EQ(missing.exitCode, 2);
  const std::string message = "rdem: error: " + (dir_ / "nope.toml").string();
  const size_t first = missing.stderrText.find(message);
  ASSERT_NE(first, std::string::npos) << missing.stderrText;
  EXPECT_EQ(missing.stderrText.find(message, first + 1), std::string::npos) << missing.stderrText;
}

#endif

}  // namespace
