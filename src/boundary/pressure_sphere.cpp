#include "boundary/pressure_sphere.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "boundary/boundary.hpp"

namespace rdem {

double PressureSphere::area() const { return 4.0 * std::numbers::pi * radius * radius; }

double PressureSphere::volume() const { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }

Vec3 PressureSphere::surfaceVelocity(const Vec3& x) const {
  const Vec3 d = x - center;
  const double r = d.norm();
  return r > 0.0 ? Vec3(radialVelocity * d / r) : Vec3::Zero();
}

int PressureSphere::findContacts(const PosedShape& grain, double range, std::vector<ContactGeometry>& out) const {
  const Shape& s = *grain.shape;
  // The whole grain is deeper inside than the range: nothing to do. First without the square
  // root, with a margin far above rounding so that it only skips grains the exact test skips.
  const double reach = radius - range - s.boundingRadius;
  const double centre2 = (grain.center - center).squaredNorm();
  if (reach > 0.0 && centre2 < (1.0 - 1e-9) * reach * reach) return 0;
  if (std::sqrt(centre2) + s.boundingRadius <= radius - range) return 0;
  int found = 0;
  for (int v = 0; v < s.vertexCount(); ++v) {
    const Vec3 d = grain.vertices[v] - center;
    const double r = d.norm();
    const double overlap = radius - r - s.radius;
    if (overlap >= range) continue;
    ContactGeometry c;
    c.type = ContactType::VertexBoundary;
    c.featureI = v;
    c.featureJ = 0;
    // Towards the centre; a vertex exactly at the centre of a tiny membrane gets any axis.
    c.normal = r > 0.0 ? Vec3(-d / r) : Vec3::UnitZ();
    c.overlap = overlap;
    c.point = grain.vertices[v] - c.normal * (s.radius + 0.5 * overlap);
    out.push_back(c);
    ++found;
  }
  return found;
}

void PressureSphere::halfKick(double dt) {
  // Eq. 6, M R'' = F_out - p 4 pi R^2, plus the optional damping -(p 4 pi R^2 / v*) R'.
  // F_out = F_rest - C R': what does not depend on the membrane's own speed, and its
  // dashpots. Both damping terms take the new R' (backward Euler over the half step).
  const double h = 0.5 * dt;
  const double pushed = pressure * area();
  const double terminalDamping = terminalSpeed > 0.0 ? pushed / terminalSpeed : 0.0;
  const double rest = outwardForce + contactDamping * velocityAtForces;
  radialVelocity =
      (radialVelocity + h / mass * (rest - pushed)) / (1.0 + h / mass * (contactDamping + terminalDamping));
}

void PressureSphere::takeLoad(const BoundaryLoad& load) {
  // The grains push the membrane outward with their normal forces (the contact normal points
  // inward, from the membrane to the grain).
  outwardForce = load.normalForce;
  contactDamping = load.normalDamping;
  velocityAtForces = radialVelocity;
}

PressureSphere PressureSphere::example() {
  PressureSphere s;
  s.center = Vec3(0.1, 0.2, -0.3);
  s.radius = 2.0;
  s.radialVelocity = -0.4;
  s.mass = 3.0;
  s.pressure = 5.0;
  s.terminalSpeed = 0.7;
  s.outwardForce = 1.5;
  s.contactDamping = 0.2;
  s.velocityAtForces = -0.3;
  return s;
}

std::optional<std::string> PressureSphere::failure() const {
  if (!(std::isfinite(mass) && mass > 0.0 && std::isfinite(pressure) && pressure >= 0.0 && center.allFinite() &&
        std::isfinite(terminalSpeed) && terminalSpeed >= 0.0))
    return "the pressure sphere's mass, pressure, centre or terminal speed is not valid";
  if (std::isfinite(radius) && radius > 0.0 && std::isfinite(radialVelocity)) return std::nullopt;
  std::ostringstream what;
  what << "the pressure sphere's radius became " << radius
       << " (its fictitious mass may be too small for the pressure)";
  return what.str();
}

std::string PressureSphere::deepOverlapHint() const {
  std::ostringstream hint;
  hint << " (the membrane's fictitious mass " << mass << " may be too small for the pressure " << pressure
       << ": it drags the grains it meets too hard)";
  return hint.str();
}

}  // namespace rdem
