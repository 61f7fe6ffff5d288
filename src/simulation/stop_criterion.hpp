// When a compaction is over (paper, section 3.2): the grains' kinetic energy is a small
// fraction of the elastic energy stored in the contacts, and that elastic energy no longer
// changes. Sampled every few steps; "no longer changes" means that over the last `window`
// steps the sampled elastic energy stayed within a relative band of `elasticTolerance`
// around its latest value.
#pragma once

#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace rdem {

struct StopSettings {
  double kineticRatio = 1e-4;      ///< stop needs E_kin < kineticRatio * E_el
  double elasticTolerance = 1e-3;  ///< and max |E_el - E_el(now)| / E_el(now) over the window below this
  long window = 2000;              ///< steps
  long maxSteps = 0;               ///< 0: no limit
};

class StopCriterion {
 public:
  /// What a checkpoint keeps: the samples of the current window and the last verdict.
  struct State {
    std::vector<std::pair<long, double>> samples;  ///< (step, E_el)
    double elasticChange = 0.0;
    std::string reason;
  };

  explicit StopCriterion(const StopSettings& s) : settings_(s) {}
  /// Feed a sample; true when the run should stop. reason() then says why.
  bool update(long step, double kinetic, double elastic);
  const std::string& reason() const { return reason_; }
  /// Whether the last verdict was the energy criterion's (not the step limit's).
  bool energyCriterionMet() const { return reason_ == "energy"; }
  /// Largest relative change of E_el over the window at the last sample (inf before a full window).
  double elasticChange() const { return change_; }
  State state() const;
  void restore(const State& state);

 private:
  StopSettings settings_;
  struct Sample {
    long step;
    double elastic;
  };
  std::deque<Sample> samples_;
  std::string reason_;
  double change_ = 0.0;
};

}  // namespace rdem
