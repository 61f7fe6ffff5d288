// A triangulated picture of an R-shape's surface, for visualisation (io/vtk/): the union of
// one closed piece per skeleton feature, whose union is the Minkowski sum of the skeleton and
// the ball of radius R as drawn by a renderer (hidden parts of a piece lie inside another):
//   vertex -> UV sphere of radius R centred on it (`resolution` segments around its z axis,
//             resolution/2 bands in polar angle), inscribed: its points are on the sphere;
//   edge   -> cylinder of radius R around it, `resolution` segments, capped at both ends;
//   face   -> slab: the face offset by +R and -R along its normal, with side walls.
// Every point of a piece is at distance exactly R from its own feature (to rounding), so the
// mesh lies inside the R-shape. Each piece is closed, its triangles counter-clockwise seen
// from outside (outward normals). Frame: the shape's own (body) frame, same unit as the shape.
#pragma once

#include <array>
#include <vector>

#include "geometry/math.hpp"
#include "geometry/shape.hpp"

namespace rdem {

struct TriangleMesh {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;  ///< indices into points, counter-clockwise from outside
};

enum class MeshPieceKind { VertexSphere, EdgeCylinder, FaceSlab };

/// One closed piece: points [firstPoint, firstPoint + pointCount) and triangles
/// [firstTriangle, firstTriangle + triangleCount) of the mesh; its triangles use only its points.
struct MeshPiece {
  MeshPieceKind kind;
  int feature;  ///< vertex, edge or face id in the shape
  int firstPoint, pointCount, firstTriangle, triangleCount;
};

struct RShapeMesh {
  TriangleMesh surface;
  std::vector<MeshPiece> pieces;  ///< vertices first, then edges, then faces, in shape order
};

/// Smallest `resolution` accepted: 4 segments around (two bands for a sphere).
inline constexpr int kMinimumMeshResolution = 4;
/// The default for output: 12 segments (30 degrees) around a sphere or a cylinder.
inline constexpr int kDefaultMeshResolution = 12;
/// Largest accepted by the readers: a sphere of 256 segments already has 65 000 triangles.
inline constexpr int kMaximumMeshResolution = 256;

/// The mesh of `shape` in its frame. Throws std::invalid_argument for a resolution below
/// kMinimumMeshResolution.
RShapeMesh meshRShape(const Shape& shape, int resolution);

/// Appends to `mesh` a UV sphere of `radius` around `center` (the same construction as a
/// vertex piece): resolution segments around z, max(2, resolution / 2) bands in polar angle;
/// resolution * (bands - 1) + 2 points and 2 * resolution * (bands - 1) triangles.
void appendUvSphere(const Vec3& center, double radius, int resolution, TriangleMesh& mesh);

}  // namespace rdem
