// VTK frames as an observer: a frame at the start (a resumed run goes on with the series
// already written up to its step), one whenever the trigger fires, and one at the end of a
// completed run (io/vtk/vtk_frame_writer writes a step at most once).
#pragma once

#include <string>

#include "io/vtk/vtk_frame_writer.hpp"
#include "run/observer.hpp"

namespace rdem {

class VtkObserver final : public Observer {
 public:
  /// every > 0: steps between frames. Throws as VtkFrameWriter does (bad settings, a
  /// directory that cannot be written), before the run starts.
  VtkObserver(const std::string& directory, const Simulation& sim, long every, int resolution, bool resumed)
      : VtkObserver(VtkFrameWriter(directory, sim, every, resolution), every) {
    if (resumed) writer_.resumeAfter(sim.stepCount());
  }
  /// A writer set up (and resumed) beforehand, writing every `every` steps.
  VtkObserver(VtkFrameWriter writer, long every) : Observer(Trigger::everySteps(every)), writer_(std::move(writer)) {}

  void begin(const Simulation& sim, RunControl&) override { writer_.write(sim); }
  void observe(const Simulation& sim, RunControl&) override { writer_.write(sim); }
  void end(const Simulation& sim, RunEnd how, RunControl&) override {
    if (how == RunEnd::Completed) writer_.write(sim);
  }

 private:
  VtkFrameWriter writer_;
};

}  // namespace rdem
