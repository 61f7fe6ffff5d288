#include "app/compaction_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/coordination.hpp"
#include "analysis/packing_fraction.hpp"
#include "app/progress_line.hpp"
#include "io/atomic_file.hpp"
#include "io/state_writer.hpp"
#include "io/timeseries_writer.hpp"
#include "io/vtk_frame_writer.hpp"
#include "physics/net_motion.hpp"
#include "simulation/setup.hpp"
#include "simulation/stop_estimate.hpp"
#include "app/interrupt.hpp"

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
    if (run.resume) std::cerr << "resumed at step " << sim.stepCount() << " from " << checkpointPath(run.outDirectory);
    else std::cerr << "placed in " << placing << " s inside R = " << sim.pressureSphere().radius;
    std::cerr << "; dt = " << sim.timeStep() << ", k_n/(p d) = " << s.stiffnessLevel << "\n";
  }

  double grainVolume = 0.0;
  for (int g = 0; g < sim.grains().size(); ++g) grainVolume += sim.shapes()[sim.grains().shape[g]].volume;
  TimeSeriesWriter series(path("timeseries.csv"), sim, run.resume ? sim.stepCount() : -1);
  if (!run.resume) series.write(sim);
  std::optional<VtkFrameWriter> vtk;
  if (run.vtkEvery > 0) {
    vtk.emplace(path("vtk"), sim, run.vtkEvery, run.vtkResolution);
    if (run.resume) vtk->resumeAfter(sim.stepCount());
    vtk->write(sim);
  }
  StopEstimate estimate(run.stop);
  ProgressLine progress(run.quiet, run.progressInterval);
  const auto loopStart = Clock::now();
  const long firstStep = sim.stepCount();
  bool done = false;
  try {
    while (!done) {
      sim.step();
      if (vtk) vtk->writeIfDue(sim);
      if (sim.stepCount() % run.sampleEvery == 0) {
        series.write(sim);
        const double kinetic = sim.kineticEnergy(), elastic = sim.elasticEnergy();
        done = stop.update(sim.stepCount(), kinetic, elastic);
        estimate.add(sim.stepCount(), kinetic, elastic);
        const auto now = Clock::now();
        if (progress.due(now) || (done && !run.quiet)) {
          const double rate = (sim.stepCount() - firstStep) / seconds(loopStart, now);
          double left = estimate.stepsLeft(stop.elasticChange());
          if (run.stop.maxSteps > 0) left = std::min(left < 0 ? 1e300 : left, double(run.stop.maxSteps - sim.stepCount()));
          std::ostringstream line;
          line.precision(4);
          line << "step " << sim.stepCount() << "  t " << sim.time() << "  phi " << grainVolume / sim.pressureSphere().volume()
               << "  Ekin/Eel " << (elastic > 0 ? kinetic / elastic : INFINITY) << "  contacts "
               << sim.grainContacts().size() << "  " << rate << " steps/s  ~" << formatDuration(left / rate) << " left";
          progress.show(now, line.str());
        }
      }
      if (run.checkpointEvery > 0 && (done || sim.stepCount() % run.checkpointEvery == 0)) {
        series.flush();
        writeCheckpoint(checkpointPath(run.outDirectory), makeCheckpoint(run, sim, stop, wallSoFar()));
      }
      if (const int signal = done ? 0 : pendingInterrupt()) {
        // Save the run as a checkpoint would (whatever --checkpoint-every says), leave the
        // results unwritten (a sweep must not take the point for finished) and stop.
        series.flush();
        writeCheckpoint(checkpointPath(run.outDirectory), makeCheckpoint(run, sim, stop, wallSoFar()));
        progress.end();
        throw Interrupted(signal, interruptedMessage(signal, sim.stepCount(), run.outDirectory, "compact"));
      }
    }
  } catch (const SimulationError&) {
    progress.end();
    series.finish();
    throw;
  }
  progress.end();
  series.finish();
  if (vtk) vtk->write(sim);
  const double wall = wallSoFar();

  const PressureSphere& sphere = sim.pressureSphere();
  const double boundingDiameter = 2.0 * s.shape.boundingRadius;
  const double coreRadius = std::max(0.0, sphere.radius - run.coreMargin * boundingDiameter);
  const PackingFraction phi = measurePackingFraction(sim, coreRadius);
  const Coordination z = measureCoordination(sim, sphere.center, coreRadius);
  const double d = sweepingDiameter(s.shape);

  CompactionSummary out;
  out.shape = run.shapeLabel;
  out.alpha = run.alpha;
  out.eta = 1.0 - 1.0 / run.alpha;
  out.d = d;
  out.np = s.count;
  out.mu = s.friction;
  out.en = s.restitution;
  out.pressure = s.pressure;
  out.stiffnessLevel = s.stiffnessLevel;
  out.seed = s.seed;
  out.threads = run.threads;
  out.initialPackingFraction = s.initialPackingFraction > 0 ? s.initialPackingFraction : initialPackingFractionFor(s.shape);
  out.membraneMassRatio = sphere.mass / (grainVolume * c.density);
  out.viscousDamping = s.viscousDamping;
  out.timeStep = sim.timeStep();
  out.phi = phi.global;
  out.phiCore = phi.core;
  out.phiCoreError = phi.coreError;
  out.coreRadius = coreRadius;
  out.sphereRadius = sphere.radius;
  out.Z = z.Z;
  out.Zc = z.Zc;
  out.ZAllGrains = z.ZAllGrains;
  out.ZcAllGrains = z.ZcAllGrains;
  out.coreGrains = z.coreGrains;
  out.isostaticity = z.constraintsPerDegreeOfFreedom;
  out.nSimple = z.simple;
  out.nDouble = z.doubles;
  out.nTriple = z.triples;
  out.contactsByKind = z.contactsByKind;
  out.boundaryContacts = z.boundaryContacts;
  out.rattlers = z.rattlerFraction;
  const double elastic = sim.elasticEnergy();
  out.kineticOverElastic = elastic > 0 ? sim.kineticEnergy() / elastic : INFINITY;
  out.elasticChange = stop.elasticChange();
  out.pressureBalance = sphere.outwardForce / (sphere.pressure * sphere.area());
  out.meanOverlapOverD = z.meanOverlap / d;
  out.maxOverlapOverD = z.maxOverlap / d;
  out.meanOverlapCoreOverD = z.meanOverlapCore / d;
  out.maxOverlapCoreOverD = z.maxOverlapCore / d;
  out.stoppedBy = stop.reason();
  out.steps = sim.stepCount();
  out.simulatedTime = sim.time();
  out.wallSeconds = wall;
  out.grainStepsPerSecond = static_cast<double>(sim.stepCount() - firstStep) * s.count / seconds(loopStart, Clock::now());

  // The state is a case `rdem run` continues for as long again (duration must be > 0).
  CaseDescription forState = c;
  forState.duration = std::max(sim.time(), sim.timeStep());
  forState.output.directory = run.outDirectory;
  writeState(path("state.toml"), sim, forState);
  writeSummary(path("summary.json"), out);
  return out;
}

}  // namespace rdem
