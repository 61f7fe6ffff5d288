// A compaction's stop criterion as an observer (simulation/stop_criterion.hpp): at each
// sample it takes the kinetic and elastic energies, feeds the criterion and the estimate
// of the steps left, and asks the loop to stop when the criterion is met.
#pragma once

#include "run/observer.hpp"
#include "simulation/stop_criterion.hpp"
#include "simulation/stop_estimate.hpp"

namespace rdem {

class StopObserver final : public Observer {
 public:
  StopObserver(StopCriterion& criterion, const StopSettings& settings, long sampleEvery)
      : Observer(Trigger::everySteps(sampleEvery)), criterion_(criterion), estimate_(settings) {}

  void observe(const Simulation& sim, RunControl& run) override {
    kinetic_ = sim.kineticEnergy();
    elastic_ = sim.elasticEnergy();
    const bool done = criterion_.update(sim.stepCount(), kinetic_, elastic_);
    estimate_.add(sim.stepCount(), kinetic_, elastic_);
    if (done) run.requestStop(criterion_.reason());
  }

  /// The energies of the latest sample, and the estimated steps left to the criterion.
  double kinetic() const { return kinetic_; }
  double elastic() const { return elastic_; }
  double stepsLeft() const { return estimate_.stepsLeft(criterion_.elasticChange()); }

 private:
  StopCriterion& criterion_;
  StopEstimate estimate_;
  double kinetic_ = 0.0, elastic_ = 0.0;
};

}  // namespace rdem
