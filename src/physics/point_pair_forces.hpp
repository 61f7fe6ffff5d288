// The force loop of point grains (spheres) under a law without history: each Verlet pair's
// one possible contact is found and its force evaluated in one pass, and kept per pair (32
// bytes) instead of as a contact record (136) and a wrench (72). Simulation builds the
// records from these only when they are asked for (Simulation::grainContacts()). The forces
// are those of the contact loop (contact_forces.hpp) over the records the point narrow phase
// builds, bit for bit: the same calls on the same data, summed grain by grain in the same order.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "contact/contact_store.hpp"
#include "contact/narrow_phase.hpp"
#include "physics/contact_forces.hpp"
#include "physics/grain_set.hpp"
#include "support/parallel.hpp"

namespace rdem {

/// What the Verlet pairs exerted this step, per pair p: force[p] on i (j receives -force[p];
/// zero if the pair does not touch) and normal[p] = f_n >= 0 if it touches, -1 if not. Their
/// torques about either centre are zero: a contact lies on the line of the centres and these
/// laws have no tangential force. Apart, so that the gather reads 24 bytes a pair.
struct PairForces {
  std::vector<Vec3> force;
  std::vector<double> normal;
  bool touches(size_t p) const { return normal[p] >= 0.0; }
};

/// Point grains as the pair loop reads them: per grain, its one posed skeleton point, its
/// centre of mass and its sweeping radius (Simulation's posed cache and pointRadii_).
struct PointGrains {
  const Vec3* point = nullptr;
  const Vec3* centre = nullptr;
  const double* radius = nullptr;
};

/// The contact of pair (i, j) up to an overlap of `range`, j's image shifted by `shift` when
/// `Periodic`: pointContact() of the two grains' raw data (the point narrow phase's too).
template <bool Periodic>
inline bool pointPairContact(const PointGrains& grains, int i, int j, const Vec3& shift, double range,
                             ContactGeometry& out) {
  if constexpr (Periodic)
    return pointContact(grains.point[i], grains.radius[i], grains.centre[i], Vec3(grains.point[j] + shift),
                        grains.radius[j], Vec3(grains.centre[j] + shift), range, out);
  return pointContact(grains.point[i], grains.radius[i], grains.centre[i], grains.point[j], grains.radius[j],
                      grains.centre[j], range, out);
}

/// Every pair's force (out.force[p] and out.normal[p] for pairs[p], j's image images[p] in
/// `lattice`). curvature(c) gives a contact's R* for laws that use it. Returns whether some contact overlaps by more
/// than `deepFraction` of the smaller sweeping radius (Simulation::checkState's test).
/// `Scatter` (one thread only): also add each touching pair's force to sums[i] and subtract
/// it from sums[j], in the pairs' order. A grain's entries in NeighborList::pairsOfGrain are
/// in that order too, so each sum gets the additions gatherPointPairForces makes, in its
/// order, but for the zeros of the pairs that do not touch (which change no bit of a sum that
/// is never -0: see gravityForce).
template <bool Periodic, bool Scatter, class Law, class Curvature>
bool evaluatePointPairForces(const PairLaws<Law>& laws, const std::vector<std::pair<int, int>>& pairs,
                             const std::vector<LatticeImage>& images, const PeriodicLattice& lattice,
                             const PointGrains& points, const GrainSet& grains, double dt, double deepFraction,
                             PairForces& out, Curvature curvature, Vec3* sums) {
  const long n = static_cast<long>(pairs.size());
  out.force.resize(pairs.size());
  out.normal.resize(pairs.size());
  char tooDeep = 0;
  parallelSlices(n, [&](int t, int slices) {
    char deep = 0;
    for (long p = sliceBegin(n, t, slices); p < sliceBegin(n, t + 1, slices); ++p) {
      const auto [i, j] = pairs[p];
      constexpr int kAhead = 8;  // the partner's point is the loop's random access
      if (p + kAhead < n) {
        const int ahead = pairs[p + kAhead].second;
        __builtin_prefetch(points.point + ahead);
        __builtin_prefetch(points.radius + ahead);
        __builtin_prefetch(grains.velocity.data() + ahead);
      }
      Contact c{i, j, ContactGeometry{}, Vec3::Zero(), 0.0, Vec3::Zero()};
      Vec3 shift = Vec3::Zero();
      if constexpr (Periodic) shift = lattice.shift(images[p]);
      if (!pointPairContact<Periodic>(points, i, j, shift, 0.0, c.geometry)) {
        out.force[p].setZero();
        out.normal[p] = -1.0;
        continue;
      }
      Vec3 centreJ = grains.position[j], velocityJ = grains.velocity[j];
      if constexpr (Periodic) {
        c.geometry.image = images[p];
        centreJ = partnerCentre(c, grains, lattice);
        velocityJ += lattice.shiftVelocity(images[p]);
      }
      ContactKinematics kinematics = grainContactKinematics(c, grains, dt, centreJ, velocityJ);
      if constexpr (Law::usesCurvature) kinematics.curvatureRadius = curvature(c);
      Vec3 spring = Vec3::Zero();
      const ContactForce f = laws.betweenGrains(i, j).evaluate(kinematics, spring);
      const Vec3 onI = f.normal * c.geometry.normal + f.tangential;
      out.force[p] = onI;
      out.normal[p] = f.normal;
      if constexpr (Scatter) {
        sums[i] += onI;
        sums[j] -= onI;  // a - b is a + (-b): the gather's side * force with side = -1
      }
      deep |= !(-c.geometry.overlap <= deepFraction * std::min(points.radius[i], points.radius[j]));
    }
    if (deep) {
#pragma omp atomic write
      tooDeep = 1;
    }
  });
  return tooDeep != 0;
}

/// sums[g] = grain g's weight, for the scattering pair loop.
inline void startPairSums(const GrainSet& grains, const Vec3& gravity, Vec3* sums) {
  parallelFor(grains.size(), [&](long g) { sums[g] = gravityForce(grains, g, gravity); });
}

/// Force and torque on every grain whose weight and pairs' forces the pair loop has summed in
/// grains.force (`Scatter`): its boundary contacts added.
inline void finishScatteredPointPairForces(GrainSet& grains, const std::vector<Contact>& boundaryContacts,
                                           const std::vector<size_t>& grainBoundaryBegin) {
  parallelFor(grains.size(), [&](long g) {
    Vec3 force = grains.force[g];
    Vec3 torque = Vec3::Zero();
    addBoundaryContactForces(grains.position[g], boundaryContacts, grainBoundaryBegin[g], grainBoundaryBegin[g + 1],
                             nullptr, true, force, torque);
    grains.force[g] = force;
    grains.torque[g] = torque;
  });
}

/// Force and torque on every grain: its weight, its pairs' forces (in the neighbour list's
/// order, as gatherContactForces sums their contacts; those that do not touch add zero),
/// then its boundary contacts.
inline void gatherPointPairForces(GrainSet& grains, const Vec3& gravity, const PairForces& pairForces,
                                  const std::vector<int>& pairsOfGrainBegin, const std::vector<int>& pairsOfGrain,
                                  const std::vector<Contact>& boundaryContacts,
                                  const std::vector<size_t>& grainBoundaryBegin) {
  parallelFor(grains.size(), [&](long g) {
    Vec3 force = gravityForce(grains, g, gravity);
    Vec3 torque = Vec3::Zero();
    const int last = pairsOfGrainBegin[g + 1];
    for (int e = pairsOfGrainBegin[g]; e < last; ++e) {
      const int entry = pairsOfGrain[e];
      const double side = (entry & 1) ? -1.0 : 1.0;  // -1: g is the pair's j (exact: no branch)
      force += side * pairForces.force[entry >> 1];
    }
    addBoundaryContactForces(grains.position[g], boundaryContacts, grainBoundaryBegin[g], grainBoundaryBegin[g + 1],
                             nullptr, true, force, torque);
    grains.force[g] = force;
    grains.torque[g] = torque;
  });
}

}  // namespace rdem
