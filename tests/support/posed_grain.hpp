// A shape placed in the world for tests that call contact/ directly: its world vertices and
// face normals, as PosedShapeCache would hold them, and the PosedShape view of them.
#pragma once

#include <vector>

#include "contact/posed_shape.hpp"

namespace rdem::support {

struct PosedGrain {
  const Shape* shape = nullptr;
  std::vector<Vec3> vertices, normals;
  Vec3 center = Vec3::Zero();
  PosedShape view() const { return {shape, vertices.data(), normals.data(), center}; }
};

/// Shape s rotated by q about its frame's origin, which is then put at x.
inline PosedGrain poseGrain(const Shape& s, const Quat& q, const Vec3& x) {
  PosedGrain p{&s, {}, {}, x};
  for (const Vec3& v : s.vertices) p.vertices.push_back(x + q * v);
  for (const Face& f : s.faces) p.normals.push_back(q * f.normal);
  return p;
}

}  // namespace rdem::support
