#include "geometry/rshape_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rdem {
namespace {

int pointCount(const TriangleMesh& mesh) { return static_cast<int>(mesh.points.size()); }
int triangleCount(const TriangleMesh& mesh) { return static_cast<int>(mesh.triangles.size()); }

/// Two unit vectors u, w with u x w = axis (axis unit): a right-handed frame around it.
void perpendicularFrame(const Vec3& axis, Vec3& u, Vec3& w) {
  // Start from the coordinate axis least aligned with `axis` for a well-conditioned cross product.
  Eigen::Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  u = axis.cross(Vec3::Unit(least)).normalized();
  w = axis.cross(u);
}

/// Cylinder of `radius` around the segment a -> b: a ring of `segments` points at each end,
/// counter-clockwise around the axis; side quads split in two, end caps as fans.
void appendCappedCylinder(const Vec3& a, const Vec3& b, double radius, int segments, TriangleMesh& mesh) {
  const Vec3 axis = (b - a).normalized();
  Vec3 u, w;
  perpendicularFrame(axis, u, w);
  const int first = pointCount(mesh);
  for (const Vec3& end : {a, b})
    for (int k = 0; k < segments; ++k) {
      const double phi = 2.0 * kPi * k / segments;
      mesh.points.push_back(end + radius * (std::cos(phi) * u + std::sin(phi) * w));
    }
  const auto ringA = [&](int k) { return first + k % segments; };
  const auto ringB = [&](int k) { return first + segments + k % segments; };
  for (int k = 0; k < segments; ++k) {
    mesh.triangles.push_back({ringA(k), ringA(k + 1), ringB(k + 1)});
    mesh.triangles.push_back({ringA(k), ringB(k + 1), ringB(k)});
  }
  for (int k = 1; k + 1 < segments; ++k) {
    mesh.triangles.push_back({ringA(0), ringA(k + 1), ringA(k)});  // faces -axis
    mesh.triangles.push_back({ringB(0), ringB(k), ringB(k + 1)});  // faces +axis
  }
}

/// The face offset by +radius and -radius along its normal, and the walls joining the two
/// along its boundary (the loop is counter-clockwise around the normal).
void appendSlab(const Shape& shape, const Face& face, double radius, TriangleMesh& mesh) {
  const int corners = static_cast<int>(face.loop.size());
  const int first = pointCount(mesh);
  for (int id : face.loop) mesh.points.push_back(shape.vertices[id] + radius * face.normal);
  for (int id : face.loop) mesh.points.push_back(shape.vertices[id] - radius * face.normal);
  const auto top = [&](int k) { return first + k % corners; };
  const auto bottom = [&](int k) { return first + corners + k % corners; };
  for (int k = 1; k + 1 < corners; ++k) {
    mesh.triangles.push_back({top(0), top(k), top(k + 1)});
    mesh.triangles.push_back({bottom(0), bottom(k + 1), bottom(k)});
  }
  for (int k = 0; k < corners; ++k) {
    mesh.triangles.push_back({bottom(k), bottom(k + 1), top(k + 1)});
    mesh.triangles.push_back({bottom(k), top(k + 1), top(k)});
  }
}

}  // namespace

void appendUvSphere(const Vec3& center, double radius, int resolution, TriangleMesh& mesh) {
  const int segments = resolution, bands = std::max(2, resolution / 2);
  const int north = pointCount(mesh);
  mesh.points.push_back(center + radius * Vec3::UnitZ());
  for (int ring = 1; ring < bands; ++ring) {
    const double theta = kPi * ring / bands;
    for (int k = 0; k < segments; ++k) {
      const double phi = 2.0 * kPi * k / segments;
      mesh.points.push_back(
          center + radius * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  const int south = pointCount(mesh);
  mesh.points.push_back(center - radius * Vec3::UnitZ());
  const auto at = [&](int ring, int k) { return north + 1 + (ring - 1) * segments + k % segments; };
  for (int k = 0; k < segments; ++k) {
    mesh.triangles.push_back({north, at(1, k), at(1, k + 1)});
    for (int ring = 1; ring + 1 < bands; ++ring) {
      mesh.triangles.push_back({at(ring, k), at(ring + 1, k), at(ring + 1, k + 1)});
      mesh.triangles.push_back({at(ring, k), at(ring + 1, k + 1), at(ring, k + 1)});
    }
    mesh.triangles.push_back({south, at(bands - 1, k + 1), at(bands - 1, k)});
  }
}

RShapeMesh meshRShape(const Shape& shape, int resolution) {
  if (resolution < kMinimumMeshResolution)
    throw std::invalid_argument("mesh resolution " + std::to_string(resolution) + " is below the minimum " +
                                std::to_string(kMinimumMeshResolution));
  RShapeMesh out;
  TriangleMesh& mesh = out.surface;
  const auto piece = [&](MeshPieceKind kind, int feature, auto append) {
    const int points = pointCount(mesh), triangles = triangleCount(mesh);
    append();
    out.pieces.push_back(
        {kind, feature, points, pointCount(mesh) - points, triangles, triangleCount(mesh) - triangles});
  };
  for (int v = 0; v < shape.vertexCount(); ++v)
    piece(MeshPieceKind::VertexSphere, v, [&] { appendUvSphere(shape.vertices[v], shape.radius, resolution, mesh); });
  for (int e = 0; e < shape.edgeCount(); ++e)
    piece(MeshPieceKind::EdgeCylinder, e, [&] {
      appendCappedCylinder(shape.vertices[shape.edges[e][0]], shape.vertices[shape.edges[e][1]], shape.radius,
                           resolution, mesh);
    });
  for (int f = 0; f < shape.faceCount(); ++f)
    piece(MeshPieceKind::FaceSlab, f, [&] { appendSlab(shape, shape.faces[f], shape.radius, mesh); });
  return out;
}

}  // namespace rdem
