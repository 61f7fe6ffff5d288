#include "simulation/stop_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace rdem {

void StopEstimate::add(long step, double kinetic, double elastic) {
  if (!(kinetic > 0.0 && elastic > 0.0)) return;
  samples_.push_back({static_cast<double>(step), std::log(kinetic / elastic)});
  if (static_cast<int>(samples_.size()) > capacity_) samples_.pop_front();
}

double StopEstimate::stepsLeft(double elasticChange) const {
  if (samples_.size() < 3) return -1.0;
  // Least squares log(ratio) = a + b step, about the mean step for accuracy.
  double meanStep = 0.0, meanLog = 0.0;
  for (const Sample& s : samples_) {
    meanStep += s.step;
    meanLog += s.logRatio;
  }
  meanStep /= samples_.size();
  meanLog /= samples_.size();
  double sxy = 0.0, sxx = 0.0;
  for (const Sample& s : samples_) {
    sxy += (s.step - meanStep) * (s.logRatio - meanLog);
    sxx += (s.step - meanStep) * (s.step - meanStep);
  }
  const double target = std::log(settings_.kineticRatio);
  const double now = samples_.back().step;
  const double fitted = meanLog + (sxx > 0.0 ? sxy / sxx : 0.0) * (now - meanStep);
  double toRatio = 0.0;
  if (fitted > target) {
    const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
    if (!(slope < 0.0)) return -1.0;
    toRatio = (target - fitted) / slope;
  }
  // The window of steady elastic energy starts once it has settled, at the earliest now.
  const double toSteady = elasticChange < settings_.elasticTolerance ? 0.0 : static_cast<double>(settings_.window);
  return std::max(toRatio, toSteady);
}

}  // namespace rdem
