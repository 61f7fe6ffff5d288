// Energies of the grain system: kinetic (translation + rotation) and gravitational
// potential. The elastic energy of contacts belongs to the force law (contact_forces.hpp).
#pragma once

#include "physics/grain_set.hpp"

namespace rdem {

double translationalKineticEnergy(const GrainSet& grains);
/// sum of L . omega / 2 (uses the stored world angular velocities).
double rotationalKineticEnergy(const GrainSet& grains);
/// -sum m g . x (zero at the origin).
double gravitationalPotentialEnergy(const GrainSet& grains, const Vec3& gravity);

}  // namespace rdem
