// rdem compact: the paper's radial compaction of Np grains of one shape under a constant
// pressure (section 3.2), with the packing analysis of section 4 in DIR/summary.json.
// Every option is checked before any work is done. `--resume DIR` continues the run saved
// in DIR/checkpoint.bin with the options saved there; only the cadences of output, the
// step limit and the thread count may change. `--continue` resumes or skips the run in --out
// as a sweep does its points (the lines of `rdem sweep --plan`).
#include <omp.h>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/compaction_cli.hpp"
#include "app/ranks.hpp"
#include "app/resume_options.hpp"
#include "io/checkpoint.hpp"
#include "io/input_error.hpp"
#include "run/compaction_run.hpp"
#include "run/interrupt.hpp"
#include "run/sweep_run.hpp"
#include "simulation/setup.hpp"
#include "simulation/simulation.hpp"

namespace rdem {
namespace {

/// The options of the checkpoint in `directory`, with those the command line may change
/// taken from it. Throws InputError.
CompactionOptions resumedOptions(const CLI::App& command, const CompactionOptions& given, const std::string& directory,
                                 const Checkpoint& checkpoint) {
  refuseOptionsFixedByTheCheckpoint(command, checkpointPath(directory));
  if (checkpoint.command != "compact")
    throw InputError(checkpointPath(directory), 0, "command",
                     "this checkpoint belongs to `rdem " + checkpoint.command + "`; resume it with that command");
  CompactionOptions o = CompactionOptions::fromJson(checkpoint.options, checkpointPath(directory));
  auto given_ = [&](const char* name) { return command.get_option(name)->count() > 0; };
  if (given_("--max-steps")) o.maxSteps = given.maxSteps;
  if (given_("--threads")) o.threads = given.threads;
  o.quiet = given.quiet;  // how it reports is not saved: a resumed run talks unless told not to
  if (given_("--checkpoint-every")) o.checkpointEvery = given.checkpointEvery;
  if (given_("--progress-interval")) o.progressInterval = given.progressInterval;
  if (given_("--vtk-every")) o.vtkEvery = given.vtkEvery;
  if (given_("--vtk-resolution")) o.vtkResolution = given.vtkResolution;
  o.outDirectory = directory;
  return o;
}

void logPoint(const std::string& what) { std::cerr << "rdem compact: " << what << "\n"; }

}  // namespace

Command addCompactCommand(CLI::App& app) {
  auto* c = app.add_subcommand("compact", "radial compaction under constant pressure (paper, section 3.2)");
  auto options = std::make_shared<CompactionOptions>();
  auto resume = std::make_shared<std::string>();
  addCompactionOptions(*c, *options, /*withAlphaList=*/false);
  auto* resumeOption = c->add_option(
      "--resume", *resume,
      "continue the run saved in DIR/checkpoint.bin (written with --checkpoint-every) and write its results in DIR");
  auto continueRun = std::make_shared<bool>(false);
  c->add_flag("--continue", *continueRun,
              "if --out holds this run's summary, print it and stop; if it holds its checkpoint, resume from it; "
              "else start (a line of rdem sweep --plan)")
      ->excludes(resumeOption);
  return {c,
          [c, options, resume, continueRun]() {
            CompactionRun run;
            Checkpoint checkpoint;
            try {
              if (resume->empty()) {
                run = options->toRun(options->alpha, options->seed, options->outDirectory);
              } else {
                checkpoint = readCheckpoint(checkpointPath(*resume));
                const CompactionOptions o = resumedOptions(*c, *options, *resume, checkpoint);
                run = o.toRun(o.alpha, o.seed, *resume);
                run.resume = &checkpoint;
              }
            } catch (const InputError& e) {
              std::cerr << "rdem: error: " << e.what() << std::endl;
              return kExitBadInput;
            }
            omp_set_num_threads(run.threads);
            if (rankCount() > 1) {  // mpirun -n N rdem compact: each phase over the ranks, rank 0 writes
              run.systemOf = steppedSystemOf;
              run.writes = thisRank() == 0;
              run.fromWriter = [](bool yes) { return largestOverRanks(yes ? 1 : 0) != 0; };
            }
            installInterruptHandlers();
            try {
              const CompactionSummary s = *continueRun ? runSweepPoint(run, logPoint) : runCompaction(run);
              if (!run.quiet && run.writes) std::cout << toJson(s);
            } catch (const Interrupted& e) {
              std::cerr << "\nrdem: " << e.what() << std::endl;
              return e.exitCode();
            } catch (const CaseSetUpError& e) {  // --np beyond the machine, or a region too small
              std::cerr << "rdem: error: <command line>: option '--np': " << e.what() << std::endl;
              return kExitBadInput;
            } catch (const SimulationError& e) {
              return endEveryRank(kExitSimulationFailed, std::string("\nrdem: compaction stopped: ") + e.what());
            } catch (const std::invalid_argument& e) {
              std::cerr << "rdem: error: " << checkpointPath(*resume) << ": " << e.what() << std::endl;
              return kExitBadInput;
            } catch (const std::exception& e) {
              std::cerr << "rdem: error: " << e.what() << std::endl;
              return kExitBadInput;
            }
            return kExitSuccess;
          },
          /*overRanks=*/true};
}

}  // namespace rdem
