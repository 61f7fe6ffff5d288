#include "run/trigger.hpp"

#include <stdexcept>

namespace rdem {

Trigger Trigger::everySteps(long period, long origin) {
  if (period <= 0) throw std::invalid_argument("Trigger::everySteps: the period must be > 0");
  Trigger t;
  t.parts_.push_back({Kind::Period, period, origin});
  return t;
}

Trigger Trigger::atStep(long step) {
  Trigger t;
  t.parts_.push_back({Kind::Step, 0, step});
  return t;
}

Trigger Trigger::everySeconds(double seconds) {
  Trigger t;
  t.parts_.push_back({Kind::Seconds, 0, 0, seconds, 0.0});
  return t;
}

Trigger Trigger::orElse(const Trigger& other) const {
  Trigger t = *this;
  t.parts_.insert(t.parts_.end(), other.parts_.begin(), other.parts_.end());
  return t;
}

bool Trigger::fires(long step, double elapsedSeconds) {
  bool any = false;
  for (Part& p : parts_) {
    switch (p.kind) {
      case Kind::Period:
        any |= step > p.origin && (step - p.origin) % p.period == 0;
        break;
      case Kind::Step:
        any |= step == p.origin;
        break;
      case Kind::Seconds:
        if (elapsedSeconds - p.lastFired >= p.seconds) {
          p.lastFired = elapsedSeconds;
          any = true;
        }
        break;
    }
  }
  return any;
}

}  // namespace rdem
