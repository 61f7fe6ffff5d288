// How many steps a compaction still needs to meet its stop criterion, for the progress
// line. Once the packing has formed, E_kin/E_el decays roughly exponentially, so a
// least-squares line through log(E_kin/E_el) over the recent samples is extrapolated to the
// threshold (simulation/stop_criterion); while the elastic energy has not yet been steady
// for a whole window, that window is added. An estimate, not a bound: none is given while
// the ratio is not decreasing.
#pragma once

#include <deque>

#include "simulation/stop_criterion.hpp"

namespace rdem {

class StopEstimate {
 public:
  /// `samples`: how many of the latest samples the fit uses.
  explicit StopEstimate(const StopSettings& settings, int samples = 50) : settings_(settings), capacity_(samples) {}
  void add(long step, double kinetic, double elastic);
  /// Estimated steps left; negative when there is no decreasing trend to extrapolate.
  /// `elasticChange`: StopCriterion::elasticChange() at the latest sample.
  double stepsLeft(double elasticChange) const;

 private:
  StopSettings settings_;
  int capacity_;
  struct Sample {
    double step, logRatio;
  };
  std::deque<Sample> samples_;
};

}  // namespace rdem
