#include "contact/contact_curvature.hpp"

#include <algorithm>
#include <cmath>

namespace rdem {

double crossedCylindersRadius(double ri, double rj, double sine) {
  const double s = std::max(std::min(std::abs(sine), 1.0), kLineContactSine);
  const double cos2phi = 1.0 - 2.0 * s * s;
  const double sum = 0.5 * (1.0 / ri + 1.0 / rj);
  const double difference =
      0.5 * std::sqrt(std::max(0.0, 1.0 / (ri * ri) + 1.0 / (rj * rj) + 2.0 * cos2phi / (ri * rj)));
  const double a = 0.5 * (sum - difference), b = 0.5 * (sum + difference);
  return 0.5 / std::sqrt(a * b);
}

namespace {

double sphereOnCylinder(double sphere, double cylinder) {
  const double across = sphere * cylinder / (sphere + cylinder);
  return std::sqrt(across * sphere);
}

}  // namespace

double contactCurvatureRadius(const PosedShape& a, const PosedShape& b, const ContactGeometry& c) {
  const double ri = a.shape->radius, rj = b.shape->radius;
  switch (c.type) {
    case ContactType::VertexVertex:
      return ri * rj / (ri + rj);
    case ContactType::VertexEdge:
      return sphereOnCylinder(ri, rj);
    case ContactType::EdgeVertex:
      return sphereOnCylinder(rj, ri);
    case ContactType::VertexFace:
      return ri;
    case ContactType::FaceVertex:
      return rj;
    case ContactType::EdgeEdge: {
      const auto& ea = a.shape->edges[c.featureI];
      const auto& eb = b.shape->edges[c.featureJ];
      const Vec3 u = (a.vertices[ea[1]] - a.vertices[ea[0]]).normalized();
      const Vec3 v = (b.vertices[eb[1]] - b.vertices[eb[0]]).normalized();
      return crossedCylindersRadius(ri, rj, u.cross(v).norm());
    }
    case ContactType::VertexBoundary:
      break;
  }
  return ri;
}

}  // namespace rdem
