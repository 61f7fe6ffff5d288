// Ctrl-C and SIGTERM stop `rdem compact` cleanly: it saves the run in DIR/checkpoint.bin
// (even without --checkpoint-every), writes no summary or state (so that a sweep does not
// take the point for finished), exits with 128 + the signal, and `--resume DIR` then ends
// exactly as the run straight through.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "io/checkpoint.hpp"
#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

namespace fs = std::filesystem;
using rdem::support::runRdem;

namespace {

class Interrupt : public rdem::support::ScratchDirectoryTest {};

const std::string kArgs = "compact --shape sphere --np 300 --seed 9 --quiet --max-steps 20000 ";

std::string withoutTimings(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("wall_seconds") == std::string::npos && line.find("grain_steps_per_second") == std::string::npos &&
        line.find("directory =") == std::string::npos)
      out += line + "\n";
  return out;
}

long lines(const fs::path& p) {
  std::ifstream in(p);
  long n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

/// Start the compaction, send `signalNumber` once a few rows are out, return its status.
int interruptedRun(const fs::path& out, int signalNumber) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string command = "exec " + std::string(RDEM_BINARY) + " " + kArgs + "--out " + out.string() +
                                " >/dev/null 2>" + (out.string() + ".stderr");
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path partial = out / "timeseries.csv.partial";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  // Rows reach the file as the stream's buffer fills: wait for some, then signal.
  while (!(fs::exists(partial) && lines(partial) > 3) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, signalNumber);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

}  // namespace

TEST_F(Interrupt, SigtermSavesTheRunAndTheResumeEndsAsTheRunStraightThrough) {
  const fs::path straight = dir_ / "straight", stopped = dir_ / "stopped";
  ASSERT_EQ(runRdem(kArgs + "--out " + straight.string()).exitCode, 0);
  const int status = interruptedRun(stopped, SIGTERM);
  ASSERT_TRUE(WIFEXITED(status)) << "the run was killed instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  std::ifstream err(stopped.string() + ".stderr");
  std::stringstream message;
  message << err.rdbuf();
  EXPECT_NE(message.str().find("--resume"), std::string::npos) << message.str();
  EXPECT_FALSE(fs::exists(stopped / "summary.json"));
  EXPECT_FALSE(fs::exists(stopped / "state.toml"));
  const long step = rdem::readCheckpoint(rdem::checkpointPath(stopped.string())).simulation.step;
  EXPECT_GT(step, 0);

  const auto o = runRdem("compact --resume " + stopped.string() + " --quiet");
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  for (const char* f : {"state.toml", "timeseries.csv", "summary.json"})
    EXPECT_EQ(withoutTimings(straight / f), withoutTimings(stopped / f)) << f << " differs";
}

TEST_F(Interrupt, CtrlCExitsWith130AndLeavesACheckpoint) {
  const fs::path stopped = dir_ / "stopped";
  const int status = interruptedRun(stopped, SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(fs::exists(rdem::checkpointPath(stopped.string())));
  EXPECT_FALSE(fs::exists(stopped / "summary.json"));
}

// `rdem run` does the same: a signal saves the run, and the resumed run ends as the run
// straight through. The signal is sent once the first periodic checkpoint exists, so that
// it lands in the middle of the run whatever the machine's speed.
TEST_F(Interrupt, RunSavesItselfOnSigtermAndResumesToTheSameEnd) {
  std::ifstream in(fs::path(RDEM_SOURCE_DIR) / "examples/hexapods_in_a_box/case.toml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string caseFile = write(text.str(), "case.toml");
  const fs::path straight = dir_ / "straight", stopped = dir_ / "stopped";
  ASSERT_EQ(runRdem("run " + caseFile + " --quiet --out " + straight.string()).exitCode, 0);
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string command = "exec " + std::string(RDEM_BINARY) + " run " + caseFile +
                                " --quiet --checkpoint-every 200 --out " + stopped.string() + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string checkpoint = rdem::checkpointPath(stopped.string());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the run was killed instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_FALSE(fs::exists(stopped / "final_state.toml"));
  const auto o = runRdem("run --resume " + stopped.string() + " --quiet");
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  for (const char* f : {"final_state.toml", "timeseries.csv"})
    EXPECT_EQ(withoutTimings(straight / f), withoutTimings(stopped / f)) << f << " differs";
}
