// The time series as an observer: a row at the start of a fresh run (a resumed one keeps the
// rows up to its step), one whenever the trigger fires, the file closed and moved into place
// when the run completes or fails (its rows are still useful), and only flushed when it is
// interrupted (the .partial file is what a resumed run continues).
#pragma once

#include <string>

#include "io/timeseries_writer.hpp"
#include "run/observer.hpp"

namespace rdem {

class TimeSeriesObserver final : public Observer {
 public:
  /// resumed: the run continues a checkpoint at the simulation's current step.
  TimeSeriesObserver(const std::string& path, const Simulation& sim, bool resumed, Trigger trigger)
      : Observer(std::move(trigger)), writer_(path, sim, resumed ? sim.stepCount() : -1), resumed_(resumed) {}

  void begin(const Simulation& sim, RunControl&) override {
    if (!resumed_) writer_.write(sim);
  }
  void observe(const Simulation& sim, RunControl&) override { writer_.write(sim); }
  void flush() override { writer_.flush(); }
  void end(const Simulation&, RunEnd how, RunControl&) override {
    if (how == RunEnd::Interrupted)
      writer_.flush();
    else
      writer_.finish();
  }

 private:
  TimeSeriesWriter writer_;
  bool resumed_;
};

}  // namespace rdem
