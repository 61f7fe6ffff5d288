#include "physics/grain_set.hpp"
#include "support/parallel.hpp"

namespace rdem {

int GrainSet::add(int shapeIndex, double m, const Vec3& inertia, const Vec3& x, const Quat& q, const Vec3& v,
                  const Vec3& angularVelocityWorld) {
  shape.push_back(shapeIndex);
  mass.push_back(m);
  principalInertia.push_back(inertia);
  position.push_back(x);
  velocity.push_back(v);
  const Quat unit = q.normalized();
  orientation.push_back(unit);
  const Mat3 r = unit.toRotationMatrix();
  angularMomentum.push_back(r * inertia.cwiseProduct(r.transpose() * angularVelocityWorld));
  angularVelocity.push_back(angularVelocityWorld);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  return size() - 1;
}

void GrainSet::keep(const std::vector<int>& newIndex) {
  const auto compact = [&](auto& column) {
    size_t kept = 0;
    for (size_t g = 0; g < column.size(); ++g)
      if (newIndex[g] >= 0) column[kept++] = column[g];
    column.resize(kept);
  };
  compact(shape);
  compact(mass);
  compact(principalInertia);
  compact(position);
  compact(velocity);
  compact(angularMomentum);
  compact(orientation);
  compact(angularVelocity);
  compact(force);
  compact(torque);
}

void GrainSet::append(const GrainSet& from, int g) {
  shape.push_back(from.shape[g]);
  mass.push_back(from.mass[g]);
  principalInertia.push_back(from.principalInertia[g]);
  position.push_back(from.position[g]);
  velocity.push_back(from.velocity[g]);
  angularMomentum.push_back(from.angularMomentum[g]);
  orientation.push_back(from.orientation[g]);
  angularVelocity.push_back(from.angularVelocity[g]);
  force.push_back(from.force[g]);
  torque.push_back(from.torque[g]);
}

void GrainSet::updateAngularVelocities() {
  parallelFor(size(), [&](long g) { angularVelocity[g] = computeAngularVelocity(static_cast<int>(g)); });
}

}  // namespace rdem
