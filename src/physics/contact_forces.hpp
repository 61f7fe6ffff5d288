// The one contact loop: for every contact, build its kinematics from the two bodies'
// motion at the contact point, ask the force law, store the force in the contact and add
// it (and its torque about each centre of mass) to the bodies. Templated on the law so
// that no virtual call happens per contact; dispatched once per step from the variant.
#pragma once

#include <variant>
#include <vector>

#include "contact/contact_store.hpp"
#include "physics/force_laws.hpp"
#include "physics/grain_set.hpp"

namespace rdem {


/// Kinematics of the grain contact c between grains c.i and c.j.
inline ContactKinematics grainContactKinematics(const Contact& c, const GrainSet& grains, double dt) {
  const ContactGeometry& g = c.geometry;
  const Vec3 ri = g.point - grains.position[c.i];
  const Vec3 rj = g.point - grains.position[c.j];
  const Vec3 relative = (grains.velocity[c.i] + grains.angularVelocity[c.i].cross(ri)) -
                        (grains.velocity[c.j] + grains.angularVelocity[c.j].cross(rj));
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
inline ContactKinematics boundaryContactKinematics(const Contact& c, const GrainSet& grains, const Vec3& partnerVelocity,
                                                   double dt) {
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

/// Apply the force f (on i) at the contact point to grain g with sign +1 or -1.
inline void addContactForce(GrainSet& grains, int g, const Vec3& point, const Vec3& f) {
  grains.force[g] += f;
  grains.torque[g] += (point - grains.position[g]).cross(f);
}

// Threads: the law is evaluated for the contacts in parallel (each writes only its own
// contact), then the forces are gathered onto the grains in contact order on one thread,
// so that the sums, and the run, do not depend on the number of threads.
template <class Law>
void applyGrainContactForces(const Law& law, std::vector<Contact>& contacts, GrainSet& grains, double dt) {
  const long n = static_cast<long>(contacts.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    const ContactForce f = law.evaluate(grainContactKinematics(c, grains, dt), c.tangentialSpring);
    c.normalForce = f.normal;
    c.tangentialForce = f.tangential;
  }
  for (const Contact& c : contacts) {
    const Vec3 total = c.normalForce * c.geometry.normal + c.tangentialForce;
    addContactForce(grains, c.i, c.geometry.point, total);
    addContactForce(grains, c.j, c.geometry.point, -total);
  }
}

inline void applyGrainContactForces(const ForceLaw& law, std::vector<Contact>& contacts, GrainSet& grains, double dt) {
  std::visit([&](const auto& l) { applyGrainContactForces(l, contacts, grains, dt); }, law);
}

/// Boundary contacts: partnerVelocity(c.j) gives the boundary's velocity at the contact.
template <class Law, class PartnerVelocity>
void applyBoundaryContactForces(const Law& law, std::vector<Contact>& contacts, GrainSet& grains, double dt,
                                PartnerVelocity partnerVelocity) {
  for (Contact& c : contacts) {
    const ContactForce f =
        law.evaluate(boundaryContactKinematics(c, grains, partnerVelocity(c), dt), c.tangentialSpring);
    c.normalForce = f.normal;
    c.tangentialForce = f.tangential;
    addContactForce(grains, c.i, c.geometry.point, f.normal * c.geometry.normal + f.tangential);
  }
}

template <class PartnerVelocity>
void applyBoundaryContactForces(const ForceLaw& law, std::vector<Contact>& contacts, GrainSet& grains, double dt,
                                PartnerVelocity partnerVelocity) {
  std::visit([&](const auto& l) { applyBoundaryContactForces(l, contacts, grains, dt, partnerVelocity); }, law);
}

/// Elastic energy stored in a set of contacts.
inline double contactElasticEnergy(const ForceLaw& law, const std::vector<Contact>& contacts) {
  return std::visit(
      [&](const auto& l) {
        double e = 0.0;
        for (const Contact& c : contacts) e += l.elasticEnergy(c.geometry.overlap, c.tangentialSpring);
        return e;
      },
      law);
}

}  // namespace rdem
