// Packing fraction of grains inside the pressure sphere. Global: Phi = sum V_p / (4/3 pi R^3)
// (paper, section 4.1). Core: the fraction of a regular lattice of sample points, inside a
// concentric ball of radius coreRadius, that lie inside some grain (a point is inside an
// R-shape when its distance to the skeleton is at most R, or when it is inside a solid
// convex skeleton). The lattice is deterministic (no random numbers); its statistical error
// is about sqrt(Phi (1 - Phi) / points) and is reported.
#pragma once

#include "simulation/simulation.hpp"

namespace rdem {

struct PackingFraction {
  double global = 0.0;
  double core = 0.0;
  double coreRadius = 0.0;
  long corePoints = 0;     ///< lattice points inside the core ball
  double coreError = 0.0;  ///< sqrt(core (1 - core) / corePoints), an order of magnitude
};

/// The sum of the grains' volumes.
double totalGrainVolume(const Simulation& sim);

/// Needs a pressure sphere. pointsAcrossCore: lattice points along the core's diameter.
PackingFraction measurePackingFraction(const Simulation& sim, double coreRadius, int pointsAcrossCore = 100);

/// True when world point x lies in the posed R-shape.
bool insideRShape(const PosedShape& grain, const Vec3& x);

}  // namespace rdem
