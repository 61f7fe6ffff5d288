#include "distributed/records.hpp"

namespace rdem {

GrainRecord recordOf(const GrainSet& grains, int g, long id) {
  GrainRecord r;
  r.id = id;
  r.shape = grains.shape[g];
  r.mass = grains.mass[g];
  r.principalInertia = asArray(grains.principalInertia[g]);
  r.position = asArray(grains.position[g]);
  r.velocity = asArray(grains.velocity[g]);
  r.angularMomentum = asArray(grains.angularMomentum[g]);
  r.angularVelocity = asArray(grains.angularVelocity[g]);
  const Quat& q = grains.orientation[g];
  r.orientation = {q.x(), q.y(), q.z(), q.w()};
  r.force = asArray(grains.force[g]);
  r.torque = asArray(grains.torque[g]);
  return r;
}

void appendRecord(GrainSet& grains, const GrainRecord& r) {
  grains.shape.push_back(r.shape);
  grains.mass.push_back(r.mass);
  grains.principalInertia.push_back(asVec3(r.principalInertia));
  grains.position.push_back(asVec3(r.position));
  grains.velocity.push_back(asVec3(r.velocity));
  grains.angularMomentum.push_back(asVec3(r.angularMomentum));
  grains.angularVelocity.push_back(asVec3(r.angularVelocity));
  grains.orientation.push_back(Quat(r.orientation[3], r.orientation[0], r.orientation[1], r.orientation[2]));
  grains.force.push_back(asVec3(r.force));
  grains.torque.push_back(asVec3(r.torque));
}

ContactRecord contactRecordOf(const Contact& c, const std::vector<long>& ids, bool withBoundary,
                              const AngularSprings* angular) {
  ContactRecord r;
  r.i = ids[c.i];
  r.j = withBoundary ? c.j : ids[c.j];
  r.withBoundary = withBoundary ? 1 : 0;
  const ContactGeometry& g = c.geometry;
  r.type = static_cast<int>(g.type);
  r.featureI = g.featureI;
  r.featureJ = g.featureJ;
  r.image = {g.image[0], g.image[1], g.image[2]};
  r.weight = g.weight;
  r.normal = asArray(g.normal);
  r.point = asArray(g.point);
  r.overlap = g.overlap;
  r.tangentialSpring = asArray(c.tangentialSpring);
  r.normalForce = c.normalForce;
  r.tangentialForce = asArray(c.tangentialForce);
  if (angular)
    r.angularSprings = {angular->rolling.x(), angular->rolling.y(), angular->rolling.z(), angular->twisting,
                        angular->torque.x(),  angular->torque.y(),  angular->torque.z()};
  return r;
}

Contact contactOf(const ContactRecord& r, int i, int j) {
  Contact c;
  c.i = i;
  c.j = j;
  ContactGeometry& g = c.geometry;
  g.type = static_cast<ContactType>(r.type);
  g.featureI = r.featureI;
  g.featureJ = r.featureJ;
  g.image = {static_cast<std::int8_t>(r.image[0]), static_cast<std::int8_t>(r.image[1]),
             static_cast<std::int8_t>(r.image[2])};
  g.weight = r.weight;
  g.normal = asVec3(r.normal);
  g.point = asVec3(r.point);
  g.overlap = r.overlap;
  c.tangentialSpring = asVec3(r.tangentialSpring);
  c.normalForce = r.normalForce;
  c.tangentialForce = asVec3(r.tangentialForce);
  return c;
}

AngularSprings angularSpringsOf(const ContactRecord& r) {
  const auto& a = r.angularSprings;
  return AngularSprings{Vec3(a[0], a[1], a[2]), a[3], Vec3(a[4], a[5], a[6])};
}

}  // namespace rdem
