// rdem sweep: one compaction per aspect ratio (and seed) into DIR/<shape>_a<alpha>_s<seed>/,
// skipping the points whose summary.json already exists (so an interrupted sweep resumes),
// then DIR/sweep.csv (one row per point) and DIR/figure4.png (tools/figure4.py: Phi, Z and
// Zc against eta = 1 - 1/alpha with the fit of eq. 7). With --plan FILE it runs nothing and
// writes one `rdem compact ... --continue` line per point instead (app/sweep_plan.hpp), for a
// scheduler; --collect then makes the table and the figure from the points' summaries.
#include <omp.h>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/compaction_cli.hpp"
#include "app/pvpython.hpp"
#include "app/sweep_plan.hpp"
#include "app/tool_path.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "run/interrupt.hpp"
#include "run/sweep_run.hpp"
#include "simulation/setup.hpp"
#include "simulation/simulation.hpp"

namespace rdem {
namespace {

void logPoint(const std::string& what) { std::cerr << "rdem sweep: " << what << "\n"; }

struct SweepMode {
  std::string planFile;  ///< --plan FILE: write the plan, run nothing
  bool collect = false;  ///< --collect: the table from the points' summaries, run nothing
};

int writePlan(const CompactionOptions& options, const std::vector<CompactionRun>& runs, const std::string& file) {
  std::vector<CompactionOptions> points;
  for (const CompactionRun& run : runs) points.push_back(CompactionOptions::fromJson(run.optionsJson, "<sweep>"));
  writeFileAtomically(file, sweepPlan(thisExecutable(), points, options.checkpointEvery));
  if (!options.quiet)
    std::cout << "rdem sweep: wrote " << file << " (" << runs.size()
              << " points, one command each; then the same sweep with --collect)\n";
  return kExitSuccess;
}

int runSweep(const CompactionOptions& options, const SweepMode& mode) {
  namespace fs = std::filesystem;
  std::vector<CompactionRun> runs;
  std::vector<CompactionSummary> rows;
  try {
    runs = sweepPoints(options);
    if (!mode.planFile.empty()) return writePlan(options, runs, mode.planFile);
    if (mode.collect) rows = collectSweepPoints(runs);
  } catch (const InputError& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  }
  omp_set_num_threads(options.threads);
  installInterruptHandlers();
  for (const CompactionRun& run : runs) {
    if (mode.collect) break;
    try {
      rows.push_back(runSweepPoint(run, options.quiet ? nullptr : logPoint));
    } catch (const Interrupted& e) {
      // The point is saved; the sweep stops here (its later points and sweep.csv wait
      // for the same sweep command, which resumes the point and skips the finished ones).
      std::cerr << "\nrdem sweep: " << e.what() << "; rerun the sweep to go on" << std::endl;
      return e.exitCode();
    } catch (const CaseSetUpError& e) {  // --np beyond the machine, or a region too small
      std::cerr << "rdem: error: <command line>: option '--np': " << e.what() << std::endl;
      return kExitBadInput;
    } catch (const SimulationError& e) {
      std::cerr << "rdem sweep: " << run.outDirectory << " failed: " << e.what() << std::endl;
      return kExitSimulationFailed;
    } catch (const std::exception& e) {
      std::cerr << "rdem: error: " << e.what() << std::endl;
      return kExitBadInput;
    }
  }
  const std::string csvPath = writeSweepTable(options.outDirectory, rows);
  const std::string png = (fs::path(options.outDirectory) / "figure4.png").string();
  std::string script;
  try {
    script = toolPath("figure4.py");
  } catch (const std::exception& e) {
    std::cerr << "rdem sweep: wrote " << csvPath << " but not the figure: " << e.what() << "\n";
    return kExitSimulationFailed;
  }
  const std::string command =
      "/usr/bin/python3 " + shellQuoted(script) + " --out " + shellQuoted(png) + " " + shellQuoted(csvPath);
  if (std::system(command.c_str()) != 0) {
    std::cerr << "rdem sweep: wrote " << csvPath << " but the figure failed (" << command << ")\n";
    return kExitSimulationFailed;
  }
  if (!options.quiet) std::cout << "rdem sweep: wrote " << csvPath << " and " << png << "\n";
  return kExitSuccess;
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
  auto* c = app.add_subcommand("sweep", "compactions over a list of aspect ratios, sweep.csv and figure4.png");
  auto options = std::make_shared<CompactionOptions>();
  options->outDirectory = "sweep";
  addCompactionOptions(*c, *options, /*withAlphaList=*/true);
  auto mode = std::make_shared<SweepMode>();
  auto* plan = c->add_option("--plan", mode->planFile,
                             "run nothing: write FILE, one `rdem compact ... --continue` command per point (for GNU "
                             "parallel or a Slurm job array; README, \"Sweeps on a cluster\")");
  c->add_flag("--collect", mode->collect,
              "run nothing: sweep.csv and figure4.png from the points' summaries (after the plan's commands)")
      ->excludes(plan);
  return {c, [options, mode]() { return runSweep(*options, *mode); }};
}

}  // namespace rdem
