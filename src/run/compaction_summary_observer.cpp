#include "run/compaction_summary_observer.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/coordination.hpp"
#include "analysis/packing_fraction.hpp"
#include "analysis/stress_fabric.hpp"
#include "io/state_writer.hpp"

namespace rdem {

CompactionSummary summarizeCompaction(const Simulation& sim, const CompactionRun& run, const CaseDescription& c,
                                      const StopCriterion& stop, double wall, long legSteps, double legSeconds) {
  const CompactionSettings& s = run.settings;
  const double grainVolume = totalGrainVolume(sim);

  // In the membrane: the core ball keeps off the wall. In a periodic cell every grain is in
  // the bulk: the core is the whole cell, Phi_core = Phi (exact, no sampling).
  const bool periodic = !sim.hasPressureSphere();
  const double volume = averagingVolume(sim);
  PackingFraction phi;
  Coordination z;
  double coreRadius = 0.0, size = 0.0, membraneMass = 0.0, pressureBalance = 0.0;
  if (periodic) {
    const PeriodicCell& cell = std::get<PeriodicCell>(sim.boundaries()[sim.firstBoundaryOf<PeriodicCell>()]);
    phi.global = phi.core = grainVolume / volume;
    z = measureCoordination(sim, Vec3::Zero(), 0.0);
    size = cell.size();
    membraneMass = cell.mass;
    pressureBalance = cell.grainPressure / cell.pressure;
  } else {
    const PressureSphere& sphere = sim.pressureSphere();
    const double boundingDiameter = 2.0 * s.shape.boundingRadius;
    coreRadius = std::max(0.0, sphere.radius - run.coreMargin * boundingDiameter);
    phi = measurePackingFraction(sim, coreRadius);
    z = measureCoordination(sim, sphere.center, coreRadius);
    size = sphere.radius;
    membraneMass = sphere.mass;
    pressureBalance = sphere.outwardForce / (sphere.pressure * sphere.area());
  }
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
  out.stiffen = run.stiffen;
  out.seed = s.seed;
  out.threads = run.threads;
  out.initialPackingFraction =
      s.initialPackingFraction > 0 ? s.initialPackingFraction : initialPackingFractionFor(s.shape);
  out.membraneMassRatio = membraneMass / (grainVolume * c.density);
  out.viscousDamping = s.viscousDamping;
  out.timeStep = sim.timeStep();
  out.phi = phi.global;
  out.phiCore = phi.core;
  out.phiCoreError = phi.coreError;
  out.coreRadius = coreRadius;
  out.sphereRadius = size;
  out.periodic = periodic;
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
  out.pressureBalance = pressureBalance;
  const StressAndFabric stress = stressAndFabric(sim, volume);
  out.grainPressure = stress.pressure();
  out.grainDeviatoricStress = stress.deviatoricStress();
  out.fabricAnisotropy = stress.fabricAnisotropy();
  out.meanOverlapOverD = z.meanOverlap / d;
  out.maxOverlapOverD = z.maxOverlap / d;
  out.meanOverlapCoreOverD = z.meanOverlapCore / d;
  out.maxOverlapCoreOverD = z.maxOverlapCore / d;
  out.stoppedBy = stop.reason();
  out.steps = sim.stepCount();
  out.simulatedTime = sim.time();
  out.wallSeconds = wall;
  out.grainStepsPerSecond = static_cast<double>(legSteps) * s.count / legSeconds;
  copySoftPhase(out, out);
  return out;
}

void CompactionSummaryObserver::end(const Simulation& sim, RunEnd how, RunControl& loop) {
  if (how != RunEnd::Completed) return;
  CompactionSummary out = summarizeCompaction(sim, run_, case_, stop_, wallSeconds_(),
                                              sim.stepCount() - loop.firstStep(), loop.elapsedSeconds());
  if (softPhase_) copySoftPhase(out, *softPhase_);
  summary_ = out;
  // A soft phase that met the criterion is followed by the stiffened one, which writes.
  if (!softPhase_ && run_.stiffen > 1.0 && stop_.energyCriterionMet()) return;
  // The state is a case `rdem run` continues for as long again (duration must be > 0), into
  // a folder of its own inside this one (io/earlier_run: a folder holds one run).
  CaseDescription forState = case_;
  forState.duration = std::max(sim.time(), sim.timeStep());
  forState.output.directory = (std::filesystem::path(run_.outDirectory) / "continued").string();
  const auto path = [&](const char* name) { return (std::filesystem::path(run_.outDirectory) / name).string(); };
  writeState(path("state.toml"), sim, forState);
  writeSummary(path("summary.json"), out);
  written_ = true;
}

}  // namespace rdem
