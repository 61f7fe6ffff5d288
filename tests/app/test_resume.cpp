// `--checkpoint-every` and `--resume DIR` through the rdem binary: a run stopped at a
// checkpoint and resumed (here on another thread count) ends exactly as the run straight
// through; a run killed with SIGKILL, even while writing, leaves a checkpoint that resumes;
// a resume that would change the physics is refused with exit code 2 and touches nothing.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/checkpoint.hpp"
#include "io/vtk/vtk_frame_writer.hpp"
#include "support/file_text.hpp"
#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

namespace fs = std::filesystem;
using rdem::support::runRdem;

namespace {

std::string slurp(const fs::path& p) { return rdem::support::fileText(p); }

/// The file without the lines containing any of `skip` (the output directory's name,
/// timings): what must be identical between two runs.
std::string without(const fs::path& p, const std::vector<std::string>& skip) {
  std::istringstream in(slurp(p));
  std::string line, out;
  while (std::getline(in, line)) {
    bool drop = false;
    for (const std::string& s : skip) drop |= line.find(s) != std::string::npos;
    if (!drop) out += line + "\n";
  }
  return out;
}

const std::vector<std::string> kVarying = {"directory =", "wall_seconds", "grain_steps_per_second", "\"threads\""};

void expectSameResults(const fs::path& a, const fs::path& b, const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    ASSERT_TRUE(fs::exists(a / f) && fs::exists(b / f)) << f;
    EXPECT_EQ(without(a / f, kVarying), without(b / f, kVarying)) << f << " differs";
  }
}

class Resume : public rdem::support::ScratchDirectoryTest {};

const std::string kCompaction = "compact --shape hexapod --alpha 2 --np 60 --mu 0.3 --seed 4 --quiet ";

}  // namespace

TEST_F(Resume, CompactionStoppedAtACheckpointEndsAsTheRunStraightThrough) {
  const fs::path straight = dir_ / "straight", split = dir_ / "split";
  ASSERT_EQ(runRdem(kCompaction + "--max-steps 3000 --out " + straight.string()).exitCode, 0);
  ASSERT_EQ(runRdem(kCompaction + "--max-steps 1400 --checkpoint-every 700 --out " + split.string()).exitCode, 0);
  EXPECT_NE(slurp(straight / "state.toml"), slurp(split / "state.toml"));
  const double firstLeg = rdem::readCheckpoint((split / "checkpoint.bin").string()).wallSeconds;
  EXPECT_GT(firstLeg, 0.0);
  const auto o = runRdem("compact --resume " + split.string() + " --max-steps 3000 --threads 2");
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  expectSameResults(straight, split, {"state.toml", "timeseries.csv", "summary.json"});
  EXPECT_GT(rdem::readCheckpoint((split / "checkpoint.bin").string()).wallSeconds, firstLeg);
}

// A compaction's stiffening phase (--stiffen, default 10) continues a resume too: a run stopped
// in its soft phase and one stopped in its stiffened phase (whose checkpoint holds the soft
// phase's record) both end as the run straight through. The stops are placed from the
// straight run's summary: 3 600 steps before it stiffens, and halfway through the stiff phase.
TEST_F(Resume, ACompactionStoppedOnEitherSideOfItsStiffeningEndsAsTheRunStraightThrough) {
  const std::string spheres = "compact --np 60 --periodic --seed 4 --quiet --checkpoint-every 5000 ";
  const fs::path straight = dir_ / "straight";
  ASSERT_EQ(runRdem(spheres + "--out " + straight.string()).exitCode, 0);
  const nlohmann::json summary = nlohmann::json::parse(slurp(straight / "summary.json"));
  const long soft = summary.at("steps_soft").get<long>(), total = summary.at("steps").get<long>();
  ASSERT_GT(soft, 5000) << summary.dump();           // a checkpoint before the stiffening
  ASSERT_GT(total, soft + 10000) << summary.dump();  // and after it
  const long before = (soft - 3600) / 100 * 100, after = (soft + total) / 200 * 100;
  // The third: the stiffened phase's record as the first builds with it wrote it, six keys.
  for (const auto& [stopAt, sixKeys] : {std::pair{before, false}, {after, false}, {after, true}}) {
    const fs::path split = dir_ / ("split" + std::to_string(stopAt) + (sixKeys ? "_six_keys" : ""));
    ASSERT_EQ(runRdem(spheres + "--max-steps " + std::to_string(stopAt) + " --out " + split.string()).exitCode, 0);
    const std::string file = (split / "checkpoint.bin").string();
    EXPECT_EQ(rdem::readCheckpoint(file).phase.empty(), stopAt < soft);
    if (sixKeys) {
      rdem::Checkpoint saved = rdem::readCheckpoint(file);
      const nlohmann::json soft = nlohmann::json::parse(saved.phase);
      nlohmann::json old;
      for (const char* key : {"steps", "phi_core", "Z", "Zc", "isostaticity", "mean_overlap_over_d"})
        old[std::string(key) + "_soft"] = soft.at(key);
      saved.phase = old.dump();
      rdem::writeCheckpoint(file, saved);
    }
    const auto o = runRdem("compact --resume " + split.string() + " --max-steps 3000000 --threads 2");
    ASSERT_EQ(o.exitCode, 0) << o.stderrText;
    expectSameResults(straight, split, {"state.toml", "timeseries.csv", "summary.json"});
  }
}

// A resumed compaction's wall_seconds adds the earlier legs' wall time, as the checkpoint
// keeps it: here set to a day, far more than the legs can take.
TEST_F(Resume, ResumedCompactionReportsTheWallTimeOfAllItsLegs) {
  const fs::path split = dir_ / "split";
  ASSERT_EQ(runRdem(kCompaction + "--max-steps 400 --checkpoint-every 200 --out " + split.string()).exitCode, 0);
  const std::string file = (split / "checkpoint.bin").string();
  rdem::Checkpoint saved = rdem::readCheckpoint(file);
  saved.wallSeconds = 86400.0;
  rdem::writeCheckpoint(file, saved);
  const auto o = runRdem("compact --resume " + split.string() + " --max-steps 500");
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  const std::string summary = slurp(split / "summary.json");
  const size_t at = summary.find("\"wall_seconds\": ");
  ASSERT_NE(at, std::string::npos);
  const double wall = std::stod(summary.substr(at + 16));
  EXPECT_GT(wall, 86400.0);
  EXPECT_LT(wall, 86400.0 + 600.0);
}

TEST_F(Resume, RunStoppedAtACheckpointEndsAsTheRunStraightThrough) {
  std::string text = slurp(fs::path(RDEM_SOURCE_DIR) / "examples/hexapods_in_a_box/case.toml");
  const size_t at = text.find("duration = 0.5");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "duration = 0.06");
  const std::string caseFile = write(text, "case.toml");
  const fs::path straight = dir_ / "straight", split = dir_ / "split";
  ASSERT_EQ(runRdem("run " + caseFile + " --quiet --out " + straight.string()).exitCode, 0);
  ASSERT_EQ(
      runRdem("run " + caseFile + " --quiet --max-steps 1500 --checkpoint-every 500 --out " + split.string()).exitCode,
      0);
  fs::remove(caseFile);  // the checkpoint holds the case
  const auto o = runRdem("run --resume " + split.string() + " --quiet --threads 2");
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  expectSameResults(straight, split, {"final_state.toml", "timeseries.csv"});
}

TEST_F(Resume, ChangingThePhysicsOnResumeIsRefusedAndTouchesNothing) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(runRdem(kCompaction + "--max-steps 500 --checkpoint-every 500 --out " + out.string()).exitCode, 0);
  const std::string state = slurp(out / "state.toml"), checkpoint = slurp(out / "checkpoint.bin");
  for (const char* change : {"--np 10", "--mu 0.5", "--pressure 2", "--out elsewhere"}) {
    const auto o = runRdem("compact --resume " + out.string() + " " + change);
    EXPECT_EQ(o.exitCode, 2) << change;
    EXPECT_NE(o.stderrText.find(std::string(change).substr(0, std::string(change).find(' '))), std::string::npos)
        << o.stderrText;
  }
  const auto asRun = runRdem("run --resume " + out.string());
  EXPECT_EQ(asRun.exitCode, 2);
  EXPECT_NE(asRun.stderrText.find("rdem compact"), std::string::npos) << asRun.stderrText;
  const auto missing = runRdem("compact --resume " + (dir_ / "nothing").string());
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.stderrText.find("checkpoint.bin"), std::string::npos) << missing.stderrText;
  EXPECT_EQ(slurp(out / "state.toml"), state);
  EXPECT_EQ(slurp(out / "checkpoint.bin"), checkpoint);
}

// A run killed while it writes a checkpoint (the write is held half done by the test hook
// RDEM_CHECKPOINT_WRITE_PAUSE_MS, so the kill lands in it for certain) leaves the previous
// checkpoint whole; after three such kills and resumes the run still ends as the run
// straight through.
TEST_F(Resume, KilledWhileWritingLeavesThePreviousCheckpointAndStillEndsAsTheRunStraightThrough) {
  const std::string args = "compact --shape sphere --np 300 --seed 9 --quiet --max-steps 3000 ";
  const fs::path straight = dir_ / "straight", killed = dir_ / "killed";
  ASSERT_EQ(runRdem(args + "--out " + straight.string()).exitCode, 0);
  const std::string checkpoint = rdem::checkpointPath(killed.string());
  auto temporary = [&]() -> fs::path {
    if (fs::exists(killed))
      for (const auto& entry : fs::directory_iterator(killed))
        if (entry.path().filename().string().rfind("checkpoint.bin.tmp", 0) == 0) return entry.path();
    return {};
  };
  long lastStep = -1;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::string command = std::string(RDEM_BINARY) + " " +
                                (attempt == 0 ? args + "--checkpoint-every 250 --out " + killed.string()
                                              : "compact --resume " + killed.string() + " --quiet");
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      setenv("RDEM_CHECKPOINT_WRITE_PAUSE_MS", "300", 1);
      execl("/bin/sh", "sh", "-c", ("exec " + command + " >/dev/null 2>&1").c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait for a write in progress while an earlier checkpoint exists, then kill.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    const std::string before = fs::exists(checkpoint) ? slurp(checkpoint) : "";
    while (!(fs::exists(checkpoint) && slurp(checkpoint) != before && !temporary().empty()) &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const fs::path halfWritten = temporary();
    ASSERT_FALSE(halfWritten.empty()) << "no checkpoint was being written within 120 s";
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
    // The half-written file is there, and it is not a checkpoint; the previous one is.
    ASSERT_TRUE(fs::exists(halfWritten));
    EXPECT_ANY_THROW(rdem::decodeCheckpoint(slurp(halfWritten), halfWritten.string()));
    fs::remove(halfWritten);
    long step = -1;
    EXPECT_NO_THROW(step = rdem::readCheckpoint(checkpoint).simulation.step) << "after kill " << attempt;
    EXPECT_GT(step, lastStep) << "each resumed run must get further";
    lastStep = step;
  }
  const auto o = runRdem("compact --resume " + killed.string() + " --quiet");
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  expectSameResults(straight, killed, {"state.toml", "timeseries.csv", "summary.json"});
}

// A sweep skips its finished points (reading their summaries back, null numbers included)
// and resumes an interrupted one from its checkpoint, ending as the point run straight.
TEST_F(Resume, SweepResumesAnInterruptedPointFromItsCheckpoint) {
  const std::string shape = "--shape hexapod --np 40 ";
  const fs::path sweep = dir_ / "sweep", straight = dir_ / "straight";
  ASSERT_EQ(runRdem("sweep " + shape + "--seeds 1 --quiet --alpha 2,3 --max-steps 600 --checkpoint-every 300 --out " +
                    sweep.string())
                .exitCode,
            0);
  fs::remove(sweep / "hexapod_a3_s1" / "summary.json");  // as if killed after its last checkpoint
  const auto o = runRdem("sweep " + shape + "--seeds 1 --alpha 2,3 --max-steps 1200 --out " + sweep.string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_NE(o.stderrText.find("hexapod_a2_s1 already done"), std::string::npos) << o.stderrText;
  EXPECT_NE(o.stderrText.find("resuming " + (sweep / "hexapod_a3_s1").string()), std::string::npos) << o.stderrText;
  ASSERT_EQ(
      runRdem("compact " + shape + "--seed 1 --quiet --alpha 3 --max-steps 1200 --out " + straight.string()).exitCode,
      0);
  expectSameResults(straight, sweep / "hexapod_a3_s1", {"state.toml", "timeseries.csv", "summary.json"});
}

// VTK frames of a resumed run: the series goes on with the frames written before the
// checkpoint, each step once, in order.
TEST_F(Resume, VtkSeriesGoesOnAfterAResume) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(
      runRdem(kCompaction + "--max-steps 1000 --checkpoint-every 500 --vtk-every 400 --out " + out.string()).exitCode,
      0);
  ASSERT_EQ(runRdem("compact --resume " + out.string() + " --max-steps 2000 --quiet").exitCode, 0);
  std::istringstream pvd(slurp(out / "vtk" / "grains.pvd"));
  std::vector<long> steps;
  for (std::string line; std::getline(pvd, line);) {
    const size_t at = line.find("grains_");
    if (at != std::string::npos) steps.push_back(std::stol(line.substr(at + 7, 8)));
  }
  // 0, 400, 800, the end of the first part (1000), then 1200, 1600, 2000 (also the end).
  EXPECT_EQ(steps, (std::vector<long>{0, 400, 800, 1000, 1200, 1600, 2000}));
  for (long s : steps) EXPECT_TRUE(fs::exists(out / "vtk" / rdem::VtkFrameWriter::frameFileName("grains", s))) << s;
}

// A checkpoint written by another build of rdem (tests/io/data/checkpoint_v3_walls.bin: an
// older version of the format, from a -march=native build, whose masses may differ from this
// build's in the last bits) resumes: the masses agree to 1e-9 and the saved ones are kept.
TEST_F(Resume, ACheckpointOfAnotherBuildAndAnOlderFormatResumes) {
  const fs::path dir = dir_ / "older";
  fs::create_directories(dir);
  fs::copy_file(fs::path(RDEM_SOURCE_DIR) / "tests/io/data/checkpoint_v3_walls.bin", dir / "checkpoint.bin");
  const auto o = runRdem("run --resume " + dir.string() + " --max-steps 8500 --quiet");
  EXPECT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_TRUE(fs::exists(dir / "final_state.toml"));
}
