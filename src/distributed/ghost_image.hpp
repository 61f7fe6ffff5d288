// Which copy of a grain a rank's ghost is. Each rank wraps its grains, ghosts too, into the
// periodic cell when it rebuilds its own lists, so an owner's refreshed state may be of
// another image than the ghost this rank's lists were built with. No MPI: pure geometry.
#pragma once

#include "geometry/periodic_lattice.hpp"

namespace rdem {

/// The image of the owner's grain (position x, velocity v) nearest to this rank's copy at
/// `copy`: x + shift(n), and across a sheared face v + the image's velocity. With no
/// periodic axis, (x, v) unchanged.
inline void asImageNearestTo(const PeriodicLattice& lattice, const Vec3& copy, Vec3& x, Vec3& v) {
  const LatticeImage n = lattice.nearestImage(copy - x);
  x += lattice.shift(n);
  v += lattice.shiftVelocity(n);
}

}  // namespace rdem
