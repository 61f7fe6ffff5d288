// An R-shape: a skeleton of vertices, edges (vertex pairs) and planar convex faces
// (vertex loops), given in the shape's own frame, swept by a sphere of radius `radius`
// (the Minkowski sum of the skeleton and that sphere). Convex or not; edges alone are fine.
// Invariants once built by Shape::build(): radius > 0; every edge has two distinct vertices
// and non-zero length, listed once; every face is planar, convex, at least 3 vertices,
// its loop counter-clockwise around `normal`, and its boundary edges are in `edges`.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/math.hpp"

namespace rdem {

/// The range of lengths a shape may have (vertex coordinates, radius), in its own units: far
/// beyond any use, so that volumes and moments (length^5) stay within doubles.
inline constexpr double kSmallestLength = 1e-100, kLargestLength = 1e100;

/// Thrown for a shape that cannot be an R-shape (bad radius, zero-length edge,
/// non-planar or non-convex face...). The message says what and where.
struct ShapeError : std::runtime_error {
  explicit ShapeError(const std::string& message, std::string parameter = "", int index = -1)
      : std::runtime_error(message), parameter(std::move(parameter)), index(index) {}
  /// The offending input parameter when known ("d", "alpha", "vertices", "edges",
  /// "faces", ...) and, for a list, the offending entry: readers point at its line.
  std::string parameter;
  int index;
};

/// A face adjacent to an edge. inwardSign * normal x (v1 - v0) (v0, v1 the edge's vertices
/// in `edges` order) is the in-plane direction from the edge into the face.
struct EdgeFace {
  int face;
  double inwardSign;
};

struct Face {
  std::vector<int> loop;  ///< vertex ids, counter-clockwise seen from +normal
  Vec3 normal;            ///< unit normal (Newell's method)
  double offset = 0.0;    ///< the plane is normal·x = offset
};

/// Topology and mass data of an R-shape. Contact code reads it in the shape frame.
class Shape {
 public:
  std::string name;
  double radius = 0.0;         ///< sweeping radius R (> 0)
  std::vector<Vec3> vertices;  ///< skeleton vertices, shape frame
  std::vector<std::array<int, 2>> edges;
  std::vector<Face> faces;

  /// True when the faces bound a closed volume: its interior then belongs to the grain
  /// (a rounded box is solid, a pentagonal plate is not).
  bool solid = false;

  // Adjacency, built by build(): the edges at each vertex, the faces at each edge.
  std::vector<std::vector<int>> vertexEdges;
  std::vector<std::vector<EdgeFace>> edgeFaces;

  /// True when the skeleton is made of sticks: no face, and every vertex ends exactly one
  /// edge (hexapods, spherocylinders). Two such grains touch at most once per pair of
  /// non-parallel edges (the distance of two segments is convex), which the narrow phase
  /// uses. Set by build().
  bool sticksOnly = false;

  /// Distance from the shape-frame origin to the farthest surface point (max|v| + R).
  double boundingRadius = 0.0;

  // Mass data per unit density, set by moveToPrincipalFrame() (geometry/mass_properties.hpp)
  // or read from a Rockable file; 0 until then.
  double volume = 0.0;
  /// Principal moments / mass about the shape frame's axes (the principal frame; ascending
  /// when rdem computed them, as given when read from a Rockable file).
  Vec3 inertiaPerMass = Vec3::Zero();

  /// Validate and complete a skeleton: adds the faces' boundary edges that are missing,
  /// merges duplicate edges, orients face loops, computes normals and adjacency, and
  /// decides `solid` (every face edge shared by exactly two faces) unless `surfaceOnly`.
  static Shape build(std::string name, double radius, std::vector<Vec3> vertices, std::vector<std::array<int, 2>> edges,
                     std::vector<std::vector<int>> faceLoops, bool surfaceOnly = false);

  /// Rigidly move the skeleton: x -> rotation * (x - origin). Keeps radius and topology.
  void transform(const Vec3& origin, const Mat3& rotation);

  /// Largest extent of the skeleton (max distance between two vertices), for tolerances.
  double skeletonSize() const;

  int vertexCount() const { return static_cast<int>(vertices.size()); }
  int edgeCount() const { return static_cast<int>(edges.size()); }
  int faceCount() const { return static_cast<int>(faces.size()); }

 private:
  void buildAdjacency();
  void updateBounds();
};

}  // namespace rdem
