// rdem sweep: one compaction per aspect ratio (and seed) into DIR/<shape>_a<alpha>_s<seed>/,
// skipping the points whose summary.json already exists (so an interrupted sweep resumes),
// then DIR/sweep.csv (one row per point) and DIR/figure4.png (tools/figure4.py: Phi, Z and
// Zc against eta = 1 - 1/alpha with the fit of eq. 7).
#include <omp.h>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "app/compaction_cli.hpp"
#include "app/pvpython.hpp"
#include "app/tool_path.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/input_error.hpp"
#include "run/interrupt.hpp"
#include "simulation/setup.hpp"
#include "simulation/simulation.hpp"

namespace rdem {
namespace {

std::string pointName(const std::string& shape, double alpha, std::uint64_t seed) {
  std::ostringstream name;
  name << shape << "_a" << alpha << "_s" << seed;
  return name.str();
}

int runSweep(const CompactionOptions& options) {
  namespace fs = std::filesystem;
  std::vector<CompactionRun> runs;
  try {
    for (double alpha : options.alphas)
      for (std::uint64_t seed : options.seeds)
        runs.push_back(options.toRun(
            alpha, seed, (fs::path(options.outDirectory) / pointName(options.shapeLabel(), alpha, seed)).string()));
  } catch (const InputError& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  }
  omp_set_num_threads(options.threads);
  installInterruptHandlers();
  std::vector<CompactionSummary> rows;
  for (const CompactionRun& run : runs) {
    const std::string summary = (fs::path(run.outDirectory) / "summary.json").string();
    try {
      if (fs::exists(summary)) {
        rows.push_back(readSummary(summary));
        if (!options.quiet) std::cerr << "rdem sweep: " << run.outDirectory << " already done, skipped\n";
        continue;
      }
      // A point interrupted after a checkpoint goes on from it.
      const std::string checkpointFile = checkpointPath(run.outDirectory);
      Checkpoint checkpoint;
      CompactionRun point = run;
      if (fs::exists(checkpointFile)) {
        checkpoint = readCheckpoint(checkpointFile);
        if (CompactionOptions::fromJson(checkpoint.options, checkpointFile).physicsJson() !=
            CompactionOptions::fromJson(run.optionsJson, checkpointFile).physicsJson())
          throw InputError(checkpointFile, 0, "options",
                           "saved by a sweep with other options; remove it or run the sweep with the same options");
        point.resume = &checkpoint;
      }
      if (!options.quiet)
        std::cerr << "rdem sweep: " << (point.resume ? "resuming " : "running ") << run.outDirectory << "\n";
      rows.push_back(runCompaction(point));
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
  std::ostringstream csv;
  for (size_t k = 0; k < sweepColumns().size(); ++k) csv << (k ? "," : "") << sweepColumns()[k];
  csv << "\n";
  for (const CompactionSummary& s : rows) csv << sweepRow(s) << "\n";
  const std::string csvPath = (fs::path(options.outDirectory) / "sweep.csv").string();
  writeFileAtomically(csvPath, csv.str());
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
  return {c, [options]() { return runSweep(*options); }};
}

}  // namespace rdem
