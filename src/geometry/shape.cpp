#include "geometry/shape.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace rdem {
namespace {

std::string where(const std::string& name) { return "shape '" + name + "': "; }

std::array<int, 2> sortedEdge(int a, int b) { return a < b ? std::array{a, b} : std::array{b, a}; }

}  // namespace

Shape Shape::build(std::string name, double radius, std::vector<Vec3> vertices, std::vector<std::array<int, 2>> edges,
                   std::vector<std::vector<int>> faceLoops, bool surfaceOnly) {
  Shape s;
  s.name = std::move(name);
  if (!(radius >= kSmallestLength && radius <= kLargestLength)) {
    std::ostringstream msg;
    msg << where(s.name) << "radius must be in [" << kSmallestLength << ", " << kLargestLength << "] (got " << radius
        << ")";
    throw ShapeError(msg.str(), "radius");
  }
  if (vertices.empty()) throw ShapeError(where(s.name) + "needs at least one vertex", "vertices");
  for (size_t v = 0; v < vertices.size(); ++v)
    if (!(vertices[v].allFinite() && vertices[v].cwiseAbs().maxCoeff() <= kLargestLength))
      throw ShapeError(where(s.name) + "vertex " + std::to_string(v) + " is not finite or lies beyond 1e100",
                       "vertices", static_cast<int>(v));
  s.radius = radius;
  s.vertices = std::move(vertices);
  const int nv = s.vertexCount();
  const double scale = std::max(s.skeletonSize(), radius);
  const double lengthTolerance = 1e-9 * scale;
  const double planarTolerance = 1e-6 * scale;

  // Where an offending element came from: an entry of the edge list or of the face list.
  struct Origin {
    std::string what, parameter;
    int index;
  };
  auto checkId = [&](int id, const Origin& o) {
    if (id < 0 || id >= nv)
      throw ShapeError(where(s.name) + o.what + " refers to vertex " + std::to_string(id) + " but the shape has " +
                           std::to_string(nv) + " vertices",
                       o.parameter, o.index);
  };

  std::set<std::array<int, 2>> edgeSet;
  std::vector<std::array<int, 2>> orderedEdges;
  auto addEdge = [&](int a, int b, const Origin& o) {
    checkId(a, o);
    checkId(b, o);
    if (a == b)
      throw ShapeError(where(s.name) + o.what + " joins vertex " + std::to_string(a) + " to itself", o.parameter,
                       o.index);
    if ((s.vertices[a] - s.vertices[b]).norm() <= lengthTolerance)
      throw ShapeError(where(s.name) + o.what + " has zero length (vertices " + std::to_string(a) + " and " +
                           std::to_string(b) + " coincide)",
                       o.parameter, o.index);
    if (edgeSet.insert(sortedEdge(a, b)).second) orderedEdges.push_back({a, b});
  };
  for (size_t e = 0; e < edges.size(); ++e)
    addEdge(edges[e][0], edges[e][1], {"edge " + std::to_string(e), "edges", static_cast<int>(e)});

  std::map<std::set<int>, size_t> faceOfVertexSet;
  for (size_t f = 0; f < faceLoops.size(); ++f) {
    const auto& loop = faceLoops[f];
    const std::string what = "face " + std::to_string(f);
    const int index = static_cast<int>(f);
    if (loop.size() < 3) throw ShapeError(where(s.name) + what + " has fewer than 3 vertices", "faces", index);
    for (int id : loop) checkId(id, {what, "faces", index});
    const std::set<int> vertexSet(loop.begin(), loop.end());
    if (vertexSet.size() != loop.size()) throw ShapeError(where(s.name) + what + " repeats a vertex", "faces", index);
    if (const auto [it, added] = faceOfVertexSet.emplace(vertexSet, f); !added)
      throw ShapeError(where(s.name) + what + " repeats face " + std::to_string(it->second), "faces", index);
    // Newell's method: robust normal of a polygon, oriented by the loop's winding.
    Vec3 normal = Vec3::Zero();
    Vec3 centroid = Vec3::Zero();
    for (size_t k = 0; k < loop.size(); ++k) {
      const Vec3& p = s.vertices[loop[k]];
      const Vec3& q = s.vertices[loop[(k + 1) % loop.size()]];
      normal +=
          Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()), (p.x() - q.x()) * (p.y() + q.y()));
      centroid += p;
    }
    centroid /= static_cast<double>(loop.size());
    if (normal.norm() <= lengthTolerance * lengthTolerance)
      throw ShapeError(where(s.name) + what + " has zero area", "faces", index);
    normal.normalize();
    Face face;
    face.loop = loop;
    face.normal = normal;
    face.offset = normal.dot(centroid);
    for (size_t k = 0; k < loop.size(); ++k) {
      const double off = normal.dot(s.vertices[loop[k]]) - face.offset;
      if (std::abs(off) > planarTolerance) {
        std::ostringstream msg;
        msg << where(s.name) << what << " is not planar: vertex " << loop[k] << " is " << std::abs(off)
            << " away from the face's plane";
        throw ShapeError(msg.str(), "faces", index);
      }
    }
    for (size_t k = 0; k < loop.size(); ++k) {
      const Vec3& a = s.vertices[loop[k]];
      const Vec3& b = s.vertices[loop[(k + 1) % loop.size()]];
      const Vec3& c = s.vertices[loop[(k + 2) % loop.size()]];
      if ((b - a).cross(c - b).dot(normal) < -planarTolerance * scale)
        throw ShapeError(
            where(s.name) + what + " is not convex (at vertex " + std::to_string(loop[(k + 1) % loop.size()]) + ")",
            "faces", index);
    }
    s.faces.push_back(std::move(face));
    for (size_t k = 0; k < loop.size(); ++k)
      addEdge(loop[k], loop[(k + 1) % loop.size()], {what + " boundary", "faces", index});
  }
  s.edges = std::move(orderedEdges);
  s.buildAdjacency();

  // Solid iff every face boundary edge is shared by exactly two faces (a closed surface).
  s.solid = false;
  if (!surfaceOnly && !s.faces.empty()) {
    std::map<std::array<int, 2>, int> faceCountPerEdge;
    for (const Face& face : s.faces)
      for (size_t k = 0; k < face.loop.size(); ++k)
        ++faceCountPerEdge[sortedEdge(face.loop[k], face.loop[(k + 1) % face.loop.size()])];
    s.solid =
        std::all_of(faceCountPerEdge.begin(), faceCountPerEdge.end(), [](const auto& kv) { return kv.second == 2; });
  }
  s.updateBounds();
  return s;
}

void Shape::buildAdjacency() {
  vertexEdges.assign(vertices.size(), {});
  edgeFaces.assign(edges.size(), {});
  std::map<std::array<int, 2>, int> edgeIndex;
  for (int e = 0; e < edgeCount(); ++e) {
    vertexEdges[edges[e][0]].push_back(e);
    vertexEdges[edges[e][1]].push_back(e);
    edgeIndex[sortedEdge(edges[e][0], edges[e][1])] = e;
  }
  for (int f = 0; f < faceCount(); ++f) {
    const auto& loop = faces[f].loop;
    for (size_t k = 0; k < loop.size(); ++k) {
      const int from = loop[k], to = loop[(k + 1) % loop.size()];
      const int e = edgeIndex.at(sortedEdge(from, to));
      // The loop is counter-clockwise around the normal, so the face lies to the left of
      // its direction of travel: normal x (to - from) points inward.
      edgeFaces[e].push_back({f, edges[e][0] == from ? 1.0 : -1.0});
    }
  }
  sticksOnly =
      faces.empty() && !edges.empty() &&
      std::all_of(vertexEdges.begin(), vertexEdges.end(), [](const std::vector<int>& e) { return e.size() == 1; });
}

void Shape::updateBounds() {
  double r = 0.0;
  for (const Vec3& v : vertices) r = std::max(r, v.norm());
  boundingRadius = r + radius;
}

void Shape::transform(const Vec3& origin, const Mat3& rotation) {
  for (Vec3& v : vertices) v = rotation * (v - origin);
  for (Face& f : faces) {
    f.normal = (rotation * f.normal).normalized();
    f.offset = f.normal.dot(vertices[f.loop[0]]);
  }
  updateBounds();
}

double Shape::skeletonSize() const {
  double size = 0.0;
  for (size_t a = 0; a < vertices.size(); ++a)
    for (size_t b = a + 1; b < vertices.size(); ++b) size = std::max(size, (vertices[a] - vertices[b]).norm());
  return size;
}

}  // namespace rdem
