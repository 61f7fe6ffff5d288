// Velocity-Verlet time integration of translations and rotations [Allen & Tildesley].
// One step is: half kick and drift (kickAndDrift), forces at the new positions, halfKick.
// Rotations: the angular momentum L (world frame) is kicked by the torque; the orientation
// drifts by the exact-flow splitting of the free rigid body about its principal axes
// (Dullweber, Reich & Leimkuhler, J. Chem. Phys. 107, 5840 (1997); "NO_SQUISH", Miller et
// al., J. Chem. Phys. 116, 8649 (2002)): symplectic, time-reversible, keeps |L| exactly and
// the kinetic energy without drift, so a free asymmetric body precesses correctly. A body
// whose three moments are equal (to 1e-9, see isIsotropic) turns at constant omega: one exact rotation.
#pragma once

#include "physics/grain_set.hpp"

namespace rdem {

/// v += F/m dt/2 and L += torque dt/2, then the world angular velocity, for every grain
/// (the step's closing half kick).
void halfKick(GrainSet& grains, double dt);

/// The step's opening half kick, then x += v dt and the orientation's free rotation for dt,
/// then the world angular velocity: one pass, grain by grain.
void kickAndDrift(GrainSet& grains, double dt);

/// Free rotation of one body for dt (body frame principal moments `inertia`).
void freeRotation(Quat& orientation, const Vec3& angularMomentumWorld, const Vec3& inertia, double dt);

}  // namespace rdem
