#include "physics/viscous_damping.hpp"

#include "support/parallel.hpp"

namespace rdem {

void applyViscousDamping(GrainSet& grains, double rate) {
  if (rate == 0.0) return;
  // The velocities here are the half-step ones the contact dashpots see (velocity Verlet,
  // physics/integrator.hpp): per step v -> v (1 - rate dt), exp(-rate t) to O((rate dt)^2).
  parallelFor(grains.size(), [&](long g) {
    grains.force[g] -= rate * grains.mass[g] * grains.velocity[g];
    grains.torque[g] -= rate * grains.angularMomentum[g];
  });
}

}  // namespace rdem
