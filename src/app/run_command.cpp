// rdem run CASE: read and check the case (rdem's TOML, or a Rockable conf recognised by its
// first word), build the system, integrate for the requested duration, write the time
// series and the final state (also as a Rockable run folder with --rockable). `--resume DIR` continues
// the run saved in DIR/checkpoint.bin (which holds the case itself, so the original file
// may have changed or gone); only the cadences of output, the step limit and the thread
// count may then change.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "analysis/contact_counts.hpp"
#include "analysis/packing_fraction.hpp"
#include "app/commands.hpp"
#include "app/ranks.hpp"
#include "app/resume_options.hpp"
#include "io/atomic_file.hpp"
#include "io/case_format.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/earlier_run.hpp"
#include "io/input_error.hpp"
#include "io/rockable/rockable_export.hpp"
#include "io/state_writer.hpp"
#include "io/time_step_check.hpp"
#include "io/vtk/vtk_frame_writer.hpp"
#include "run/checkpoint_observer.hpp"
#include "run/interrupt.hpp"
#include "run/progress_observer.hpp"
#include "run/run_checkpoint.hpp"
#include "run/run_loop.hpp"
#include "run/timeseries_observer.hpp"
#include "run/vtk_observer.hpp"
#include "simulation/setup.hpp"

namespace rdem {
namespace {

struct RunOptions {
  std::string caseFile, outDirectory, resumeDirectory, format = "auto";
  bool quiet = false, rockable = false, allowLargeTimeStep = false;
  int threads = 0;
  long maxSteps = 0;
  long checkpointEvery = 0;
  double progressInterval = 5.0;
  long vtkEvery = -1;      ///< -1: [output] vtk_every of the case
  int vtkResolution = -1;  ///< -1: [output] vtk_resolution of the case
};

constexpr const char* kRockableSubdirectory = "rockable";

struct Prepared {
  CaseDescription c;
  std::string directory;
  std::string caseText;  ///< the case at its start, for checkpoints
};

/// Reads the case (or the checkpoint), sets the simulation up. Throws InputError,
/// SimulationError (inadmissible initial state) or std::invalid_argument (a checkpoint that
/// does not fit its case).
Prepared prepare(const CLI::App& command, RunOptions& o, Simulation& sim) {
  Prepared p;
  if (o.resumeDirectory.empty()) {
    if (o.caseFile.empty()) throw InputError("<command line>", 0, "case", "a case file is needed (or --resume DIR)");
    LoadedCase loaded = readCase(o.caseFile, caseFormatFromName(o.format));
    p.c = std::move(loaded.description);
    if (!o.quiet)
      for (const std::string& w : loaded.warnings) std::cerr << "rdem: warning: " << w << "\n";
    p.directory = o.outDirectory.empty() ? p.c.output.directory : o.outDirectory;
    setUpSimulation(p.c, sim);
    checkTimeStep(p.c, sim, loaded.timeStepKey, o.allowLargeTimeStep);
    p.c.allowLargeTimeStep = p.c.allowLargeTimeStep || o.allowLargeTimeStep;
    sim.initialize();
    // The export checks its input (shape names) now, so that a refusal comes before any output.
    if (o.rockable) makeRockableExport(sim, p.c);
    p.caseText = formatState(sim, p.c);
    return p;
  }
  refuseOptionsFixedByTheCheckpoint(command, checkpointPath(o.resumeDirectory));
  const std::string file = checkpointPath(o.resumeDirectory);
  const RunCheckpointOptions saved = restoreRunCheckpoint(file, readCheckpoint(file), p.c, sim);
  p.caseText = saved.caseText;
  o.caseFile = saved.caseFile;
  // --max-steps is not inherited: a resumed run goes on to the case's duration unless told.
  if (command.get_option("--checkpoint-every")->count() == 0) o.checkpointEvery = saved.checkpointEvery;
  if (command.get_option("--progress-interval")->count() == 0) o.progressInterval = saved.progressInterval;
  if (command.get_option("--threads")->count() == 0) o.threads = saved.threads;
  o.rockable = saved.rockable;
  p.directory = o.resumeDirectory;
  return p;
}

/// Prepares the run (prepare()), and where `writes`, its output directory and VTK writer;
/// prints an error and returns its exit code, or kExitSuccess.
int prepareRun(const CLI::App& command, RunOptions& options, Simulation& sim, Prepared& p,
               std::optional<VtkFrameWriter>& vtk, bool writes) {
  try {
    p = prepare(command, options, sim);
    if (options.vtkEvery >= 0) p.c.output.vtkEvery = options.vtkEvery;
    if (options.vtkResolution != -1) p.c.output.vtkResolution = options.vtkResolution;
    if (!writes) return kExitSuccess;
    prepareOutputDirectory(p.directory);
    if (options.resumeDirectory.empty() && clearEarlierRun(p.directory, "run") && !options.quiet)
      std::cerr << "rdem: " << p.directory << " held an earlier run's results: removed\n";
    if (p.c.output.vtkEvery > 0) {
      vtk.emplace((std::filesystem::path(p.directory) / "vtk").string(), sim, p.c.output.vtkEvery,
                  p.c.output.vtkResolution);
      if (!options.resumeDirectory.empty()) vtk->resumeAfter(sim.stepCount());
    }
  } catch (const InputError& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const CaseSetUpError& e) {
    std::cerr << "rdem: error: " << InputError(options.caseFile, e.line, e.key, e.what()).what() << std::endl;
    return kExitBadInput;
  } catch (const SimulationError& e) {
    std::cerr << "rdem: error: " << options.caseFile << ": the initial state is not admissible: " << e.what()
              << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "rdem: error: "
              << (options.resumeDirectory.empty() ? "" : checkpointPath(options.resumeDirectory) + ": ") << e.what()
              << std::endl;
    return kExitBadInput;
  }
  return kExitSuccess;
}

int runCase(const CLI::App& command, RunOptions options) {
  auto bad = [](const std::string& option, const std::string& why) {
    std::cerr << "rdem: error: <command line>: option '" << option << "': " << why << std::endl;
    return kExitBadInput;
  };
  if (options.threads < 0 || options.threads > kMaxThreads)
    return bad("--threads", "must be in [1, " + std::to_string(kMaxThreads) + "]");
  if (options.maxSteps < 0) return bad("--max-steps", "must be >= 0 (0: the case's duration decides)");
  if (options.checkpointEvery < 0) return bad("--checkpoint-every", "must be >= 0 (0: no checkpoints)");
  if (!(options.progressInterval > 0.0)) return bad("--progress-interval", "must be > 0");
  if (options.vtkEvery < -1) return bad("--vtk-every", "must be >= 0");
  if (options.vtkResolution != -1 &&
      (options.vtkResolution < kMinimumMeshResolution || options.vtkResolution > kMaximumMeshResolution))
    return bad("--vtk-resolution", "must be in [" + std::to_string(kMinimumMeshResolution) + ", " +
                                       std::to_string(kMaximumMeshResolution) + "]");
  Simulation sim;
  Prepared p;
  std::optional<VtkFrameWriter> vtk;  // frames at the start, every vtk_every steps, at the end
  // Over MPI ranks every rank reads the case (or the checkpoint) and meets the same errors;
  // rank 0 alone prepares the output directory, and any rank's error stops them all.
  const bool writes = thisRank() == 0;
  const int setUp = largestOverRanks(prepareRun(command, options, sim, p, vtk, writes));
  if (setUp != kExitSuccess) return setUp;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const CaseDescription& c = p.c;
  const bool resumed = !options.resumeDirectory.empty();

  const auto path = [&](const char* name) { return (std::filesystem::path(p.directory) / name).string(); };
  // The case's duration counts from its start (start_step), also when resumed.
  const long endStep = caseEndStep(c, sim.timeStep());
  const long lastStep = options.maxSteps > 0 ? std::min(endStep, c.startStep + options.maxSteps) : endStep;
  if (!options.quiet)
    std::cerr << "rdem: " << sim.grains().size() << " grains, " << sim.shapes().size() << " shape(s), time step "
              << sim.timeStep() << " (shortest collision time " << sim.shortestCollisionTime() << "), steps "
              << sim.stepCount() << " to " << lastStep
              << (resumed ? ", resumed from " + checkpointPath(p.directory) : "")
              << (rankCount() > 1 ? ", on " + std::to_string(rankCount()) + " MPI ranks" : "") << "\n";
  const double grainVolume = totalGrainVolume(sim);
  RunCheckpointOptions saved{options.caseFile,         p.caseText,      options.maxSteps, options.checkpointEvery,
                             options.progressInterval, options.threads, options.rockable};
  const std::string optionsJson = saved.toJson();
  std::unique_ptr<SteppedSystem> system;
  try {
    system = steppedSystemOf(sim);  // collective over MPI ranks
  } catch (const std::invalid_argument& e) {
    std::cerr << "rdem: error: " << options.caseFile << ": " << e.what() << std::endl;
    return kExitBadInput;
  }
  RunLoop loop(*system, lastStep);
  if (system->observes()) {
    loop.add<TimeSeriesObserver>(path("timeseries.csv"), sim, resumed,
                                 Trigger::everySteps(c.output.every, c.startStep).orElse(Trigger::atStep(endStep)));
    if (vtk) loop.add<VtkObserver>(std::move(*vtk), c.output.vtkEvery);
    loop.add<CheckpointObserver>(checkpointPath(p.directory), options.checkpointEvery, [&](const Simulation& sim) {
      return Checkpoint{"run", optionsJson, sim.restartState(), {}};
    });
    loop.add<ProgressObserver>(options.quiet, options.progressInterval, Trigger::everySteps(1),
                               [&](const Simulation& sim, const RunControl& loop) {
                                 const long step = sim.stepCount();
                                 const double rate = (step - loop.firstStep()) / loop.elapsedSeconds();
                                 const double kinetic = sim.kineticEnergy(), elastic = sim.elasticEnergy();
                                 std::ostringstream line;
                                 line.precision(4);
                                 line << "step " << step << "  t " << sim.time();
                                 if (sim.hasPressureSphere())
                                   line << "  phi " << grainVolume / sim.pressureSphere().volume();
                                 line << "  Ekin/Eel " << (elastic > 0 ? kinetic / elastic : INFINITY) << "  contacts "
                                      << sim.grainContacts().size() << "  " << rate << " steps/s  "
                                      << formatDuration((loop.lastStep() - step) / rate) << " left";
                                 return line.str();
                               });
  }
  installInterruptHandlers();
  RunOutcome outcome;
  try {
    outcome = loop.run();
  } catch (const SimulationError& e) {
    return endEveryRank(kExitSimulationFailed, std::string("rdem: simulation stopped: ") + e.what());
  }
  if (outcome.end == RunEnd::Interrupted) {
    // As `rdem compact`: the run is saved, no final state is written (run/interrupt.hpp).
    const Interrupted stopped(outcome.signal, interruptedMessage(outcome.signal, sim.stepCount(), p.directory, "run") +
                                                  (rankCount() > 1 ? " (on any number of MPI ranks)" : ""));
    std::cerr << "\nrdem: " << stopped.what() << std::endl;
    return stopped.exitCode();
  }
  if (!writes) return kExitSuccess;
  CaseDescription forState = c;
  forState.output.directory = p.directory;
  writeState(path("final_state.toml"), sim, forState);
  std::string rockableFiles;
  if (options.rockable) {
    const RockableExport exported = makeRockableExport(sim, c);
    for (const std::string& d : exported.dropped) std::cerr << "rdem: warning: Rockable export: dropped " << d << "\n";
    for (const std::string& f : writeRockableExport(path(kRockableSubdirectory), exported)) rockableFiles += ", " + f;
  }
  const double elapsed = loop.elapsedSeconds();
  if (!options.quiet) {
    const ContactCounts n = countContacts(sim);
    std::cout << "rdem: " << (sim.stepCount() < endStep ? "stopped by --max-steps" : "done") << ", t = " << sim.time()
              << " after " << outcome.steps << " steps in " << elapsed << " s\n"
              << "  kinetic energy " << sim.kineticEnergy() << ", elastic energy " << sim.elasticEnergy() << "\n"
              << "  contacts: " << n.grainGrain << " between grains (vertex-vertex " << n.of(ContactKind::VertexVertex)
              << ", vertex-edge " << n.of(ContactKind::VertexEdge) << ", vertex-face " << n.of(ContactKind::VertexFace)
              << ", edge-edge " << n.of(ContactKind::EdgeEdge) << "), " << n.grainWall << " with walls\n"
              << "  Verlet lists rebuilt " << sim.neighborListBuilds() << " times (skin " << sim.neighborSkin() << ")\n"
              << "  wrote " << path("timeseries.csv") << ", " << path("final_state.toml") << rockableFiles << std::endl;
  }
  return kExitSuccess;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto* c = app.add_subcommand("run", "run a simulation described by a TOML case file or a Rockable conf");
  auto options = std::make_shared<RunOptions>();
  c->add_option("case", options->caseFile, "the case file (TOML, or a Rockable conf; see the README)");
  c->add_option("--format", options->format,
                "auto (a file starting with the word Rockable is a Rockable conf), toml or rockable");
  c->add_flag("--rockable", options->rockable,
              "also write the final state as a Rockable run folder, DIR/rockable/{conf0,shapes.shp,drivingSystem.txt}");
  c->add_option("--out", options->outDirectory, "output directory (default: [output] directory of the case)");
  c->add_flag("--quiet", options->quiet, "print nothing but errors (no warnings, no progress)");
  c->add_flag("--allow-large-time-step", options->allowLargeTimeStep,
              "run a time step above a fifth of the shortest collision time (refused otherwise)");
  c->add_option("--threads", options->threads,
                "OpenMP threads (default 1, or OMP_NUM_THREADS); results do not depend on it");
  c->add_option("--max-steps", options->maxSteps,
                "stop after this many steps from the case's start (0: its duration decides)");
  c->add_option("--checkpoint-every", options->checkpointEvery,
                "steps between two checkpoints in DIR/checkpoint.bin (0: none); one is also written at the end");
  c->add_option("--progress-interval", options->progressInterval,
                "seconds between two progress lines in a log or a pipe")
      ->capture_default_str();
  c->add_option("--vtk-every", options->vtkEvery,
                "steps between VTK frames in DIR/vtk (default: [output] vtk_every; 0: none)");
  c->add_option("--vtk-resolution", options->vtkResolution,
                "segments around a grain's spheres and cylinders in VTK frames (default: [output] vtk_resolution)");
  c->add_option("--resume", options->resumeDirectory,
                "continue the run saved in DIR/checkpoint.bin and write its results in DIR");
  return {c, [c, options]() { return runCase(*c, *options); }, /*overRanks=*/true};
}

}  // namespace rdem
