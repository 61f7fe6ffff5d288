#include "run/compaction_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/packing_fraction.hpp"
#include "analysis/stress_fabric.hpp"
#include "io/atomic_file.hpp"
#include "io/directory_lock.hpp"
#include "io/earlier_run.hpp"
#include "io/input_error.hpp"
#include "physics/net_motion.hpp"
#include "run/checkpoint_observer.hpp"
#include "run/compaction_summary_observer.hpp"
#include "run/interrupt.hpp"
#include "run/progress_observer.hpp"
#include "run/run_loop.hpp"
#include "run/stop_observer.hpp"
#include "run/timeseries_observer.hpp"
#include "run/vtk_observer.hpp"
#include "simulation/setup.hpp"

namespace rdem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

void logWaiting(const std::string& directory) {
  std::cerr << "rdem compact: another rdem process is working in " << directory << "; waiting for it\n";
}

// A checkpoint's phase: empty in the soft phase; in the stiffened one, the soft phase's
// summary (its analysis when it met the criterion), which the final summary reports beside
// its own.
std::string phaseJson(const CompactionSummary* softPhase) { return softPhase ? toJson(*softPhase) : ""; }

// The first builds with the stiffening phase (704fd2b to 7a4eb2a) wrote its record as six
// keys; their checkpoints still resume.
CompactionSummary softPhaseOfSixKeys(const nlohmann::json& j) {
  CompactionSummary soft;
  j.at("steps_soft").get_to(soft.steps);
  j.at("phi_core_soft").get_to(soft.phiCore);
  j.at("Z_soft").get_to(soft.Z);
  j.at("Zc_soft").get_to(soft.Zc);
  j.at("isostaticity_soft").get_to(soft.isostaticity);
  j.at("mean_overlap_over_d_soft").get_to(soft.meanOverlapOverD);
  return soft;
}

std::optional<CompactionSummary> softPhaseOf(const Checkpoint& checkpoint, const std::string& file) {
  if (checkpoint.phase.empty()) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(checkpoint.phase);
    if (j.is_object() && j.contains("steps_soft") && !j.contains("steps")) return softPhaseOfSixKeys(j);
    return summaryFromJson(checkpoint.phase, file + ", its phase");
  } catch (const std::exception& e) {
    throw InputError(file, 0, "phase", std::string("not a compaction's soft-phase summary: ") + e.what());
  }
}

Checkpoint makeCheckpoint(const CompactionRun& run, const Simulation& sim, const StopCriterion& stop,
                          const CompactionSummary* softPhase, double wallSeconds) {
  Checkpoint c;
  c.wallSeconds = wallSeconds;
  c.command = "compact";
  c.options = run.optionsJson;
  c.simulation = sim.restartState();
  c.stop = stop.state();
  c.phase = phaseJson(softPhase);
  return c;
}

// The time step of a phase: the fraction of the shortest collision time of its contacts.
double compactionTimeStep(const CompactionSettings& s, const Simulation& sim) {
  const double fraction = s.timeStepFraction > 0.0 ? s.timeStepFraction : timeStepFractionFor(s.shape);
  return fraction * sim.shortestCollisionTime();
}

// The stiffened phase's simulation from the soft one's (simulation/compaction_case.hpp), as a
// resume from a checkpoint of the stiffened phase sets it up, so that both continue alike.
void stiffen(std::unique_ptr<Simulation>& sim, const CompactionRun& run, const CaseDescription& stiffCase) {
  RestartState state = sim->restartState();
  sim = std::make_unique<Simulation>();
  const CompactionSettings& s = run.settings;
  restoreStiffened(*sim, std::move(state), stiffCase, run.stiffen,
                   s.timeStepFraction > 0.0 ? s.timeStepFraction : timeStepFractionFor(s.shape));
}

struct Leg {
  RunOutcome outcome;
  std::optional<CompactionSummary> summary;
  bool written = false;
};

// One phase's run loop with its observers; softPhase: the soft phase's analysis when this is
// the stiffened phase.
Leg runLeg(Simulation& sim, const CompactionRun& run, const CaseDescription& c, StopCriterion& stop, bool resumed,
           const CompactionSummary* softPhase, const std::function<double()>& wallSoFar) {
  const std::unique_ptr<SteppedSystem> system = run.systemOf ? run.systemOf(sim) : std::make_unique<LocalSystem>(sim);
  const auto path = [&](const char* name) { return (std::filesystem::path(run.outDirectory) / name).string(); };
  // The stiffened phase follows a soft phase that meets the criterion (not one stopped by
  // --max-steps).
  const bool anotherPhaseFollows = !softPhase && run.stiffen > 1.0;
  // No last step: the stop criterion ends the run (its max_steps included).
  RunLoop loop(*system, std::numeric_limits<long>::max());
  Leg leg;
  if (!system->observes()) {  // a rank other than 0: it steps; rank 0 says how the leg ended
    leg.outcome = loop.run();
    leg.written = system->fromObservingProcess(false);
    return leg;
  }
  if (run.vtkEvery > 0) loop.add<VtkObserver>(path("vtk"), sim, run.vtkEvery, run.vtkResolution, resumed);
  loop.add<TimeSeriesObserver>(path("timeseries.csv"), sim, resumed, Trigger::everySteps(run.sampleEvery));
  const StopObserver& sampled = loop.add<StopObserver>(stop, run.stop, run.sampleEvery);
  const double grainVolume = totalGrainVolume(sim);
  loop.add<ProgressObserver>(
      run.quiet, run.progressInterval, Trigger::everySteps(run.sampleEvery),
      [&](const Simulation& sim, const RunControl& loop) {
        const double rate = (sim.stepCount() - loop.firstStep()) / loop.elapsedSeconds();
        double left = sampled.stepsLeft();
        if (run.stop.maxSteps > 0)
          left = std::min(left < 0 ? 1e300 : left, double(run.stop.maxSteps - sim.stepCount()));
        const double kinetic = sampled.kinetic(), elastic = sampled.elastic();
        std::ostringstream line;
        line.precision(4);
        line << (softPhase ? "stiffened " : "") << "step " << sim.stepCount() << "  t " << sim.time() << "  phi "
             << grainVolume / averagingVolume(sim) << "  Ekin/Eel " << (elastic > 0 ? kinetic / elastic : INFINITY)
             << "  contacts " << sim.grainContacts().size() << "  " << rate << " steps/s  ~"
             << formatDuration(left / rate) << " left" << (anotherPhaseFollows ? " in the soft phase" : "");
        return line.str();
      },
      /*atStop=*/true);
  loop.add<CheckpointObserver>(
      checkpointPath(run.outDirectory), run.checkpointEvery,
      [&](const Simulation& sim) { return makeCheckpoint(run, sim, stop, softPhase, wallSoFar()); },
      /*lastPhase=*/[&] { return !(anotherPhaseFollows && stop.energyCriterionMet()); });
  const auto& summary = loop.add<CompactionSummaryObserver>(run, c, stop, wallSoFar, softPhase);
  leg.outcome = loop.run();
  leg.summary = summary.summary();
  leg.written = system->fromObservingProcess(summary.written());
  return leg;
}

}  // namespace

CompactionSummary runCompaction(const CompactionRun& run) {
  const CompactionSettings& s = run.settings;
  const std::optional<CompactionSummary> resumedSoftPhase =
      run.resume ? softPhaseOf(*run.resume, checkpointPath(run.outDirectory)) : std::nullopt;
  CaseDescription c = compactionCase(s);
  CaseDescription stiffCase = c;
  stiffenCompaction(stiffCase, run.stiffen);
  std::optional<DirectoryLock> lock;
  if (run.writes) {
    prepareOutputDirectory(run.outDirectory);
    lock.emplace(run.outDirectory, run.quiet ? nullptr : logWaiting);
    if (!run.resume && clearEarlierRun(run.outDirectory, "compact") && !run.quiet)
      std::cerr << "rdem compact: " << run.outDirectory << " held an earlier run's results: removed\n";
  }

  const auto start = Clock::now();
  // The wall time of the legs before this one (a resumed run reports its whole cost).
  const double earlierLegs = run.resume ? run.resume->wallSeconds : 0.0;
  const std::function<double()> wallSoFar = [&] { return earlierLegs + seconds(start, Clock::now()); };
  auto sim = std::make_unique<Simulation>();
  StopCriterion stop(run.stop);
  if (run.resume) {
    CaseDescription& phaseCase = resumedSoftPhase ? stiffCase : c;
    phaseCase.insertions.clear();  // the grains come from the checkpoint
    setUpSimulation(phaseCase, *sim);
    sim->restore(run.resume->simulation);
    stop.restore(run.resume->stop);
  } else {
    setUpSimulation(c, *sim);
    removeNetMotion(sim->grains());
    sim->setTimeStep(compactionTimeStep(s, *sim));
    sim->initialize();
  }
  const double placing = seconds(start, Clock::now());
  if (!run.quiet) {
    std::cerr << "rdem compact: " << s.count << " " << run.shapeLabel << " (alpha " << run.alpha << ") ";
    if (run.resume)
      std::cerr << "resumed at step " << sim->stepCount() << (resumedSoftPhase ? ", stiffened phase," : "") << " from "
                << checkpointPath(run.outDirectory);
    else
      std::cerr << "placed in " << placing << " s "
                << (sim->hasPressureSphere() ? "inside R = " : "in a periodic cell of side ")
                << (sim->hasPressureSphere() ? sim->pressureSphere().radius : std::cbrt(averagingVolume(*sim)));
    std::cerr << "; dt = " << sim->timeStep()
              << ", k_n/(p d) = " << s.stiffnessLevel * (resumedSoftPhase ? run.stiffen : 1.0) << "\n";
  }

  const auto interrupted = [&](const RunOutcome& outcome) {
    return Interrupted(outcome.signal,
                       interruptedMessage(outcome.signal, sim->stepCount(), run.outDirectory, "compact"));
  };
  std::optional<CompactionSummary> softPhase = resumedSoftPhase;
  if (!softPhase) {
    const Leg soft = runLeg(*sim, run, c, stop, run.resume != nullptr, nullptr, wallSoFar);
    if (soft.outcome.end == RunEnd::Interrupted) throw interrupted(soft.outcome);
    if (soft.written) return soft.summary.value_or(CompactionSummary{});  // (rank 0's; none elsewhere)
    softPhase = soft.summary.value_or(CompactionSummary{});               // over ranks, rank 0's alone is the analysis
    stiffen(sim, run, stiffCase);
    stop = StopCriterion(run.stop);
    if (!run.quiet)
      std::cerr << "rdem compact: soft phase done at step " << sim->stepCount() << " (Zc " << softPhase->Zc
                << ", Phi_core " << softPhase->phiCore << "); contacts stiffened x" << run.stiffen
                << ": k_n/(p d) = " << s.stiffnessLevel * run.stiffen << ", dt = " << sim->timeStep() << "\n";
  }
  const Leg stiffened = runLeg(*sim, run, stiffCase, stop, true, &*softPhase, wallSoFar);
  if (stiffened.outcome.end == RunEnd::Interrupted) throw interrupted(stiffened.outcome);
  return stiffened.summary.value_or(CompactionSummary{});
}

}  // namespace rdem
