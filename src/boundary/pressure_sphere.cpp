#include "boundary/pressure_sphere.hpp"

#include <cmath>
#include <numbers>

namespace rdem {

double PressureSphere::area() const { return 4.0 * std::numbers::pi * radius * radius; }

double PressureSphere::volume() const { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }

Vec3 PressureSphere::surfaceVelocity(const Vec3& x) const {
  const Vec3 d = x - center;
  const double r = d.norm();
  return r > 0.0 ? Vec3(radialVelocity * d / r) : Vec3::Zero();
}

int findSphereContacts(const PressureSphere& sphere, int boundaryId, const PosedShape& grain, double range,
                       std::vector<ContactGeometry>& out) {
  const Shape& s = *grain.shape;
  // The whole grain is deeper inside than the range: nothing to do.
  if ((grain.center - sphere.center).norm() + s.boundingRadius <= sphere.radius - range) return 0;
  int found = 0;
  for (int v = 0; v < s.vertexCount(); ++v) {
    const Vec3 d = grain.vertices[v] - sphere.center;
    const double r = d.norm();
    const double overlap = sphere.radius - r - s.radius;
    if (overlap >= range) continue;
    ContactGeometry c;
    c.type = ContactType::VertexSphere;
    c.featureI = v;
    c.featureJ = boundaryId;
    // Towards the centre; a vertex exactly at the centre of a tiny membrane gets any axis.
    c.normal = r > 0.0 ? Vec3(-d / r) : Vec3::UnitZ();
    c.overlap = overlap;
    c.point = grain.vertices[v] - c.normal * (s.radius + 0.5 * overlap);
    out.push_back(c);
    ++found;
  }
  return found;
}

void halfKick(PressureSphere& sphere, double dt) {
  // Eq. 6, M R'' = F_out - p 4 pi R^2, plus the optional damping -(p 4 pi R^2 / v*) R'.
  // F_out = F_rest - C R': what does not depend on the membrane's own speed, and its
  // dashpots. Both damping terms take the new R' (backward Euler over the half step).
  const double h = 0.5 * dt;
  const double pushed = sphere.pressure * sphere.area();
  const double terminalDamping = sphere.terminalSpeed > 0.0 ? pushed / sphere.terminalSpeed : 0.0;
  const double rest = sphere.outwardForce + sphere.contactDamping * sphere.velocityAtForces;
  sphere.radialVelocity = (sphere.radialVelocity + h / sphere.mass * (rest - pushed)) /
                          (1.0 + h / sphere.mass * (sphere.contactDamping + terminalDamping));
}

void drift(PressureSphere& sphere, double dt) { sphere.radius += dt * sphere.radialVelocity; }

}  // namespace rdem
