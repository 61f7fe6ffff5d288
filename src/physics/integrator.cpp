#include "physics/integrator.hpp"
#include "support/parallel.hpp"

#include <cmath>

namespace rdem {
namespace {

/// Exact flow of the k-th term L_k^2 / (2 I_k) of the free-body Hamiltonian: a rotation of
/// the body about its own axis k by the angle (L_k / I_k) t. The body-frame L rotates the
/// opposite way, so that the world-frame L is unchanged.
void rotateAboutBodyAxis(int k, double angle, Quat& q, Vec3& bodyMomentum) {
  const Vec3 axis = Vec3::Unit(k);
  const Eigen::AngleAxisd rotation(angle, axis);
  q = q * Quat(rotation);
  bodyMomentum = rotation.inverse() * bodyMomentum;
}

}  // namespace

void halfKick(GrainSet& grains, double dt) {
  const double h = 0.5 * dt;
  parallelFor(grains.size(), [&](long g) {
    grains.velocity[g] += grains.force[g] * (h / grains.mass[g]);
    grains.angularMomentum[g] += grains.torque[g] * h;
  });
}

void freeRotation(Quat& q, const Vec3& angularMomentumWorld, const Vec3& inertia, double dt) {
  if (isIsotropic(inertia)) {
    // A spherical top (spheres, hexapods, cubes): omega = L / I is constant, and the exact
    // flow is one rotation by |omega| dt about it (one sincos instead of five). At rest
    // (frictionless spheres keep omega = 0 exactly) q is left as it is.
    const Vec3 omega = angularMomentumWorld / inertia.x();
    const double rate = omega.norm();
    if (rate * dt > 0.0) {
      q = Quat(Eigen::AngleAxisd(rate * dt, omega / rate)) * q;
      q.normalize();
    }
    return;
  }
  Vec3 body = q.conjugate() * angularMomentumWorld;
  // Symmetric Strang splitting: axis 1 (dt/2), axis 2 (dt/2), axis 3 (dt), axis 2, axis 1.
  // The largest moment (axis 3, slowest rotation rate) sits in the middle.
  rotateAboutBodyAxis(0, 0.5 * dt * body.x() / inertia.x(), q, body);
  rotateAboutBodyAxis(1, 0.5 * dt * body.y() / inertia.y(), q, body);
  rotateAboutBodyAxis(2, dt * body.z() / inertia.z(), q, body);
  rotateAboutBodyAxis(1, 0.5 * dt * body.y() / inertia.y(), q, body);
  rotateAboutBodyAxis(0, 0.5 * dt * body.x() / inertia.x(), q, body);
  q.normalize();
}

void drift(GrainSet& grains, double dt) {
  parallelFor(grains.size(), [&](long g) {
    grains.position[g] += grains.velocity[g] * dt;
    freeRotation(grains.orientation[g], grains.angularMomentum[g], grains.principalInertia[g], dt);
  });
  grains.updateAngularVelocities();
}

}  // namespace rdem
