#include "analysis/packing_fraction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "geometry/closest_points.hpp"

namespace rdem {
namespace {

double squaredDistanceToSegment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - x).squaredNorm();
}

}  // namespace

bool insideRShape(const PosedShape& grain, const Vec3& x) {
  const Shape& s = *grain.shape;
  const double r2 = s.radius * s.radius;
  for (int v = 0; v < s.vertexCount(); ++v)
    if ((grain.vertices[v] - x).squaredNorm() <= r2) return true;
  for (const auto& e : s.edges)
    if (squaredDistanceToSegment(x, grain.vertices[e[0]], grain.vertices[e[1]]) <= r2) return true;
  bool insideEveryFace = s.solid;
  for (int f = 0; f < s.faceCount(); ++f) {
    const Face& face = s.faces[f];
    const Vec3& n = grain.faceNormals[f];
    const double height = (x - grain.vertices[face.loop[0]]).dot(n);
    if (height > 0.0) insideEveryFace = false;
    // Within R of the face's interior: the projection falls inside the polygon.
    if (std::abs(height) <= s.radius &&
        insideConvexPolygon(x, n, static_cast<int>(face.loop.size()),
                            [&](int k) -> const Vec3& { return grain.vertices[face.loop[k]]; }))
      return true;
  }
  return insideEveryFace;  // solid skeleton (convex, outward normals): inside all planes
}

double totalGrainVolume(const Simulation& sim) {
  double volume = 0.0;
  for (int g = 0; g < sim.grains().size(); ++g) volume += sim.shapes()[sim.grains().shape[g]].volume;
  return volume;
}

PackingFraction measurePackingFraction(const Simulation& sim, double coreRadius, int pointsAcrossCore) {
  const PressureSphere& sphere = sim.pressureSphere();
  const GrainSet& grains = sim.grains();
  PackingFraction p;
  p.global = totalGrainVolume(sim) / sphere.volume();
  p.coreRadius = coreRadius;
  if (coreRadius <= 0.0) return p;

  // Grains near the core, binned in a cell grid of the largest bounding diameter.
  double cell = 0.0;
  for (const Shape& s : sim.shapes()) cell = std::max(cell, 2.0 * s.boundingRadius);
  auto key = [&](long x, long y, long z) { return (x * 73856093L) ^ (y * 19349663L) ^ (z * 83492791L); };
  auto cellOf = [&](double c) { return static_cast<long>(std::floor(c / cell)); };
  std::unordered_map<long, std::vector<int>> bins;
  std::vector<std::vector<Vec3>> vertices(grains.size()), normals(grains.size());
  for (int g = 0; g < grains.size(); ++g) {
    const Shape& s = sim.shapes()[grains.shape[g]];
    if ((grains.position[g] - sphere.center).norm() > coreRadius + s.boundingRadius) continue;
    for (const Vec3& v : s.vertices) vertices[g].push_back(grains.position[g] + grains.orientation[g] * v);
    for (const Face& f : s.faces) normals[g].push_back(grains.orientation[g] * f.normal);
    const Vec3 x = grains.position[g] - sphere.center;
    bins[key(cellOf(x.x()), cellOf(x.y()), cellOf(x.z()))].push_back(g);
  }

  const double spacing = 2.0 * coreRadius / pointsAcrossCore;
  long inside = 0, total = 0;
  const int n = pointsAcrossCore;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const Vec3 local(-coreRadius + (a + 0.5) * spacing, -coreRadius + (b + 0.5) * spacing,
                         -coreRadius + (c + 0.5) * spacing);
        if (local.norm() > coreRadius) continue;
        ++total;
        const Vec3 x = sphere.center + local;
        const long cx = cellOf(local.x()), cy = cellOf(local.y()), cz = cellOf(local.z());
        bool hit = false;
        for (long dx = -1; dx <= 1 && !hit; ++dx)
          for (long dy = -1; dy <= 1 && !hit; ++dy)
            for (long dz = -1; dz <= 1 && !hit; ++dz) {
              const auto it = bins.find(key(cx + dx, cy + dy, cz + dz));
              if (it == bins.end()) continue;
              for (int g : it->second) {
                const Shape& s = sim.shapes()[grains.shape[g]];
                if ((grains.position[g] - x).squaredNorm() > s.boundingRadius * s.boundingRadius) continue;
                if (insideRShape({&s, vertices[g].data(), normals[g].data(), grains.position[g]}, x)) {
                  hit = true;
                  break;
                }
              }
            }
        inside += hit;
      }
  p.corePoints = total;
  p.core = total ? static_cast<double>(inside) / total : 0.0;
  p.coreError = total ? std::sqrt(p.core * (1.0 - p.core) / total) : 0.0;
  return p;
}

}  // namespace rdem
