#include "simulation/stop_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rdem {

bool StopCriterion::update(long step, double kinetic, double elastic) {
  samples_.push_back({step, elastic});
  // Keep exactly the samples of the last `window` steps (and the one just before, so that
  // the band covers the whole window).
  while (samples_.size() > 2 && samples_[1].step <= step - settings_.window) samples_.pop_front();
  change_ = std::numeric_limits<double>::infinity();
  if (elastic > 0.0 && samples_.front().step <= step - settings_.window) {
    double worst = 0.0;
    for (const Sample& s : samples_) worst = std::max(worst, std::abs(s.elastic - elastic) / elastic);
    change_ = worst;
  }
  if (elastic > 0.0 && kinetic < settings_.kineticRatio * elastic && change_ < settings_.elasticTolerance) {
    reason_ = "energy";
    return true;
  }
  if (settings_.maxSteps > 0 && step >= settings_.maxSteps) {
    reason_ = "max_steps";
    return true;
  }
  return false;
}

StopCriterion::State StopCriterion::state() const {
  State s;
  for (const Sample& sample : samples_) s.samples.emplace_back(sample.step, sample.elastic);
  s.elasticChange = change_;
  s.reason = reason_;
  return s;
}

void StopCriterion::restore(const State& s) {
  samples_.clear();
  for (const auto& [step, elastic] : s.samples) samples_.push_back({step, elastic});
  change_ = s.elasticChange;
  reason_ = s.reason;
}

}  // namespace rdem
