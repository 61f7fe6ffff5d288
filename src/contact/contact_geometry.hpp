// What the narrow phase finds between two grains i and j: one elementary contact between
// a sub-element of i and a sub-element of j (paper, section 2.2 and Figure 1b).
// Signs: `normal` is a unit vector pointing from j to i; overlap (delta_n) = distance
// between the two skeleton features minus (R_i + R_j), so overlap < 0 means the grains
// interpenetrate. `point` lies midway between the two surfaces along the normal.
// In a periodic cell, j is the image of grain j named by `image` (geometry/periodic_lattice).
// `weight` (in [0, 1]) scales the contact's force and energy where the narrow phase blends
// one contact into the next (contact/handover_blend.hpp); 1 everywhere else.
#pragma once

#include <cstdint>
#include <string_view>

#include "geometry/math.hpp"
#include "geometry/periodic_lattice.hpp"

namespace rdem {

/// The ordered feature pair. VertexEdge = vertex of i on edge of j; EdgeVertex = edge of i
/// on vertex of j; likewise for faces. VertexBoundary: a vertex of grain i on a boundary
/// (boundary/boundary.hpp); j is then the boundary's id and featureJ its own feature (0 for
/// a plane or a sphere).
enum class ContactType : std::uint8_t {
  VertexVertex,
  VertexEdge,
  EdgeVertex,
  VertexFace,
  FaceVertex,
  EdgeEdge,
  VertexBoundary
};

/// The paper's four elementary kinds, merging the two orders of a mixed pair; Wall stands
/// for any grain-boundary contact.
enum class ContactKind : std::uint8_t { VertexVertex, VertexEdge, VertexFace, EdgeEdge, Wall };
inline constexpr int kContactKindCount = 5;

inline ContactKind kindOf(ContactType t) {
  switch (t) {
    case ContactType::VertexVertex:
      return ContactKind::VertexVertex;
    case ContactType::VertexEdge:
    case ContactType::EdgeVertex:
      return ContactKind::VertexEdge;
    case ContactType::VertexFace:
    case ContactType::FaceVertex:
      return ContactKind::VertexFace;
    case ContactType::EdgeEdge:
      return ContactKind::EdgeEdge;
    case ContactType::VertexBoundary:
      break;
  }
  return ContactKind::Wall;
}

inline std::string_view kindName(ContactKind k) {
  switch (k) {
    case ContactKind::VertexVertex:
      return "vertex_vertex";
    case ContactKind::VertexEdge:
      return "vertex_edge";
    case ContactKind::VertexFace:
      return "vertex_face";
    case ContactKind::EdgeEdge:
      return "edge_edge";
    case ContactKind::Wall:
      return "wall";
  }
  return "?";
}

struct ContactGeometry {
  ContactType type = ContactType::VertexVertex;
  /// In a periodic cell, the image of j touched: j's skeleton shifted by the lattice's
  /// shift(image) (fills the padding after `type`; all 0 without periodic axes and for
  /// boundary contacts). `point` and `normal` are in i's frame.
  LatticeImage image{0, 0, 0};
  int featureI = -1;    ///< vertex, edge or face id in grain i's shape (per `type`)
  int featureJ = -1;    ///< vertex, edge or face id in grain j's shape (or the boundary's own feature)
  float weight = 1.0f;  ///< handover blend weight (fills the padding before `normal`)
  Vec3 normal = Vec3::UnitZ();
  Vec3 point = Vec3::Zero();
  double overlap = 0.0;
};

/// The contact of skeleton points at `distance` apart, the one on j at `onJ`, `normal`
/// from j to i: the overlap is distance - R_i - R_j, the point midway between the surfaces.
inline ContactGeometry contactFrom(ContactType type, int featureI, int featureJ, const Vec3& onJ, const Vec3& normal,
                                   double distance, double radiusA, double radiusB, double weight = 1.0) {
  ContactGeometry c;
  c.type = type;
  c.weight = static_cast<float>(weight);
  c.featureI = featureI;
  c.featureJ = featureJ;
  c.overlap = distance - radiusA - radiusB;
  c.normal = normal;
  c.point = onJ + normal * (radiusB + 0.5 * c.overlap);
  return c;
}

/// Unit vector from j to i for skeleton points that (almost) coincide: deep
/// interpenetration, where only the centres still tell which way to push.
inline Vec3 centreNormal(const Vec3& centreI, const Vec3& centreJ) {
  const Vec3 d = centreI - centreJ;
  const double n = d.norm();
  return n > 0.0 ? Vec3(d / n) : Vec3(Vec3::UnitZ());
}

}  // namespace rdem
