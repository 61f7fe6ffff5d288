#include "contact/posed_shape.hpp"

#include <algorithm>

namespace rdem {

void PosedShapeCache::reserve(const std::vector<const Shape*>& grainShapes) {
  shapes_ = grainShapes;
  vertexOffset_.resize(shapes_.size());
  faceOffset_.resize(shapes_.size());
  int nv = 0, nf = 0;
  for (size_t g = 0; g < shapes_.size(); ++g) {
    vertexOffset_[g] = nv;
    faceOffset_[g] = nf;
    nv += shapes_[g]->vertexCount();
    nf += shapes_[g]->faceCount();
  }
  vertices_.assign(nv, Vec3::Zero());
  normals_.assign(nf, Vec3::Zero());
  centers_.assign(shapes_.size(), Vec3::Zero());
}

double PosedShapeCache::update(int g, const Vec3& position, const Quat& orientation) {
  const Shape& s = *shapes_[g];
  Vec3* v = vertices_.data() + vertexOffset_[g];
  if (s.vertexCount() == 1 && s.faceCount() == 0 && s.vertices[0].isZero()) {  // a sphere: its centre
    const double moved2 = std::max(0.0, (position - v[0]).squaredNorm());      // 0 for a NaN, as below
    v[0] = position;
    centers_[g] = position;
    return moved2;
  }
  const Mat3 rotation = orientation.toRotationMatrix();
  double moved2 = 0.0;
  for (int k = 0; k < s.vertexCount(); ++k) {
    const Vec3 x = position + rotation * s.vertices[k];
    moved2 = std::max(moved2, (x - v[k]).squaredNorm());
    v[k] = x;
  }
  Vec3* n = normals_.data() + faceOffset_[g];
  for (int k = 0; k < s.faceCount(); ++k) n[k] = rotation * s.faces[k].normal;
  centers_[g] = position;
  return moved2;
}

}  // namespace rdem
