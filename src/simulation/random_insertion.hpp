// Random placement of grains without overlap: candidate positions and orientations are
// drawn uniformly in a box or a ball; a candidate is kept when it touches no grain placed before and
// no wall (exact R-shape test with the narrow phase, candidates found through a cell grid),
// nor, in a periodic cell, the images of the grains placed before.
// Reproducible: the same generator state gives the same grains.
#pragma once

#include <random>
#include <vector>

#include "boundary/boundary.hpp"
#include "geometry/region.hpp"
#include "geometry/shape.hpp"

namespace rdem {

struct PlacedGrain {
  int shape;
  Vec3 position;
  Quat orientation;
};

/// A rotation drawn uniformly (normalised 4-D Gaussian, Shoemake's method equivalent).
Quat uniformRandomRotation(std::mt19937_64& rng);
/// A vector of uniformly random direction and magnitude uniform in [0, maxLength].
Vec3 randomVector(std::mt19937_64& rng, double maxLength);

/// Places `count` grains of `shape` in `region` (their bounding spheres inside it when it
/// allows it, else their centres), avoiding `placed` and any contact with `boundaries`, and appends
/// them to `placed`. Returns how many it placed (fewer than count when maxAttempts failed).
int insertRandomly(const std::vector<Shape>& shapes, int shape, int count, const Region& region,
                   const std::vector<Boundary>& boundaries, int maxAttemptsPerGrain, std::mt19937_64& rng,
                   std::vector<PlacedGrain>& placed);

}  // namespace rdem
