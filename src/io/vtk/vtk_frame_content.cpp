#include "io/vtk/vtk_frame_content.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>

namespace rdem {
namespace {

/// Per-point fields of the grain surfaces, filled grain by grain.
struct GrainFields {
  std::vector<std::int32_t> grainId, shapeId, contacts;
  std::vector<float> velocity, speed, angularVelocity;

  void repeat(int count, int grain, int shape, int contactCount, const Vec3& v, const Vec3& w) {
    grainId.insert(grainId.end(), count, grain);
    shapeId.insert(shapeId.end(), count, shape);
    contacts.insert(contacts.end(), count, contactCount);
    speed.insert(speed.end(), count, static_cast<float>(v.norm()));
    for (int k = 0; k < count; ++k) {
      velocity.insert(velocity.end(),
                      {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
      angularVelocity.insert(angularVelocity.end(),
                             {static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())});
    }
  }
};

/// Appends the mesh's triangles, its points moved to rotation * p + translation.
void addTriangles(const TriangleMesh& mesh, VtkPolyData& out, const Mat3& rotation = Mat3::Identity(),
                  const Vec3& translation = Vec3::Zero()) {
  const std::int32_t first = static_cast<std::int32_t>(out.pointCount());
  for (const Vec3& p : mesh.points) out.addPoint(translation + rotation * p);
  for (const auto& t : mesh.triangles) {
    out.connectivity.insert(out.connectivity.end(), {first + t[0], first + t[1], first + t[2]});
    out.endCell();
  }
}

}  // namespace

std::vector<int> allGrains(const Simulation& sim) {
  std::vector<int> all(sim.grains().size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

std::vector<int> contactsPerGrain(const Simulation& sim) {
  std::vector<int> count(sim.grains().size(), 0);
  for (const Contact& c : sim.grainContacts().contacts()) {
    ++count[c.i];
    ++count[c.j];
  }
  return count;
}

VtkPolyData grainSurfaces(const Simulation& sim, const std::vector<RShapeMesh>& meshes,
                          const std::vector<int>& grains) {
  const GrainSet& g = sim.grains();
  const std::vector<int> contacts = contactsPerGrain(sim);
  VtkPolyData out;
  GrainFields fields;
  size_t points = 0, triangles = 0;
  for (int id : grains) {
    points += meshes[g.shape[id]].surface.points.size();
    triangles += meshes[g.shape[id]].surface.triangles.size();
  }
  out.points.reserve(3 * points);
  out.connectivity.reserve(3 * triangles);
  out.offsets.reserve(triangles);
  for (int id : grains) {
    const TriangleMesh& body = meshes[g.shape[id]].surface;
    addTriangles(body, out, g.orientation[id].toRotationMatrix(), g.position[id]);
    fields.repeat(static_cast<int>(body.points.size()), id, g.shape[id], contacts[id], g.velocity[id],
                  g.angularVelocity[id]);
  }
  out.pointData.push_back({"grain_id", 1, std::move(fields.grainId)});
  out.pointData.push_back({"shape_id", 1, std::move(fields.shapeId)});
  out.pointData.push_back({"velocity", 3, std::move(fields.velocity)});
  out.pointData.push_back({"speed", 1, std::move(fields.speed)});
  out.pointData.push_back({"angular_velocity", 3, std::move(fields.angularVelocity)});
  out.pointData.push_back({"contacts", 1, std::move(fields.contacts)});
  return out;
}

VtkPolyData contactNetwork(const Simulation& sim) {
  VtkPolyData out;
  out.cellKind = VtkPolyData::CellKind::Lines;
  std::vector<float> normalForce, tangentialForce, overlap;
  std::vector<std::int32_t> type, grainI, grainJ, boundary;
  const auto add = [&](const Contact& c, bool betweenGrains) {
    out.connectivity.push_back(out.addPoint(sim.posedGrain(c.i).center));
    out.connectivity.push_back(out.addPoint(c.geometry.point));
    if (betweenGrains) out.connectivity.push_back(out.addPoint(sim.partnerCentre(c)));
    out.endCell();
    normalForce.push_back(static_cast<float>(c.normalForce));
    tangentialForce.push_back(static_cast<float>(c.tangentialForce.norm()));
    overlap.push_back(static_cast<float>(c.geometry.overlap));
    type.push_back(static_cast<std::int32_t>(c.geometry.type));
    grainI.push_back(c.i);
    grainJ.push_back(betweenGrains ? c.j : -1);
    boundary.push_back(betweenGrains ? -1 : c.j);
  };
  for (const Contact& c : sim.grainContacts().contacts()) add(c, true);
  for (const Contact& c : sim.boundaryContacts().contacts()) add(c, false);
  out.cellData.push_back({"normal_force", 1, std::move(normalForce)});
  out.cellData.push_back({"tangential_force", 1, std::move(tangentialForce)});
  out.cellData.push_back({"overlap", 1, std::move(overlap)});
  out.cellData.push_back({"type", 1, std::move(type)});
  out.cellData.push_back({"grain_i", 1, std::move(grainI)});
  out.cellData.push_back({"grain_j", 1, std::move(grainJ)});
  out.cellData.push_back({"boundary", 1, std::move(boundary)});
  return out;
}

namespace {

/// What a boundary's picture is fitted to: the grains' centroid and a half-size that covers
/// every grain (the largest distance of a grain's farthest surface point from it).
struct GrainExtent {
  Vec3 centroid = Vec3::Zero();
  double halfSide = 1.0;
};

GrainExtent grainExtent(const Simulation& sim) {
  const GrainSet& g = sim.grains();
  GrainExtent e;
  for (int k = 0; k < g.size(); ++k) e.centroid += g.position[k];
  if (g.size() > 0) e.centroid /= g.size();
  double halfSide = 0.0;
  for (int k = 0; k < g.size(); ++k)
    halfSide = std::max(halfSide, (g.position[k] - e.centroid).norm() + sim.shapes()[g.shape[k]].boundingRadius);
  if (halfSide > 0.0) e.halfSide = halfSide;
  return e;
}

/// A wall: a square patch of its plane as wide as the grains, centred below their centroid.
void appendBoundarySurface(const Wall& wall, const GrainExtent& extent, int, TriangleMesh& out) {
  const Vec3 center = extent.centroid - (extent.centroid - wall.point).dot(wall.normal) * wall.normal;
  Vec3 u = wall.normal.unitOrthogonal(), v = wall.normal.cross(u);  // u x v = normal
  for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    out.points.push_back(center + extent.halfSide * (a * u + b * v));
  out.triangles = {{0, 1, 2}, {0, 2, 3}};  // counter-clockwise seen from the grains' side
}

/// A servo wall: its plane, as a wall's.
void appendBoundarySurface(const ServoWall& wall, const GrainExtent& extent, int resolution, TriangleMesh& out) {
  appendBoundarySurface(wall.plane(), extent, resolution, out);
}

/// A mesh wall: its posed skeleton faces, fan-triangulated (the skeleton surface, not the
/// rounded one; a mesh of edges alone draws nothing).
void appendBoundarySurface(const MeshWall& wall, const GrainExtent&, int, TriangleMesh& out) {
  if (!wall.mesh) return;
  const Shape& s = wall.mesh->shape;
  const Mat3 rotation = wall.orientation.toRotationMatrix();
  for (const Vec3& v : s.vertices) out.points.push_back(rotation * v + wall.origin);
  for (const Face& f : s.faces)
    for (size_t k = 1; k + 1 < f.loop.size(); ++k) out.triangles.push_back({f.loop[0], f.loop[k], f.loop[k + 1]});
}

/// The six faces of the box [low, high], two triangles each, counter-clockwise seen from inside.
void appendBoxFaces(const Vec3& low, const Vec3& high, TriangleMesh& out) {
  for (int k = 0; k < 8; ++k)  // corner k: bit a set = high along a
    out.points.emplace_back(k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(), k & 4 ? high.z() : low.z());
  out.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                   {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
}

/// A periodic cell: the faces of its box (along an open axis, the box spans the grains), each
/// seen from inside; ParaView shows it best as a wireframe or with some opacity.
void appendBoundarySurface(const PeriodicCell& cell, const GrainExtent& extent, int, TriangleMesh& out) {
  Vec3 low, high;
  for (int a = 0; a < 3; ++a) {
    low[a] = cell.lattice.periodic[a] ? cell.lattice.origin[a] : extent.centroid[a] - extent.halfSide;
    high[a] =
        cell.lattice.periodic[a] ? cell.lattice.origin[a] + cell.lattice.size[a] : extent.centroid[a] + extent.halfSide;
  }
  appendBoxFaces(low, high, out);
}

/// A region (of an inlet or an outlet): its box or its ball.
void appendRegion(const Region& region, int resolution, TriangleMesh& out) {
  if (region.isBall())
    appendUvSphere(region.center, region.radius, resolution, out);
  else
    appendBoxFaces(region.boxMin, region.boxMax, out);
}

/// An inlet and an outlet: their regions.
void appendBoundarySurface(const Inlet& inlet, const GrainExtent&, int resolution, TriangleMesh& out) {
  appendRegion(inlet.region, resolution, out);
}
void appendBoundarySurface(const Outlet& outlet, const GrainExtent&, int resolution, TriangleMesh& out) {
  appendRegion(outlet.region, resolution, out);
}

/// The membrane: a UV sphere at its current radius.
void appendBoundarySurface(const PressureSphere& s, const GrainExtent&, int resolution, TriangleMesh& out) {
  appendUvSphere(s.center, s.radius, resolution, out);
}

}  // namespace

VtkPolyData boundarySurfaces(const Simulation& sim, int resolution) {
  VtkPolyData out;
  std::vector<std::int32_t> boundary;
  const GrainExtent extent = grainExtent(sim);
  for (int b = 0; b < static_cast<int>(sim.boundaries().size()); ++b) {
    TriangleMesh surface;
    std::visit([&](const auto& bound) { appendBoundarySurface(bound, extent, resolution, surface); },
               sim.boundaries()[b]);
    addTriangles(surface, out);
    boundary.resize(out.cellCount(), b);
  }
  out.cellData.push_back({"boundary", 1, std::move(boundary)});
  return out;
}

}  // namespace rdem
