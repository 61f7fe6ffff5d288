#include "physics/integrator.hpp"
#include "support/parallel.hpp"

#include <cmath>
#include <utility>

namespace rdem {
namespace {

/// cos(a) and sin(a)/a for an angle a > 0: for a < 0.01 (a step's turn of any grain that a
/// contact time step resolves) their Taylor series to a^8, exact to rounding (the next terms
/// are below 3e-27), without libm's sincos; else from it.
std::pair<double, double> halfAngleCosineAndSinc(double a) {
  if (a < 0.01) {
    const double a2 = a * a;
    const double cosine = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0)));
    const double sinc = 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0 * (1.0 - a2 / 72.0)));
    return {cosine, sinc};
  }
  return {std::cos(a), std::sin(a) / a};
}

/// Exact flow of the k-th term L_k^2 / (2 I_k) of the free-body Hamiltonian: a rotation of
/// the body about its own axis k by the angle (L_k / I_k) t. The body-frame L rotates the
/// opposite way, so that the world-frame L is unchanged.
void rotateAboutBodyAxis(int k, double angle, Quat& q, Vec3& bodyMomentum) {
  const Vec3 axis = Vec3::Unit(k);
  const Eigen::AngleAxisd rotation(angle, axis);
  q = q * Quat(rotation);
  bodyMomentum = rotation.inverse() * bodyMomentum;
}

/// Grain g's half kick: v += F/m h, L += torque h (h = dt/2).
void kick(GrainSet& grains, long g, double h) {
  grains.velocity[g] += grains.force[g] * (h / grains.mass[g]);
  grains.angularMomentum[g] += grains.torque[g] * h;
}

/// The exact flow of a spherical top (spheres, hexapods, cubes): omega = L / I is constant,
/// and the flow is one rotation by |omega| dt about it (its half angle's cosine and sine, not
/// five rotations). At rest (frictionless spheres keep omega = 0 exactly) q is left as it is.
void rotateSphericalTop(Quat& q, const Vec3& angularMomentumWorld, double moment, double dt) {
  const Vec3 omega = angularMomentumWorld / moment;
  const double omega2 = omega.squaredNorm();
  if (omega2 == 0.0) return;
  const double half = 0.5 * std::sqrt(omega2) * dt;  // half the angle turned (omega.norm() is that root)
  if (half > 0.0) {
    const auto [c, s] = halfAngleCosineAndSinc(half);
    const Vec3 axisPart = (s * 0.5 * dt) * omega;  // sin(half) omega / |omega|
    q = Quat(c, axisPart.x(), axisPart.y(), axisPart.z()) * q;
    q.normalize();
  }
}

}  // namespace

void halfKick(GrainSet& grains, double dt) {
  const double h = 0.5 * dt;
  parallelFor(grains.size(), [&](long g) {
    kick(grains, g, h);
    grains.angularVelocity[g] = grains.computeAngularVelocity(static_cast<int>(g));
  });
}

void freeRotation(Quat& q, const Vec3& angularMomentumWorld, const Vec3& inertia, double dt) {
  if (isIsotropic(inertia)) {
    rotateSphericalTop(q, angularMomentumWorld, inertia.x(), dt);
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

void kickAndDrift(GrainSet& grains, double dt) {
  const double h = 0.5 * dt;
  parallelFor(grains.size(), [&](long g) {
    kick(grains, g, h);
    grains.position[g] += grains.velocity[g] * dt;
    const Vec3& inertia = grains.principalInertia[g];
    if (isIsotropic(inertia)) {  // freeRotation's first case, inlined for spheres' sake
      rotateSphericalTop(grains.orientation[g], grains.angularMomentum[g], inertia.x(), dt);
      grains.angularVelocity[g] = grains.angularMomentum[g] / inertia.x();
    } else {
      freeRotation(grains.orientation[g], grains.angularMomentum[g], inertia, dt);
      grains.angularVelocity[g] = grains.computeAngularVelocity(static_cast<int>(g));
    }
  });
}

}  // namespace rdem
