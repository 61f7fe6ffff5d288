// Background viscous damping: a drag on every grain's absolute motion, force -gamma m v and
// torque -gamma L (world frame), so that the kinetic energy of a free grain decays as
// exp(-2 gamma t). Not in the paper: its only dissipation is the contact dashpot (eq. 1).
// Optional (rate 0 turns it off); it changes the path to a static packing, not the packing's
// force balance, because the drag vanishes with the velocities. It exists for the slow
// modes the dashpots barely touch: a near-round plate spinning in its plane, grains sliding
// past each other without frictional contact (the compaction's creeping tail). Peers: LAMMPS
// `fix viscous` (force -gamma v), LIGGGHTS `fix viscous`.
#pragma once

#include "physics/grain_set.hpp"

namespace rdem {

/// force -= rate m v and torque -= rate L for every grain (rate in 1 / time, >= 0).
void applyViscousDamping(GrainSet& grains, double rate);

}  // namespace rdem
