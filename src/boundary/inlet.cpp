#include "boundary/inlet.hpp"

#include <algorithm>

namespace rdem {

int Inlet::dueAt(double t) const {
  if (interval <= 0.0 && batches > 0.0) return 0;
  if (t < start + batches * interval) return 0;
  const double left = total > 0.0 ? total - inserted : batch;
  return static_cast<int>(std::clamp(std::min(batch, left), 0.0, batch));
}

Inlet Inlet::example() {
  Inlet in;
  in.shape = 0.0;
  in.region.boxMin = Vec3(-1.0, -1.0, 2.0);
  in.region.boxMax = Vec3(1.0, 1.0, 3.0);
  in.batch = 3.0;
  in.interval = 0.25;
  in.start = 0.1;
  in.total = 20.0;
  in.velocity = Vec3(0.0, 0.0, -0.5);
  in.maxSpeed = 0.1;
  in.maxAngularSpeed = 0.2;
  in.maxAttempts = 50.0;
  in.seed = 7.0;
  in.batches = 2.0;
  in.inserted = 5.0;
  in.missed = 1.0;
  return in;
}

}  // namespace rdem
