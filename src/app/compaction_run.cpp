#include "app/compaction_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "analysis/coordination.hpp"
#include "analysis/packing_fraction.hpp"
#include "io/atomic_file.hpp"
#include "io/state_writer.hpp"
#include "io/timeseries_writer.hpp"
#include "io/vtk_frame_writer.hpp"
#include "physics/net_motion.hpp"
#include "simulation/setup.hpp"

namespace rdem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// One line of progress: rewritten in place on a terminal, appended every few seconds
/// otherwise (a log file or a pipe).
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), terminal_(isatty(fileno(stderr))) {}
  bool due(Clock::time_point now) const { return !quiet_ && seconds(last_, now) >= (terminal_ ? 0.5 : 10.0); }
  void show(Clock::time_point now, const std::string& line) {
    last_ = now;
    if (terminal_) std::cerr << "\r\033[K" << line << std::flush;
    else std::cerr << line << "\n";
  }
  void end() const {
    if (!quiet_ && terminal_) std::cerr << "\n";
  }

 private:
  bool quiet_, terminal_;
  Clock::time_point last_ = Clock::now();
};

}  // namespace

CompactionSummary runCompaction(const CompactionRun& run) {
  const CompactionSettings& s = run.settings;
  const CaseDescription c = compactionCase(s);
  prepareOutputDirectory(run.outDirectory);
  const auto path = [&](const char* name) { return (std::filesystem::path(run.outDirectory) / name).string(); };

  const auto start = Clock::now();
  Simulation sim;
  setUpSimulation(c, sim);
  removeNetMotion(sim.grains());
  sim.setTimeStep(s.timeStepFraction * sim.shortestCollisionTime());
  sim.initialize();
  const double placing = seconds(start, Clock::now());
  if (!run.quiet)
    std::cerr << "rdem compact: " << s.count << " " << run.shapeLabel << " (alpha " << run.alpha << ") placed in "
              << placing << " s inside R = " << sim.pressureSphere().radius << "; dt = " << sim.timeStep()
              << ", k_n/(p d) = " << s.stiffnessLevel << "\n";

  double grainVolume = 0.0;
  for (int g = 0; g < sim.grains().size(); ++g) grainVolume += sim.shapes()[sim.grains().shape[g]].volume;
  TimeSeriesWriter series(path("timeseries.csv"), sim);
  series.write(sim);
  std::optional<VtkFrameWriter> vtk;
  if (run.vtkEvery > 0) vtk.emplace(path("vtk"), sim, run.vtkEvery, run.vtkResolution);
  if (vtk) vtk->write(sim);
  StopCriterion stop(run.stop);
  Progress progress(run.quiet);
  const auto loopStart = Clock::now();
  long stepsRun = 0;
  try {
    for (;;) {
      sim.step();
      ++stepsRun;
      if (vtk) vtk->writeIfDue(sim);
      if (sim.stepCount() % run.sampleEvery != 0) continue;
      series.write(sim);
      const double kinetic = sim.kineticEnergy(), elastic = sim.elasticEnergy();
      const bool done = stop.update(sim.stepCount(), kinetic, elastic);
      const auto now = Clock::now();
      if (progress.due(now) || (done && !run.quiet)) {
        const double rate = stepsRun / seconds(loopStart, now);
        std::ostringstream line;
        line.precision(4);
        line << "step " << sim.stepCount() << "  t " << sim.time() << "  phi " << grainVolume / sim.pressureSphere().volume()
             << "  Ekin/Eel " << (elastic > 0 ? kinetic / elastic : INFINITY) << "  dEel " << stop.elasticChange()
             << "  contacts " << sim.grainContacts().size() << "  " << rate << " steps/s";
        if (run.stop.maxSteps > 0) line << "  <= " << (run.stop.maxSteps - sim.stepCount()) / rate << " s left";
        progress.show(now, line.str());
      }
      if (done) break;
    }
  } catch (const SimulationError&) {
    progress.end();
    series.finish();
    throw;
  }
  progress.end();
  series.finish();
  if (vtk) vtk->write(sim);
  const double wall = seconds(start, Clock::now());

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
  out.stoppedBy = stop.reason();
  out.steps = sim.stepCount();
  out.simulatedTime = sim.time();
  out.wallSeconds = wall;
  out.grainStepsPerSecond = static_cast<double>(stepsRun) * s.count / seconds(loopStart, Clock::now());

  // The state is a case `rdem run` continues for as long again (duration must be > 0).
  CaseDescription forState = c;
  forState.duration = std::max(sim.time(), sim.timeStep());
  forState.output.directory = run.outDirectory;
  writeState(path("state.toml"), sim, forState);
  writeSummary(path("summary.json"), out);
  return out;
}

}  // namespace rdem
