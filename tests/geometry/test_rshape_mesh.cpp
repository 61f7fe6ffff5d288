// The triangulated R-shape surfaces of geometry/rshape_mesh against brute force and closed
// forms: every piece closed and outward, every point at distance R from its feature and never
// farther from the skeleton, piece volumes against the exact volumes of the inscribed solids
// (prism, slab) or the bounds of a convex polyhedron inscribed in a sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <utility>

#include "geometry/rshape_mesh.hpp"
#include "geometry/shape_generators.hpp"
#include "support/skeleton_sampling.hpp"

using namespace rdem;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<Shape> someShapes() {
  return {makeSphere(0.5),
          makeSpherocylinder(2.0, 0.3),
          makeHexapod(1.0, 0.5),
          makePentagon(3.0, 0.2),
          makeBox(Vec3(1.0, 2.0, 0.5), 0.1),
          makePlatonic("tetrahedron", 1.0, 0.25),
          makePlatonic("dodecahedron", 1.0, 0.1)};
}

/// Rounding bound on a mesh point's distance to its feature: the point is v + R d with d a
/// unit vector built from cos/sin (|d| = 1 within 4 eps), each of the 3 coordinates rounded
/// once more in the sum; 16 eps (|v| + R) bounds all of it with margin for the feature distance.
double distanceTolerance(const Shape& s) { return 16.0 * kEps * (s.boundingRadius + s.radius); }

/// Volume enclosed by triangles (divergence theorem), positive for outward triangles.
double enclosedVolume(const TriangleMesh& m, const MeshPiece& p) {
  double v = 0.0;
  for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t) {
    const auto& [a, b, c] = m.triangles[t];
    v += m.points[a].dot(m.points[b].cross(m.points[c])) / 6.0;
  }
  return v;
}

/// Rounding bound on enclosedVolume: each term is at most |p|^3 / 6 and carries a relative
/// error below 8 eps (two products, one cross product, one division, the running sum adds
/// one eps per term at most over the partial sums, bounded by the same magnitude).
double volumeTolerance(const TriangleMesh& m, const MeshPiece& p) {
  double largest = 0.0;
  for (int k = p.firstPoint; k < p.firstPoint + p.pointCount; ++k) largest = std::max(largest, m.points[k].norm());
  return (8.0 + p.triangleCount) * kEps * p.triangleCount * largest * largest * largest / 6.0;
}

double pointFaceDistance(const Vec3& x, const Shape& s, const Face& f) {
  double best = 1e300;
  const Vec3& o = s.vertices[f.loop[0]];
  const Vec3 q = x - (x - o).dot(f.normal) * f.normal;
  bool inside = true;
  for (size_t k = 0; k < f.loop.size(); ++k) {
    const Vec3& a = s.vertices[f.loop[k]];
    const Vec3& b = s.vertices[f.loop[(k + 1) % f.loop.size()]];
    best = std::min(best, support::pointSegmentDistance(x, a, b));
    if ((b - a).cross(q - a).dot(f.normal) < 0.0) inside = false;
  }
  if (inside) best = std::min(best, std::abs((x - o).dot(f.normal)));
  return best;
}

double distanceToFeature(const Vec3& x, const Shape& s, const MeshPiece& p) {
  switch (p.kind) {
    case MeshPieceKind::VertexSphere:
      return (x - s.vertices[p.feature]).norm();
    case MeshPieceKind::EdgeCylinder:
      return support::pointSegmentDistance(x, s.vertices[s.edges[p.feature][0]], s.vertices[s.edges[p.feature][1]]);
    case MeshPieceKind::FaceSlab:
      return pointFaceDistance(x, s, s.faces[p.feature]);
  }
  return -1.0;
}

double polygonArea(const Shape& s, const Face& f) {
  Vec3 twiceArea = Vec3::Zero();
  for (size_t k = 0; k < f.loop.size(); ++k)
    twiceArea += s.vertices[f.loop[k]].cross(s.vertices[f.loop[(k + 1) % f.loop.size()]]);
  return 0.5 * twiceArea.dot(f.normal);
}

/// A-priori angular radius bound of a UV-sphere face's circumcircle (see the test below).
double uvFaceAngularRadiusBound(int resolution) {
  const int bands = std::max(2, resolution / 2);
  return kPi / bands + kPi / resolution;
}

}  // namespace

TEST(RShapeMesh, EveryPieceIsClosedAndItsTrianglesAreOrientedOutward) {
  for (const Shape& s : someShapes())
    for (int resolution : {4, 5, 12}) {
      SCOPED_TRACE(s.name + " resolution " + std::to_string(resolution));
      const RShapeMesh mesh = meshRShape(s, resolution);
      ASSERT_EQ(mesh.pieces.size(), size_t(s.vertexCount() + s.edgeCount() + s.faceCount()));
      for (const MeshPiece& p : mesh.pieces) {
        // Closed and consistently oriented: every directed edge appears once and its
        // reverse once (each edge shared by exactly two triangles, traversed oppositely).
        std::map<std::pair<int, int>, int> directed;
        for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t) {
          const auto& tri = mesh.surface.triangles[t];
          for (int k = 0; k < 3; ++k) {
            const int a = tri[k], b = tri[(k + 1) % 3];
            ASSERT_GE(a, p.firstPoint);
            ASSERT_LT(a, p.firstPoint + p.pointCount);
            ASSERT_NE(a, b);
            ++directed[{a, b}];
          }
        }
        for (const auto& [edge, count] : directed) {
          EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
          EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "edge " << edge.first << "-" << edge.second;
        }
        // Outward: the enclosed volume is positive (a reversed piece would give minus it).
        EXPECT_GT(enclosedVolume(mesh.surface, p), volumeTolerance(mesh.surface, p));
      }
    }
}

TEST(RShapeMesh, EveryPointIsAtDistanceRFromItsFeatureAndNoFartherFromTheSkeleton) {
  for (const Shape& s : someShapes()) {
    SCOPED_TRACE(s.name);
    const RShapeMesh mesh = meshRShape(s, 12);
    const support::PosedSkeleton skeleton{&s, Quat::Identity(), Vec3::Zero()};
    const double tolerance = distanceTolerance(s);
    for (const MeshPiece& p : mesh.pieces)
      for (int k = p.firstPoint; k < p.firstPoint + p.pointCount; ++k) {
        const Vec3& x = mesh.surface.points[k];
        EXPECT_NEAR(distanceToFeature(x, s, p), s.radius, tolerance) << "point " << k;
        EXPECT_LE(support::pointSkeletonDistance(x, skeleton), s.radius + tolerance) << "point " << k;
      }
  }
}

TEST(RShapeMesh, CountsOfPointsAndTrianglesFollowTheConstruction) {
  const int n = 12, bands = 6;
  const Shape hexapod = makeHexapod(1.0, 0.5);  // 6 vertices, 3 edges
  const RShapeMesh mesh = meshRShape(hexapod, n);
  const int spherePoints = n * (bands - 1) + 2, sphereTriangles = 2 * n * (bands - 1);
  const int cylinderPoints = 2 * n, cylinderTriangles = 2 * n + 2 * (n - 2);
  EXPECT_EQ(mesh.surface.points.size(), size_t(6 * spherePoints + 3 * cylinderPoints));
  EXPECT_EQ(mesh.surface.triangles.size(), size_t(6 * sphereTriangles + 3 * cylinderTriangles));
  const Shape pentagon = makePentagon(3.0, 0.2);  // 5 vertices, 5 edges, 1 face
  const RShapeMesh plate = meshRShape(pentagon, n);
  const MeshPiece& slab = plate.pieces.back();
  EXPECT_EQ(slab.kind, MeshPieceKind::FaceSlab);
  EXPECT_EQ(slab.pointCount, 10);
  EXPECT_EQ(slab.triangleCount, 2 * (5 - 2) + 2 * 5);
}

TEST(RShapeMesh, SphereVolumeIsBetweenTheInscribedBallsAndRisesTowardsTheBall) {
  // Each vertex piece is a convex polyhedron inscribed in the sphere of radius R, so its
  // volume is below 4/3 pi R^3 and above 4/3 pi h^3, h the smallest distance from the centre
  // to a face plane. h = R cos(rho), rho the angular radius of a face's circumcircle; a UV
  // face lies in a cell of dtheta = pi / bands by dphi = 2 pi / n whose circumcircle is
  // centred on the cell's mid meridian between its latitudes, so rho <= dtheta + dphi / 2.
  const double radius = 0.7;
  const Shape ball = makeSphere(radius);
  const double ballVolume = 4.0 / 3.0 * kPi * radius * radius * radius;
  double previous = 0.0;
  for (int n : {8, 12, 16, 32, 64, 128}) {
    SCOPED_TRACE("resolution " + std::to_string(n));
    const RShapeMesh mesh = meshRShape(ball, n);
    const MeshPiece& p = mesh.pieces.at(0);
    const double volume = enclosedVolume(mesh.surface, p), tolerance = volumeTolerance(mesh.surface, p);
    // Convex, and the smallest face-plane distance measured on the mesh.
    double nearestPlane = radius;
    for (int t = p.firstTriangle; t < p.firstTriangle + p.triangleCount; ++t) {
      const auto& [a, b, c] = mesh.surface.triangles[t];
      const Vec3 normal = (mesh.surface.points[b] - mesh.surface.points[a])
                              .cross(mesh.surface.points[c] - mesh.surface.points[a])
                              .normalized();
      const double offset = normal.dot(mesh.surface.points[a]);
      nearestPlane = std::min(nearestPlane, offset);
      for (int k = p.firstPoint; k < p.firstPoint + p.pointCount; ++k)
        ASSERT_LE(normal.dot(mesh.surface.points[k]), offset + 8.0 * kEps * radius) << "not convex at triangle " << t;
    }
    const double aPriori = radius * std::cos(uvFaceAngularRadiusBound(n));
    EXPECT_GE(nearestPlane, aPriori - 8.0 * kEps * radius);
    EXPECT_LT(volume, ballVolume);
    EXPECT_GE(volume, 4.0 / 3.0 * kPi * std::pow(nearestPlane, 3) - tolerance);
    EXPECT_GE(volume, 4.0 / 3.0 * kPi * std::pow(aPriori, 3) - tolerance);
    EXPECT_GT(volume, previous);  // finer meshes inscribe larger polyhedra
    previous = volume;
  }
  // At 128 segments the a-priori bound alone leaves at most 1 - cos^3(3 pi / 128) = 0.8 %.
  EXPECT_GT(previous, ballVolume * std::pow(std::cos(uvFaceAngularRadiusBound(128)), 3));
}

TEST(RShapeMesh, CylinderAndSlabVolumesAreThoseOfTheInscribedPrismAndTheSlab) {
  // An edge piece is a regular n-gon prism inscribed in the cylinder: (n/2) R^2 sin(2 pi / n) L.
  // A face piece is the polygon extruded over 2R: 2 R A.
  const Shape rod = makeSpherocylinder(2.5, 0.3);
  const Shape plate = makePentagon(3.0, 0.2);
  for (int n : {4, 7, 12, 40}) {
    SCOPED_TRACE("resolution " + std::to_string(n));
    const RShapeMesh rodMesh = meshRShape(rod, n);
    const MeshPiece& cylinder = rodMesh.pieces.at(2);
    ASSERT_EQ(cylinder.kind, MeshPieceKind::EdgeCylinder);
    const double prism = 0.5 * n * rod.radius * rod.radius * std::sin(2.0 * kPi / n) * 2.5;
    EXPECT_NEAR(enclosedVolume(rodMesh.surface, cylinder), prism, volumeTolerance(rodMesh.surface, cylinder));
    const RShapeMesh plateMesh = meshRShape(plate, n);
    const MeshPiece& slab = plateMesh.pieces.back();
    ASSERT_EQ(slab.kind, MeshPieceKind::FaceSlab);
    EXPECT_NEAR(enclosedVolume(plateMesh.surface, slab), 2.0 * plate.radius * polygonArea(plate, plate.faces[0]),
                volumeTolerance(plateMesh.surface, slab));
  }
}

TEST(RShapeMesh, ExtentInEveryDirectionIsThatOfTheRShapeWithinTheSphereBound) {
  // Support function of the R-shape along a unit d: max over vertices of v.d, plus R. The mesh
  // lies inside it, and each vertex sphere contains the ball of radius R cos(rho).
  std::mt19937_64 rng(7);
  for (const Shape& s : someShapes()) {
    SCOPED_TRACE(s.name);
    const int n = 16;
    const RShapeMesh mesh = meshRShape(s, n);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec3 d = support::randomUnitVector(rng);
      double skeleton = -1e300, drawn = -1e300;
      for (const Vec3& v : s.vertices) skeleton = std::max(skeleton, v.dot(d));
      for (const Vec3& p : mesh.surface.points) drawn = std::max(drawn, p.dot(d));
      EXPECT_LE(drawn, skeleton + s.radius + distanceTolerance(s));
      EXPECT_GE(drawn, skeleton + s.radius * std::cos(uvFaceAngularRadiusBound(n)) - distanceTolerance(s));
    }
  }
}

TEST(RShapeMesh, RefusesAResolutionBelowTheMinimum) {
  EXPECT_THROW(meshRShape(makeSphere(1.0), kMinimumMeshResolution - 1), std::invalid_argument);
  EXPECT_NO_THROW(meshRShape(makeSphere(1.0), kMinimumMeshResolution));
}
