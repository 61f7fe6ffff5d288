// A grain's skeleton placed in the world: the shape's topology plus the world positions of
// its vertices and world face normals, refreshed once per step so that every pair
// involving the grain reuses them (no per-pair rotation).
#pragma once

#include <vector>

#include "geometry/math.hpp"
#include "geometry/shape.hpp"

namespace rdem {

struct PosedShape {
  const Shape* shape = nullptr;
  const Vec3* vertices = nullptr;     ///< world positions, shape->vertexCount() of them
  const Vec3* faceNormals = nullptr;  ///< world unit normals, shape->faceCount() of them
  Vec3 center = Vec3::Zero();         ///< world position of the shape-frame origin (centre of mass)
};

/// The world position of the end of edge `edge` that is not vertex `vertex` (one of its ends).
inline const Vec3& otherEnd(const PosedShape& s, int edge, int vertex) {
  const auto& e = s.shape->edges[edge];
  return s.vertices[e[0] == vertex ? e[1] : e[0]];
}

/// `s` translated by `shift` (a periodic image): its vertices copied, shifted, into `buffer`,
/// which the view points into (valid until the buffer changes); normals are shared.
inline PosedShape translated(const PosedShape& s, const Vec3& shift, std::vector<Vec3>& buffer) {
  buffer.resize(s.shape->vertexCount());
  for (int k = 0; k < s.shape->vertexCount(); ++k) buffer[k] = s.vertices[k] + shift;
  return {s.shape, buffer.data(), s.faceNormals, s.center + shift};
}

/// World vertices and normals of all grains in two contiguous arrays, indexed by per-grain
/// offsets that depend only on the grains' shapes (set once by reserve()).
class PosedShapeCache {
 public:
  void reserve(const std::vector<const Shape*>& grainShapes);
  /// Recompute grain g's world data from its centre of mass and orientation. Returns the
  /// largest squared displacement of its vertices since the previous update (which bounds
  /// every skeleton point's: they are convex combinations of the vertices).
  double update(int g, const Vec3& position, const Quat& orientation);
  PosedShape view(int g) const {
    return {shapes_[g], vertices_.data() + vertexOffset_[g], normals_.data() + faceOffset_[g], centers_[g]};
  }
  int size() const { return static_cast<int>(shapes_.size()); }
  /// Hint the cache to load grain g's world vertices (for loops that visit grains out of
  /// memory order).
  void prefetch(int g) const {
    const char* first = reinterpret_cast<const char*>(vertices_.data() + vertexOffset_[g]);
    const char* last = reinterpret_cast<const char*>(vertices_.data() + vertexOffset_[g] + shapes_[g]->vertexCount());
    for (const char* p = first; p < last; p += 64) __builtin_prefetch(p);
  }
  /// Every grain's world vertices end to end; grain g's start at vertexOffset(g).
  const std::vector<Vec3>& allVertices() const { return vertices_; }
  const std::vector<Vec3>& centers() const { return centers_; }
  int vertexOffset(int g) const { return vertexOffset_[g]; }

 private:
  std::vector<const Shape*> shapes_;
  std::vector<int> vertexOffset_, faceOffset_;
  std::vector<Vec3> vertices_, normals_, centers_;
};

}  // namespace rdem
