#include "boundary/wall.hpp"

#include <cmath>

namespace rdem {

int Wall::findContacts(const PosedShape& grain, double range, std::vector<ContactGeometry>& out) const {
  const Shape& s = *grain.shape;
  // The whole grain is farther than its bounding radius from the plane: nothing to do.
  if ((grain.center - point).dot(normal) >= s.boundingRadius + range) return 0;
  int found = 0;
  for (int v = 0; v < s.vertexCount(); ++v) {
    const double height = (grain.vertices[v] - point).dot(normal);
    const double overlap = height - s.radius;
    if (overlap >= range) continue;
    ContactGeometry c;
    c.type = ContactType::VertexBoundary;
    c.featureI = v;
    c.featureJ = 0;
    c.normal = normal;
    c.overlap = overlap;
    c.point = grain.vertices[v] - normal * (s.radius + 0.5 * overlap);
    out.push_back(c);
    ++found;
  }
  return found;
}

Wall Wall::example() {
  Wall w;
  w.point = Vec3(0.1, -0.2, 0.3);
  w.normal = Vec3(1.0, 2.0, 2.0) / 3.0;
  w.velocity = Vec3(0.3, -0.1, 0.2);
  return w;
}

std::optional<std::string> Wall::failure() const {
  if (point.allFinite() && velocity.allFinite() && std::abs(normal.norm() - 1.0) < 1e-9) return std::nullopt;
  return "its point, normal or velocity is not finite, or its normal is not a unit vector";
}

}  // namespace rdem
