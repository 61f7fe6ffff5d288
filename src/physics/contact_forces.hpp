// The one contact loop: for every contact, build its kinematics from the two bodies'
// motion at the contact point, ask the force law, store the force in the contact and add
// it (and its torque about each centre of mass) to the bodies. Templated on the law so
// that no virtual call happens per contact; dispatched once per step from the variant.
#pragma once

#include <array>
#include <variant>
#include <vector>

#include "contact/contact_store.hpp"
#include "contact/contact_weight.hpp"
#include "physics/cohesion.hpp"
#include "physics/force_laws.hpp"
#include "physics/grain_set.hpp"
#include "physics/rolling_resistance.hpp"
#include "support/parallel.hpp"

namespace rdem {

/// Which law acts on a contact: with one material, `single` everywhere; with M, the law of
/// the pair (material of grain i, material of grain j or of the boundary), from a table of
/// M x M laws of one type (symmetric).
template <class Law>
struct PairLaws {
  const Law* single = nullptr;
  int materials = 1;
  std::array<const Law*, kMaxMaterials * kMaxMaterials> table{};
  const int* materialOfShape = nullptr;
  const int* shapeOfGrain = nullptr;
  const int* materialOfBoundary = nullptr;

  const Law& betweenGrains(int i, int j) const {
    if (materials == 1) [[likely]]
      return *single;
    return *table[materialOfShape[shapeOfGrain[i]] * materials + materialOfShape[shapeOfGrain[j]]];
  }
  const Law& againstBoundary(int i, int boundary) const {
    if (materials == 1) [[likely]]
      return *single;
    return *table[materialOfShape[shapeOfGrain[i]] * materials + materialOfBoundary[boundary]];
  }
};

/// The materials of a simulation: M, the M x M pair laws (empty for one material: the
/// simulation's law), each shape's and each boundary's material.
struct MaterialSet {
  int count = 1;
  std::vector<ForceLaw> pairLaws;
  std::vector<int> shapeMaterial, boundaryMaterial;

  /// The pair table for the law type of `law` (the alternative every pair law holds).
  template <class Law>
  PairLaws<Law> lawsFor(const Law& law, const GrainSet& grains) const {
    PairLaws<Law> p;
    p.single = &law;
    p.materials = count;
    if (count > 1) {
      for (int k = 0; k < count * count; ++k) p.table[k] = std::get_if<Law>(&pairLaws[k]);
      p.materialOfShape = shapeMaterial.data();
      p.shapeOfGrain = grains.shape.data();
      p.materialOfBoundary = boundaryMaterial.data();
    }
    return p;
  }
};

/// The law's force. With cohesion, contacts are found up to its range, and the law acts only
/// on those that touch (overlap < 0); the caller adds the pull (Cohesion::normalForce).
template <class Law>
ContactForce repulsiveForce(const Law& law, const Cohesion& cohesion, const ContactKinematics& k,
                            Vec3& tangentialSpring) {
  if (cohesion.active() && k.overlap >= 0.0) [[unlikely]] {
    tangentialSpring.setZero();
    return ContactForce{};
  }
  return law.evaluate(k, tangentialSpring);
}

/// Grain c.j's centre as contact c sees it: that of its image c.geometry.image (the grain's
/// own centre but in a periodic cell, geometry/periodic_lattice.hpp).
inline Vec3 partnerCentre(const Contact& c, const GrainSet& grains, const PeriodicLattice& lattice) {
  const Vec3& x = grains.position[c.j];
  return isOrigin(c.geometry.image) ? x : Vec3(x + lattice.shift(c.geometry.image));
}

/// The moment of inertia of grain g about the unit axis through `point`:
/// a.(I a) + m |r x a|^2 (r from the centre of mass to the point).
inline double inertiaAboutAxis(const GrainSet& grains, int g, const Vec3& point, const Vec3& axis) {
  const Vec3 body = grains.orientation[g].conjugate() * axis;
  const Vec3 r = point - grains.position[g];
  return body.dot(grains.principalInertia[g].cwiseProduct(body)) + grains.mass[g] * r.cross(axis).squaredNorm();
}

/// The rolling and twisting springs of a contact with repulsive normal force f_n (the law's
/// stiffness and R* as in `k`): the torque on i (physics/rolling_resistance.hpp). j < 0: a
/// boundary (not rotating, of infinite inertia). `jShift`: the periodic image of j touched.
template <class Law>
Vec3 resistanceTorque(const Law& law, const RollingResistance& rolling, const ContactKinematics& k, double normalForce,
                      const Vec3& relativeAngularVelocity, const GrainSet& grains, int i, int j, const Vec3& point,
                      AngularSprings& springs, const Vec3& jShift = Vec3::Zero()) {
  AngularKinematics a;
  a.normal = k.normal;
  a.relativeAngularVelocity = relativeAngularVelocity;
  a.normalForce = normalForce;
  a.normalStiffness = law.normalStiffnessAt(k.overlap, k.curvatureRadius);
  a.curvatureRadius = k.curvatureRadius;
  a.timeStep = k.timeStep;
  return angularSpringTorque(rolling, a, springs, [&](const Vec3& axis) {
    const double ii = inertiaAboutAxis(grains, i, point, axis);
    if (j < 0) return ii;
    const double ij = inertiaAboutAxis(grains, j, point - jShift, axis);
    return ii * ij / (ii + ij);
  });
}

/// Kinematics of the grain contact c between grains c.i and c.j, j's centre and velocity those
/// of the image it touches (`centreJ`, `velocityJ`: its own but across a periodic cell's
/// faces, where a sheared cell's images also move relative to it).
/// (Always inlined: the body of the contact loops.)
[[gnu::always_inline]] inline ContactKinematics grainContactKinematics(const Contact& c, const GrainSet& grains,
                                                                       double dt, const Vec3& centreJ,
                                                                       const Vec3& velocityJ) {
  const ContactGeometry& g = c.geometry;
  const Vec3 ri = g.point - grains.position[c.i];
  const Vec3 rj = g.point - centreJ;
  const Vec3 relative = (grains.velocity[c.i] + grains.angularVelocity[c.i].cross(ri)) -
                        (velocityJ + grains.angularVelocity[c.j].cross(rj));
  ContactKinematics k;
  k.overlap = g.overlap;
  k.normal = g.normal;
  k.normalVelocity = relative.dot(g.normal);
  k.tangentialVelocity = relative - k.normalVelocity * g.normal;
  const double mi = grains.mass[c.i], mj = grains.mass[c.j];
  k.effectiveMass = mi * mj / (mi + mj);
  k.timeStep = dt;
  return k;
}

/// Kinematics of grain c.i against a partner of infinite mass moving at `partnerVelocity`.
inline ContactKinematics boundaryContactKinematics(const Contact& c, const GrainSet& grains,
                                                   const Vec3& partnerVelocity, double dt) {
  const ContactGeometry& g = c.geometry;
  const Vec3 ri = g.point - grains.position[c.i];
  const Vec3 relative = grains.velocity[c.i] + grains.angularVelocity[c.i].cross(ri) - partnerVelocity;
  ContactKinematics k;
  k.overlap = g.overlap;
  k.normal = g.normal;
  k.normalVelocity = relative.dot(g.normal);
  k.tangentialVelocity = relative - k.normalVelocity * g.normal;
  k.effectiveMass = grains.mass[c.i];
  k.timeStep = dt;
  return k;
}

/// What a grain contact does to its two grains, in 72 contiguous bytes for the gather:
/// `force` on i (j receives -force) and the torque about each centre of mass.
struct PairWrench {
  Vec3 force, torqueOnI, torqueOnJ;
};

// `pointGrains`: every grain is a point grain (a sphere); see the torque below.
//
// Threads: the law is evaluated for the contacts in parallel (each writes only its own
// contact and wrench); gatherContactForces() then sums the wrenches grain by grain, each
// grain over its contacts in a fixed order, so that the sums, and the run, do not depend
// on the number of threads, and no two threads write the same grain.
//
// Blended contacts (weight < 1, contact/handover_blend.hpp) store weight * E and exert the
// force of that potential: the law's force times the weight, plus -E grad(weight), where
// weigh(c) gives the weight and its gradient (contact/contact_weight.hpp) at the current
// poses. Other contacts never call it. curvature(c) gives the contact's R*
// (contact/contact_curvature.hpp), asked only by laws that use it and by the rolling
// resistance. With rolling resistance, angular[k] holds contact k's springs and torque.
// Periodic: contacts may be with a periodic image of j (`lattice`); instantiated apart so that
// a system without periodic axes pays nothing for it.
template <bool Periodic, class Law, class Weigh, class Curvature>
void evaluateGrainContactForces(const PairLaws<Law>& laws, const Cohesion& cohesion, const RollingResistance& rolling,
                                std::vector<Contact>& contacts, std::vector<AngularSprings>& angular,
                                const GrainSet& grains, double dt, const PeriodicLattice& lattice,
                                std::vector<PairWrench>& wrenches, bool pointGrains, Weigh weigh, Curvature curvature) {
  wrenches.resize(contacts.size());
  const bool resists = rolling.active();
  parallelFor(static_cast<long>(contacts.size()), [&](long k) {
    Contact& c = contacts[k];
    const Law& law = laws.betweenGrains(c.i, c.j);
    Vec3 image, imageVelocity;
    const Vec3* centreJ = &grains.position[c.j];
    const Vec3* velocityJ = &grains.velocity[c.j];
    if constexpr (Periodic) {
      image = partnerCentre(c, grains, lattice);
      centreJ = &image;
      imageVelocity = grains.velocity[c.j] + lattice.shiftVelocity(c.geometry.image);
      velocityJ = &imageVelocity;
    }
    ContactKinematics kinematics = grainContactKinematics(c, grains, dt, *centreJ, *velocityJ);
    if (Law::usesCurvature || resists) kinematics.curvatureRadius = curvature(c);
    ContactForce f = repulsiveForce(law, cohesion, kinematics, c.tangentialSpring);
    Vec3 couple = Vec3::Zero();
    if (resists) [[unlikely]]
      couple = resistanceTorque(law, rolling, kinematics, f.normal,
                                grains.angularVelocity[c.i] - grains.angularVelocity[c.j], grains, c.i, c.j,
                                c.geometry.point, angular[k], *centreJ - grains.position[c.j]);
    if (cohesion.active()) [[unlikely]]
      f.normal += cohesion.normalForce(kinematics.overlap);
    const bool blended = c.geometry.weight < 1.0f;
    ContactWeight blend;
    if (blended) [[unlikely]] {
      blend = weigh(c);
      f.normal *= blend.weight;
      f.tangential *= blend.weight;
      if (resists) {
        couple *= blend.weight;
        angular[k].torque = couple;
      }
    }
    PairWrench& w = wrenches[k];
    w.force = f.normal * c.geometry.normal + f.tangential;
    // A point grain's contact lies on the line of the two centres: its normal force has no
    // torque about either (exactly, not to rounding: frictionless spheres keep omega = 0).
    const Vec3& turning = pointGrains ? f.tangential : w.force;
    w.torqueOnI = (c.geometry.point - grains.position[c.i]).cross(turning);
    w.torqueOnJ = (*centreJ - c.geometry.point).cross(turning);
    if (resists) [[unlikely]] {
      w.torqueOnI += couple;
      w.torqueOnJ -= couple;
    }
    if (blended) [[unlikely]] {  // -E grad(weight)
      double energy = law.elasticEnergy(c.geometry.overlap, kinematics.curvatureRadius, c.tangentialSpring) +
                      cohesion.potential(c.geometry.overlap);
      if (resists)
        energy += angularSpringEnergy(rolling, angular[k],
                                      law.normalStiffnessAt(c.geometry.overlap, kinematics.curvatureRadius),
                                      kinematics.curvatureRadius);
      w.force -= energy * blend.forceOnI;
      w.torqueOnI -= energy * blend.torqueOnI;
      w.torqueOnJ -= energy * blend.torqueOnJ;
    }
    c.normalForce = f.normal;
    c.tangentialForce = f.tangential;
  });
}

template <class Weigh, class Curvature>
void evaluateGrainContactForces(const ForceLaw& law, const MaterialSet& materials, const Cohesion& cohesion,
                                const RollingResistance& rolling, std::vector<Contact>& contacts,
                                std::vector<AngularSprings>& angular, const GrainSet& grains, double dt,
                                const PeriodicLattice& lattice, std::vector<PairWrench>& wrenches, bool pointGrains,
                                Weigh weigh, Curvature curvature) {
  std::visit(
      [&](const auto& l) {
        if (lattice.any())
          evaluateGrainContactForces<true>(materials.lawsFor(l, grains), cohesion, rolling, contacts, angular, grains,
                                           dt, lattice, wrenches, pointGrains, weigh, curvature);
        else
          evaluateGrainContactForces<false>(materials.lawsFor(l, grains), cohesion, rolling, contacts, angular, grains,
                                            dt, lattice, wrenches, pointGrains, weigh, curvature);
      },
      law);
}

/// Boundary contacts: partnerVelocity(c) gives the boundary's velocity at the contact,
/// curvature(c) its R*. Boundaries do not rotate: the rolling resistance acts on the grain's
/// own angular velocity (its torque in angular[k].torque, gathered by gatherContactForces).
template <class Law, class PartnerVelocity, class Curvature>
void evaluateBoundaryContactForces(const PairLaws<Law>& laws, const Cohesion& cohesion,
                                   const RollingResistance& rolling, std::vector<Contact>& contacts,
                                   std::vector<AngularSprings>& angular, const GrainSet& grains, double dt,
                                   PartnerVelocity partnerVelocity, Curvature curvature) {
  const bool resists = rolling.active();
  parallelFor(static_cast<long>(contacts.size()), [&](long k) {
    Contact& c = contacts[k];
    const Law& law = laws.againstBoundary(c.i, c.j);
    ContactKinematics kinematics = boundaryContactKinematics(c, grains, partnerVelocity(c), dt);
    if (Law::usesCurvature || resists) kinematics.curvatureRadius = curvature(c);
    ContactForce f = repulsiveForce(law, cohesion, kinematics, c.tangentialSpring);
    if (resists) [[unlikely]]
      resistanceTorque(law, rolling, kinematics, f.normal, grains.angularVelocity[c.i], grains, c.i, -1,
                       c.geometry.point, angular[k]);
    if (cohesion.active()) [[unlikely]]
      f.normal += cohesion.normalForce(kinematics.overlap);
    c.normalForce = f.normal;
    c.tangentialForce = f.tangential;
  });
}

template <class PartnerVelocity, class Curvature>
void evaluateBoundaryContactForces(const ForceLaw& law, const MaterialSet& materials, const Cohesion& cohesion,
                                   const RollingResistance& rolling, std::vector<Contact>& contacts,
                                   std::vector<AngularSprings>& angular, const GrainSet& grains, double dt,
                                   PartnerVelocity partnerVelocity, Curvature curvature) {
  std::visit(
      [&](const auto& l) {
        evaluateBoundaryContactForces(materials.lawsFor(l, grains), cohesion, rolling, contacts, angular, grains, dt,
                                      partnerVelocity, curvature);
      },
      law);
}

/// Adds to a grain's `force` and `torque` (about its centre x) those of its boundary contacts
/// [begin, end), with their rolling and twisting torques when `angular` is not null (indexed
/// as the contacts). `pointGrain`: a sphere, whose contacts' normals pass through its centre,
/// so that only their tangential force has a torque.
inline void addBoundaryContactForces(const Vec3& x, const std::vector<Contact>& contacts, size_t begin, size_t end,
                                     const AngularSprings* angular, bool pointGrain, Vec3& force, Vec3& torque) {
  for (size_t k = begin; k < end; ++k) {
    const Contact& c = contacts[k];
    const Vec3 f = c.normalForce * c.geometry.normal + c.tangentialForce;
    force += f;
    torque += (c.geometry.point - x).cross(pointGrain ? c.tangentialForce : f);
    if (angular) [[unlikely]]
      torque += angular[k].torque;
  }
}

/// Every grain's force before its pairs: its weight. A gravity component of -0 is taken as
/// +0, so that no sum of forces is ever -0 and adding a zero changes none of its bits (from
/// +0 or a non-zero value, IEEE round-to-nearest reaches -0 only by adding -0 to -0).
inline Vec3 gravityForce(const GrainSet& grains, long g, const Vec3& gravity) {
  return grains.mass[g] * Vec3(gravity + Vec3::Zero());
}

/// Force and torque on every grain: gravity, then its grain contacts' wrenches pair by
/// pair (in the neighbour list's order, `pairsOfGrain` as in NeighborList), then its
/// boundary contacts (the boundary store is grouped by grain), with their rolling and
/// twisting torques when `boundaryAngular` is not empty. `pointGrains`: every grain is a
/// point grain (a sphere), whose boundary contacts' normals pass through its centre, so
/// that only their tangential force has a torque.
inline void gatherContactForces(GrainSet& grains, const Vec3& gravity, const std::vector<PairWrench>& grainWrenches,
                                const std::vector<size_t>& pairContactBegin, const std::vector<int>& pairsOfGrainBegin,
                                const std::vector<int>& pairsOfGrain, const std::vector<Contact>& boundaryContacts,
                                const std::vector<size_t>& grainBoundaryBegin,
                                const std::vector<AngularSprings>& boundaryAngular, bool pointGrains) {
  const bool couples = !boundaryAngular.empty();
  parallelFor(grains.size(), [&](long g) {
    Vec3 force = gravityForce(grains, g, gravity);
    Vec3 torque = Vec3::Zero();
    const Vec3& x = grains.position[g];
    // The pairs (i, g) with i < g come first, one by one; then the pairs (g, j), which are
    // consecutive in the (i, j)-sorted list, so their contacts are one contiguous run.
    const int last = pairsOfGrainBegin[g + 1];
    for (int e = pairsOfGrainBegin[g]; e < last; ++e) {
      const int pair = pairsOfGrain[e] >> 1;
      if (pairsOfGrain[e] & 1) {  // g is the pair's j
        for (size_t k = pairContactBegin[pair]; k < pairContactBegin[pair + 1]; ++k) {
          force -= grainWrenches[k].force;
          torque += grainWrenches[k].torqueOnJ;
        }
        continue;
      }
      const size_t end = pairContactBegin[(pairsOfGrain[last - 1] >> 1) + 1];
      for (size_t k = pairContactBegin[pair]; k < end; ++k) {
        force += grainWrenches[k].force;
        torque += grainWrenches[k].torqueOnI;
      }
      break;
    }
    addBoundaryContactForces(x, boundaryContacts, grainBoundaryBegin[g], grainBoundaryBegin[g + 1],
                             couples ? boundaryAngular.data() : nullptr, pointGrains, force, torque);
    grains.force[g] = force;
    grains.torque[g] = torque;
  });
}

/// Elastic energy stored in a set of contacts (blended ones with their weight), with their
/// rolling and twisting springs (`angular`, empty without them); curvature(c) gives a
/// contact's R*, asked only by laws that use it and by the rolling resistance.
template <class Curvature>
double contactElasticEnergy(const ForceLaw& law, const MaterialSet& materials, const GrainSet& grains,
                            const Cohesion& cohesion, const RollingResistance& rolling,
                            const std::vector<Contact>& contacts, const std::vector<AngularSprings>& angular,
                            bool onBoundaries, Curvature curvature) {
  const bool resists = rolling.active() && angular.size() == contacts.size();
  return std::visit(
      [&](const auto& single) {
        const auto laws = materials.lawsFor(single, grains);
        return deterministicSum(static_cast<long>(contacts.size()), [&](long k) {
          const Contact& c = contacts[k];
          const auto& l = onBoundaries ? laws.againstBoundary(c.i, c.j) : laws.betweenGrains(c.i, c.j);
          double radius = 0.0;
          if (std::decay_t<decltype(l)>::usesCurvature || resists) radius = curvature(c);
          double energy =
              l.elasticEnergy(c.geometry.overlap, radius, c.tangentialSpring) + cohesion.potential(c.geometry.overlap);
          if (resists)
            energy += angularSpringEnergy(rolling, angular[k], l.normalStiffnessAt(c.geometry.overlap, radius), radius);
          return c.geometry.weight < 1.0f ? c.geometry.weight * energy : energy;
        });
      },
      law);
}

}  // namespace rdem
