#include "physics/net_motion.hpp"

namespace rdem {

void removeNetMotion(GrainSet& grains) {
  const int n = grains.size();
  if (n == 0) return;
  double mass = 0.0;
  Vec3 center = Vec3::Zero(), momentum = Vec3::Zero();
  for (int g = 0; g < n; ++g) {
    mass += grains.mass[g];
    center += grains.mass[g] * grains.position[g];
    momentum += grains.mass[g] * grains.velocity[g];
  }
  center /= mass;
  const Vec3 velocity = momentum / mass;
  // Only the orbital motion is corrected: a spin given to a frictionless sphere could
  // never be dissipated either. The spins' own angular momentum is removed through the
  // orbital rotation, so the total (orbital + spin) becomes zero.
  Vec3 angularMomentum = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
  for (int g = 0; g < n; ++g) {
    const Vec3 r = grains.position[g] - center;
    angularMomentum += grains.mass[g] * r.cross(grains.velocity[g] - velocity) + grains.angularMomentum[g];
    inertia += grains.mass[g] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  const Vec3 omega = n > 1 ? Vec3(inertia.ldlt().solve(angularMomentum)) : Vec3::Zero();
  for (int g = 0; g < n; ++g) grains.velocity[g] -= velocity + omega.cross(grains.position[g] - center);
  grains.updateAngularVelocities();
}

}  // namespace rdem
