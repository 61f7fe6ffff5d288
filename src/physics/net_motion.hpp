// Removing the rigid-body motion of a whole assembly. Inside the frictionless pressure
// sphere nothing exerts a net torque about the centre (membrane forces are radial), so a
// net angular momentum in the initial random velocities would survive as a rigid rotation
// of the whole packing that no contact can dissipate: the kinetic energy would never
// reach the stop criterion. Frames: world; about the centre of mass of the grains.
#pragma once

#include "physics/grain_set.hpp"

namespace rdem {

/// Subtract the centre-of-mass velocity and the rigid rotation Omega = I_orbital^-1 L_total
/// from every grain's velocity, so that the total momentum and the total angular momentum
/// (orbital plus spin) about the centre of mass become zero. Spins are left as they are.
void removeNetMotion(GrainSet& grains);

}  // namespace rdem
