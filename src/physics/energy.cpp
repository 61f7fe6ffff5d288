#include "physics/energy.hpp"

namespace rdem {

double translationalKineticEnergy(const GrainSet& grains) {
  double e = 0.0;
  for (int g = 0; g < grains.size(); ++g) e += 0.5 * grains.mass[g] * grains.velocity[g].squaredNorm();
  return e;
}

double rotationalKineticEnergy(const GrainSet& grains) {
  double e = 0.0;
  for (int g = 0; g < grains.size(); ++g) e += 0.5 * grains.angularMomentum[g].dot(grains.angularVelocity[g]);
  return e;
}

double gravitationalPotentialEnergy(const GrainSet& grains, const Vec3& gravity) {
  double e = 0.0;
  for (int g = 0; g < grains.size(); ++g) e -= grains.mass[g] * gravity.dot(grains.position[g]);
  return e;
}

}  // namespace rdem
