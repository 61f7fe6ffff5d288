// The progress line as an observer (run/progress_line.hpp): asked whenever its trigger fires,
// it shows the line that `describe` composes once the line's interval has passed (at once when
// the run is stopping, if `atStop`), and ends the line when the run ends.
#pragma once

#include <functional>
#include <string>

#include "run/observer.hpp"
#include "run/progress_line.hpp"

namespace rdem {

class ProgressObserver final : public Observer {
 public:
  using Describe = std::function<std::string(const Simulation&, const RunControl&)>;
  ProgressObserver(bool quiet, double logInterval, Trigger trigger, Describe describe, bool atStop = false)
      : Observer(std::move(trigger)), line_(quiet, logInterval), describe_(std::move(describe)), atStop_(atStop) {}

  bool due(const RunControl&) const override {
    return line_.due(ProgressLine::Clock::now()) || (atStop_ && !line_.quiet());
  }
  void observe(const Simulation& sim, RunControl& run) override {
    const auto now = ProgressLine::Clock::now();
    if (line_.due(now) || (atStop_ && run.stopping() && !line_.quiet())) line_.show(now, describe_(sim, run));
  }
  void end(const Simulation&, RunEnd, RunControl&) override { line_.end(); }

 private:
  ProgressLine line_;
  Describe describe_;
  bool atStop_;
};

}  // namespace rdem
