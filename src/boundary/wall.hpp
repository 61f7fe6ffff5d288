// Infinite plane walls, fixed or moving at a prescribed velocity. A wall pushes on the
// side its normal points to. It touches every sub-element of a grain; against a plane the
// closest skeleton points are always vertices (a linear function on a segment or a convex
// polygon is smallest at a corner), so an edge or a face lying on the wall yields one
// vertex-wall contact per corner — the same combination as a face lying on a face.
// Signs: normal points from the wall to the grain; overlap < 0 means interpenetration.
#pragma once

#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

struct Wall {
  Vec3 point = Vec3::Zero();     ///< a point of the plane at time 0
  Vec3 normal = Vec3::UnitZ();   ///< unit, towards the grains
  Vec3 velocity = Vec3::Zero();  ///< prescribed translation velocity
};

/// Append the vertex-wall contacts of a posed grain with overlap below `range`.
int findWallContacts(const Wall& wall, int wallId, const PosedShape& grain, double range,
                     std::vector<ContactGeometry>& out);

/// Translate every wall by its velocity for dt.
void moveWalls(std::vector<Wall>& walls, double dt);

}  // namespace rdem
