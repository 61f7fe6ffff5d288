#include "boundary/wall.hpp"

namespace rdem {

int findWallContacts(const Wall& wall, int wallId, const PosedShape& grain, double range,
                     std::vector<ContactGeometry>& out) {
  const Shape& s = *grain.shape;
  // The whole grain is farther than its bounding radius from the plane: nothing to do.
  if ((grain.center - wall.point).dot(wall.normal) >= s.boundingRadius + range) return 0;
  int found = 0;
  for (int v = 0; v < s.vertexCount(); ++v) {
    const double height = (grain.vertices[v] - wall.point).dot(wall.normal);
    const double overlap = height - s.radius;
    if (overlap >= range) continue;
    ContactGeometry c;
    c.type = ContactType::VertexWall;
    c.featureI = v;
    c.featureJ = wallId;
    c.normal = wall.normal;
    c.overlap = overlap;
    c.point = grain.vertices[v] - wall.normal * (s.radius + 0.5 * overlap);
    out.push_back(c);
    ++found;
  }
  return found;
}

void moveWalls(std::vector<Wall>& walls, double dt) {
  for (Wall& w : walls) w.point += w.velocity * dt;
}

}  // namespace rdem
