// All grains, as parallel contiguous arrays split by use (after Box2D v3): bookkeeping
// (which shape), constant mass data, the simulation state the integrator advances, and
// the per-step force/torque accumulators. Frames: position, velocity, angular momentum,
// force and torque are in the world frame; principalInertia is in the body (principal)
// frame; orientation maps body to world.
#pragma once

#include <vector>

#include "geometry/math.hpp"

namespace rdem {

/// Three equal principal moments: angular velocity = L / I. "Equal" to 1e-9 relative: the
/// moments of curved shapes come from adaptive quadrature good to about 1e-11 (hexapods,
/// equal by symmetry, come out 1e-12 to 6e-12 apart), and treating moments 1e-9 apart as
/// equal changes omega by 1e-9 relative, far below the time integration's error.
inline bool isIsotropic(const Vec3& inertia) {
  return inertia.maxCoeff() - inertia.minCoeff() <= 1e-9 * inertia.maxCoeff();
}

struct GrainSet {
  // Bookkeeping.
  std::vector<int> shape;  ///< index into the simulation's shapes
  // Mass data (constant).
  std::vector<double> mass;
  std::vector<Vec3> principalInertia;  ///< I1 <= I2 <= I3, body frame
  // State.
  std::vector<Vec3> position, velocity, angularMomentum;
  std::vector<Quat> orientation;
  // Derived each step from the state.
  std::vector<Vec3> angularVelocity;  ///< world frame, R I^-1 R^T L
  // Accumulators.
  std::vector<Vec3> force, torque;

  int size() const { return static_cast<int>(mass.size()); }

  /// Append a grain; `angularVelocityWorld` sets its angular momentum.
  int add(int shapeIndex, double m, const Vec3& inertia, const Vec3& x, const Quat& q, const Vec3& v,
          const Vec3& angularVelocityWorld);

  /// Keep the grains g with newIndex[g] >= 0, grain g becoming grain newIndex[g] (the kept
  /// ones in their order: newIndex increasing over them, 0 to the number kept - 1).
  void keep(const std::vector<int>& newIndex);
  /// Append a copy of grain g of `from` (every column, the accumulators included).
  void append(const GrainSet& from, int g);

  /// World angular velocity of grain g from its angular momentum.
  Vec3 computeAngularVelocity(int g) const {
    if (isIsotropic(principalInertia[g])) return angularMomentum[g] / principalInertia[g].x();
    const Mat3 r = orientation[g].toRotationMatrix();
    return r * (r.transpose() * angularMomentum[g]).cwiseQuotient(principalInertia[g]);
  }
  void updateAngularVelocities();
};

}  // namespace rdem
