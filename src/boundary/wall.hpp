// Infinite plane walls, fixed or moving at a prescribed velocity (a boundary of
// boundary/boundary.hpp). A wall pushes on the side its normal points to. It touches every
// sub-element of a grain; against a plane the closest skeleton points are always vertices (a
// linear function on a segment or a convex polygon is smallest at a corner), so an edge or a
// face lying on the wall yields one vertex-wall contact per corner, the same combination as a
// face lying on a face.
// Signs: normal points from the wall to the grain; overlap < 0 means interpenetration.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

struct BoundaryLoad;

struct Wall {
  static constexpr const char* name = "wall";
  static constexpr bool takesLoad = false;  ///< its motion is prescribed: the load does not drive it
  Vec3 point = Vec3::Zero();                ///< a point of the plane (it moves with the wall)
  Vec3 normal = Vec3::UnitZ();              ///< unit, towards the grains
  Vec3 velocity = Vec3::Zero();             ///< prescribed translation velocity

  /// Append the vertex-wall contacts of a posed grain with overlap below `range`.
  int findContacts(const PosedShape& grain, double range, std::vector<ContactGeometry>& out) const;
  Vec3 velocityAt(const Vec3&) const { return velocity; }
  void halfKick(double) {}
  void drift(double dt) { point += velocity * dt; }
  void takeLoad(const BoundaryLoad&) {}
  std::optional<std::string> failure() const;
  std::string deepOverlapHint() const { return ""; }
  std::string label(int id) const { return "wall " + std::to_string(id); }
  /// A moving oblique wall, for the contract tests over every boundary.
  static Wall example();
  template <class Archive>
  void archive(Archive& a) {
    a(point);
    a(normal);
    a(velocity);
  }
};

}  // namespace rdem
