#include "run/compaction_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "analysis/packing_fraction.hpp"
#include "analysis/stress_fabric.hpp"
#include "io/atomic_file.hpp"
#include "io/earlier_run.hpp"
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

Checkpoint makeCheckpoint(const CompactionRun& run, const Simulation& sim, const StopCriterion& stop,
                          double wallSeconds) {
  Checkpoint c;
  c.wallSeconds = wallSeconds;
  c.command = "compact";
  c.options = run.optionsJson;
  c.simulation = sim.restartState();
  c.stop = stop.state();
  return c;
}

}  // namespace

CompactionSummary runCompaction(const CompactionRun& run) {
  const CompactionSettings& s = run.settings;
  CaseDescription c = compactionCase(s);
  prepareOutputDirectory(run.outDirectory);
  if (!run.resume && clearEarlierRun(run.outDirectory, "compact") && !run.quiet)
    std::cerr << "rdem compact: " << run.outDirectory << " held an earlier run's results: removed\n";
  const auto path = [&](const char* name) { return (std::filesystem::path(run.outDirectory) / name).string(); };

  const auto start = Clock::now();
  // The wall time of the legs before this one (a resumed run reports its whole cost).
  const double earlierLegs = run.resume ? run.resume->wallSeconds : 0.0;
  const auto wallSoFar = [&] { return earlierLegs + seconds(start, Clock::now()); };
  Simulation sim;
  StopCriterion stop(run.stop);
  if (run.resume) {
    c.insertions.clear();  // the grains come from the checkpoint
    setUpSimulation(c, sim);
    sim.restore(run.resume->simulation);
    stop.restore(run.resume->stop);
  } else {
    setUpSimulation(c, sim);
    removeNetMotion(sim.grains());
    const double fraction = s.timeStepFraction > 0.0 ? s.timeStepFraction : timeStepFractionFor(s.shape);
    sim.setTimeStep(fraction * sim.shortestCollisionTime());
    sim.initialize();
  }
  const double placing = seconds(start, Clock::now());
  if (!run.quiet) {
    std::cerr << "rdem compact: " << s.count << " " << run.shapeLabel << " (alpha " << run.alpha << ") ";
    if (run.resume)
      std::cerr << "resumed at step " << sim.stepCount() << " from " << checkpointPath(run.outDirectory);
    else
      std::cerr << "placed in " << placing << " s "
                << (sim.hasPressureSphere() ? "inside R = " : "in a periodic cell of side ")
                << (sim.hasPressureSphere() ? sim.pressureSphere().radius : std::cbrt(averagingVolume(sim)));
    std::cerr << "; dt = " << sim.timeStep() << ", k_n/(p d) = " << s.stiffnessLevel << "\n";
  }

  // No last step: the stop criterion ends the run (its max_steps included).
  RunLoop loop(sim, std::numeric_limits<long>::max());
  const bool resumed = run.resume != nullptr;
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
        line << "step " << sim.stepCount() << "  t " << sim.time() << "  phi " << grainVolume / averagingVolume(sim)
             << "  Ekin/Eel " << (elastic > 0 ? kinetic / elastic : INFINITY) << "  contacts "
             << sim.grainContacts().size() << "  " << rate << " steps/s  ~" << formatDuration(left / rate) << " left";
        return line.str();
      },
      /*atStop=*/true);
  loop.add<CheckpointObserver>(checkpointPath(run.outDirectory), run.checkpointEvery,
                               [&](const Simulation& sim) { return makeCheckpoint(run, sim, stop, wallSoFar()); });
  const auto& summary = loop.add<CompactionSummaryObserver>(run, c, stop, wallSoFar);
  const RunOutcome outcome = loop.run();
  if (outcome.end == RunEnd::Interrupted)
    throw Interrupted(outcome.signal, interruptedMessage(outcome.signal, sim.stepCount(), run.outDirectory, "compact"));
  return *summary.summary();
}

}  // namespace rdem
