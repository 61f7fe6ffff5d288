// When an observer of a run acts (run/observer.hpp), as HOOMD-blue's triggers do: on steps
// that are a multiple of a period counted from an origin, at one given step, every so many
// seconds of wall time, or any of these. A trigger is asked once per step, after the step,
// with that step's number and the wall time of the run so far; wall-time triggers decide
// only what is reported, never the state, so a run's results stay those of its steps.
#pragma once

#include <vector>

namespace rdem {

class Trigger {
 public:
  /// Never fires (the observer acts only at the start and the end of the run).
  Trigger() = default;
  /// Fires at steps origin + k * period, k >= 1 (period > 0).
  static Trigger everySteps(long period, long origin = 0);
  /// Fires at that step.
  static Trigger atStep(long step);
  /// Fires when at least `seconds` of wall time have passed since it last fired (or since
  /// the start).
  static Trigger everySeconds(double seconds);
  /// Fires when this trigger or `other` does.
  Trigger orElse(const Trigger& other) const;

  /// Whether to act after `step`, `elapsedSeconds` into the run. Remembers when a
  /// wall-time part fired.
  bool fires(long step, double elapsedSeconds);

 private:
  enum class Kind { Period, Step, Seconds };
  struct Part {
    Kind kind;
    long period = 0, origin = 0;
    double seconds = 0.0, lastFired = 0.0;
  };
  std::vector<Part> parts_;
};

}  // namespace rdem
