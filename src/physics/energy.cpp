#include "physics/energy.hpp"

#include "support/parallel.hpp"

namespace rdem {

double translationalKineticEnergy(const GrainSet& grains) {
  return deterministicSum(grains.size(),
                          [&](long g) { return 0.5 * grains.mass[g] * grains.velocity[g].squaredNorm(); });
}

double rotationalKineticEnergy(const GrainSet& grains) {
  return deterministicSum(grains.size(),
                          [&](long g) { return 0.5 * grains.angularMomentum[g].dot(grains.angularVelocity[g]); });
}

double gravitationalPotentialEnergy(const GrainSet& grains, const Vec3& gravity) {
  return -deterministicSum(grains.size(), [&](long g) { return grains.mass[g] * gravity.dot(grains.position[g]); });
}

}  // namespace rdem
