// rdem sweep --plan / --collect (app/sweep_plan.hpp): the plan's lines give back each point's
// options exactly (SweepPlan, unit), and run by GNU parallel two at a time they make the same
// points, bit for bit, as the sweep run in one process, a point killed and rerun included, a
// line run twice at once included (SweepOnAScheduler, validation: the binary and parallel).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/sweep_plan.hpp"
#include "run/sweep_run.hpp"
#include "support/file_text.hpp"
#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

namespace fs = std::filesystem;
using rdem::support::runRdem;

namespace {

std::string slurp(const fs::path& p) { return rdem::support::fileText(p); }

std::vector<std::string> lines(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A sweep's CSV without the columns that depend on the machine or the run's legs.
std::string withoutCosts(const fs::path& csv) {
  const std::vector<std::string> rows = lines(slurp(csv));
  std::vector<bool> keep;
  std::string out;
  for (size_t r = 0; r < rows.size(); ++r) {
    std::istringstream cells(rows[r]);
    size_t column = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++column) {
      if (r == 0) keep.push_back(cell != "threads" && cell != "wall_seconds" && cell != "grain_steps_per_second");
      if (column < keep.size() && keep[column]) out += cell + ",";
    }
    out += "\n";
  }
  return out;
}

class SweepOnAScheduler : public rdem::support::ScratchDirectoryTest {
 protected:
  const std::string sweep_ = "sweep --shape hexapod --alpha 1.5,2 --seeds 1,2 --np 30 --mu 0.2 --quiet ";
  // GNU parallel (Debian's `parallel`), two jobs at a time, each line of the plan a job.
  static int parallel(const fs::path& plan) {
    const std::string command = "parallel --will-cite -j 2 < " + plan.string() + " > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // The final states (but the folder each names for its continuation) and the tables.
  static std::string stateOf(const fs::path& point) {
    std::string out;
    for (const std::string& line : lines(slurp(point / "state.toml")))
      if (line.find("directory =") == std::string::npos) out += line + "\n";
    return out;
  }
  void expectSamePoints(const fs::path& a, const fs::path& b) {
    for (const char* point : {"hexapod_a1.5_s1", "hexapod_a1.5_s2", "hexapod_a2_s1", "hexapod_a2_s2"}) {
      ASSERT_TRUE(fs::exists(b / point / "state.toml")) << point;
      EXPECT_EQ(stateOf(a / point), stateOf(b / point)) << point;
    }
    EXPECT_EQ(withoutCosts(a / "sweep.csv"), withoutCosts(b / "sweep.csv"));
  }
};

}  // namespace

TEST(SweepPlan, ALinesArgumentsGiveThePointsOptionsBack) {
  rdem::CompactionOptions point;
  point.shape.kind = "hexapod";
  point.alpha = 2.5;
  point.seed = 7;
  point.np = 123;
  point.mu = 0.1;  // not exact in binary: the shortest decimal must read back to the same double
  point.periodic = true;
  point.frictionRule = "spring";
  point.stiffen = 1.0;
  point.outDirectory = "/tmp/a folder with 'quotes'/hexapod_a2.5_s7";
  const std::vector<std::string> args = rdem::compactArguments(point);
  EXPECT_EQ(args.front(), "--shape");
  EXPECT_EQ(args.back(), "--continue");
  const auto has = [&](const std::string& flag, const std::string& value) {
    for (size_t k = 0; k + 1 < args.size(); ++k)
      if (args[k] == flag && args[k + 1] == value) return true;
    return false;
  };
  EXPECT_TRUE(has("--mu", "0.1"));
  EXPECT_TRUE(has("--stiffen", "1"));
  EXPECT_TRUE(has("--out", point.outDirectory));
  EXPECT_NE(std::find(args.begin(), args.end(), "--periodic"), args.end());
  // The shell line quotes what needs it.
  const std::string plan = rdem::sweepPlan("/usr/bin/rdem", {point}, 0);
  EXPECT_NE(plan.find("--out '/tmp/a folder with '\\''quotes'\\''/hexapod_a2.5_s7'"), std::string::npos) << plan;
  EXPECT_NE(plan.find("--checkpoint-every 10000"), std::string::npos) << plan;
}

TEST(SweepPlan, EverySweepPointHasItsLine) {
  rdem::CompactionOptions sweep;
  sweep.shape.kind = "pentagon";
  sweep.alphas = {2.0, 5.0};
  sweep.seeds = {1, 2, 3};
  sweep.outDirectory = (fs::temp_directory_path() / ("rdem_plan_" + std::to_string(::getpid()))).string();
  std::vector<rdem::CompactionOptions> points;
  for (const rdem::CompactionRun& run : rdem::sweepPoints(sweep))
    points.push_back(rdem::CompactionOptions::fromJson(run.optionsJson, "<sweep>"));
  const std::vector<std::string> planLines = lines(rdem::sweepPlan("rdem", points, 5000));
  ASSERT_EQ(planLines.size(), 6u);
  EXPECT_NE(planLines[0].find("--alpha 2 --seed 1"), std::string::npos) << planLines[0];
  EXPECT_NE(planLines[5].find("--alpha 5 --seed 3"), std::string::npos) << planLines[5];
  EXPECT_NE(planLines[5].find("pentagon_a5_s3 --continue"), std::string::npos) << planLines[5];
  fs::remove_all(sweep.outDirectory);
}

// The plan run by GNU parallel, then --collect: the points and sweep.csv of the sweep run in
// one process (but its costs).
TEST_F(SweepOnAScheduler, ThePlanRunByParallelMakesTheSweepsPoints) {
  const fs::path together = dir_ / "together", planned = dir_ / "planned", plan = dir_ / "plan.txt";
  ASSERT_EQ(runRdem(sweep_ + "--out " + together.string()).exitCode, 0);
  ASSERT_EQ(runRdem(sweep_ + "--out " + planned.string() + " --plan " + plan.string()).exitCode, 0);
  EXPECT_EQ(lines(slurp(plan)).size(), 4u);
  EXPECT_FALSE(fs::exists(planned / "sweep.csv"));
  const auto early = runRdem(sweep_ + "--out " + planned.string() + " --collect");
  EXPECT_EQ(early.exitCode, 2);
  EXPECT_NE(early.stderrText.find("4 of 4 points have no summary.json"), std::string::npos) << early.stderrText;
  EXPECT_FALSE(fs::exists(planned / "sweep.csv"));
  ASSERT_EQ(parallel(plan), 0);
  const auto collected = runRdem(sweep_ + "--out " + planned.string() + " --collect");
  ASSERT_EQ(collected.exitCode, 0) << collected.stderrText;
  expectSamePoints(together, planned);
  EXPECT_TRUE(fs::exists(planned / "figure4.png"));
  // Run again, the plan finds every point done and changes nothing.
  const std::string state = slurp(planned / "hexapod_a2_s2" / "state.toml");
  ASSERT_EQ(parallel(plan), 0);
  EXPECT_EQ(slurp(planned / "hexapod_a2_s2" / "state.toml"), state);
}

// A point killed (SIGKILL) after its first checkpoint resumes from it when the plan runs again,
// and a line given twice at once runs once: the second waits on the folder's lock, then finds
// the point done. The plan's lines talk (no --quiet), so that what each did can be read.
TEST_F(SweepOnAScheduler, AKilledPointResumesAndALineRunTwiceAtOnceRunsOnce) {
  const fs::path together = dir_ / "together", planned = dir_ / "planned", plan = dir_ / "plan.txt";
  ASSERT_EQ(runRdem(sweep_ + "--out " + together.string()).exitCode, 0);
  std::string talking = sweep_;
  talking.erase(talking.find("--quiet"), 8);
  ASSERT_EQ(runRdem(talking + "--checkpoint-every 500 --out " + planned.string() + " --plan " + plan.string()).exitCode,
            0);
  const std::vector<std::string> planLines = lines(slurp(plan));
  ASSERT_EQ(planLines.size(), 4u);
  const fs::path first = planned / "hexapod_a1.5_s1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + planLines[0] + " >/dev/null 2>&1").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(first / "checkpoint.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the point ended before it was killed";
  ASSERT_FALSE(fs::exists(first / "summary.json"));
  // The plan again, its last line given twice first: parallel starts those two side by side.
  const fs::path twice = dir_ / "plan_twice.txt";
  std::ofstream(twice) << planLines[3] << "\n"
                       << planLines[3] << "\n"
                       << planLines[0] << "\n"
                       << planLines[1] << "\n"
                       << planLines[2] << "\n";
  const fs::path log = dir_ / "parallel.err";
  const int o =
      std::system(("parallel --will-cite -j 2 < " + twice.string() + " > /dev/null 2> " + log.string()).c_str());
  ASSERT_EQ(WIFEXITED(o) ? WEXITSTATUS(o) : -1, 0) << slurp(log);
  const std::string said = slurp(log);
  EXPECT_NE(said.find("resuming " + first.string()), std::string::npos) << said;
  EXPECT_NE(said.find("working in " + (planned / "hexapod_a2_s2").string() + "; waiting"), std::string::npos) << said;
  EXPECT_NE(said.find((planned / "hexapod_a2_s2").string() + " already done, skipped"), std::string::npos) << said;
  ASSERT_EQ(runRdem(sweep_ + "--out " + planned.string() + " --collect").exitCode, 0);
  expectSamePoints(together, planned);
}

// examples/cluster/sweep_array.sbatch run as Slurm runs a job array's tasks (one process per
// task, SLURM_ARRAY_TASK_ID from 1): each task runs its line of the plan; a task beyond the
// plan is refused.
TEST_F(SweepOnAScheduler, TheSlurmArrayScriptRunsTheLineOfItsTask) {
  const fs::path together = dir_ / "together", planned = dir_ / "planned", plan = dir_ / "plan.txt";
  ASSERT_EQ(runRdem(sweep_ + "--out " + together.string()).exitCode, 0);
  ASSERT_EQ(runRdem(sweep_ + "--out " + planned.string() + " --plan " + plan.string()).exitCode, 0);
  const std::string script = std::string(RDEM_SOURCE_DIR) + "/examples/cluster/sweep_array.sbatch";
  const auto task = [&](int id) {
    const std::string command =
        "SLURM_ARRAY_TASK_ID=" + std::to_string(id) + " bash " + script + " " + plan.string() + " > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  for (int id = 1; id <= 4; ++id) ASSERT_EQ(task(id), 0) << "task " << id;
  EXPECT_EQ(task(5), 2);
  ASSERT_EQ(runRdem(sweep_ + "--out " + planned.string() + " --collect").exitCode, 0);
  expectSamePoints(together, planned);
}
