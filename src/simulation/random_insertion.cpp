#include "simulation/random_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "contact/narrow_phase.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {
namespace {

/// A grain posed for the overlap test.
struct PosedCopy {
  const Shape* shape;
  std::vector<Vec3> vertices, normals;
  Vec3 center;
  PosedShape view() const { return {shape, vertices.data(), normals.data(), center}; }
};

PosedCopy pose(const Shape& s, const Vec3& x, const Quat& q) {
  PosedCopy p{&s, {}, {}, x};
  for (const Vec3& v : s.vertices) p.vertices.push_back(x + q * v);
  for (const Face& f : s.faces) p.normals.push_back(q * f.normal);
  return p;
}

/// For a convex solid, whether a point lies inside its core (then a small grain could be
/// nested inside a big one without any surface contact).
bool insideConvexCore(const PosedCopy& p, const Vec3& x) {
  if (!p.shape->solid) return false;
  for (int f = 0; f < p.shape->faceCount(); ++f)
    if ((x - p.vertices[p.shape->faces[f].loop[0]]).dot(p.normals[f]) > 0.0) return false;
  return true;
}

struct CellKey {
  long x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return static_cast<size_t>(k.x * 73856093L ^ k.y * 19349663L ^ k.z * 83492791L);
  }
};

}  // namespace

Quat uniformRandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (;;) {
    Quat q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    if (q.norm() > 1e-6) return q.normalized();
  }
}

Vec3 randomVector(std::mt19937_64& rng, double maxLength) {
  if (maxLength <= 0.0) return Vec3::Zero();
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vec3 d(gauss(rng), gauss(rng), gauss(rng));
  while (d.norm() < 1e-9) d = Vec3(gauss(rng), gauss(rng), gauss(rng));
  return d.normalized() * (maxLength * unit(rng));
}

int insertRandomly(const std::vector<Shape>& shapes, int shape, int count, const Region& region,
                   const std::vector<Boundary>& boundaries, int maxAttemptsPerGrain, std::mt19937_64& rng,
                   std::vector<PlacedGrain>& placed) {
  double maxBounding = 0.0;
  for (const Shape& s : shapes) maxBounding = std::max(maxBounding, s.boundingRadius);
  const double cell = 2.0 * maxBounding;
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  std::vector<PosedCopy> posed;
  // A cell index, clamped so that the conversion (and the neighbour offsets added to it)
  // cannot overflow however far or however small the cells are.
  const auto index = [&](double v) {
    constexpr double kLimit = 4e18;
    const double c = std::floor(v / cell);
    return static_cast<long>(c > kLimit ? kLimit : c < -kLimit ? -kLimit : c == c ? c : 0.0);
  };
  auto keyOf = [&](const Vec3& x) { return CellKey{index(x.x()), index(x.y()), index(x.z())}; };
  for (const PlacedGrain& g : placed) {
    posed.push_back(pose(shapes[g.shape], g.position, g.orientation));
    grid[keyOf(g.position)].push_back(static_cast<int>(posed.size()) - 1);
  }

  // In a periodic cell a candidate must miss the images of the grains too: it is tested at
  // each of its own images that comes within reach of the cell (geometry/periodic_lattice).
  PeriodicLattice lattice;
  for (const Boundary& b : boundaries)
    if (const PeriodicCell* c = std::get_if<PeriodicCell>(&b)) lattice = c->lattice;
  std::vector<Vec3> imageShifts{Vec3::Zero()};
  for (std::int8_t nz = -1; nz <= 1; ++nz)
    for (std::int8_t ny = -1; ny <= 1; ++ny)
      for (std::int8_t nx = -1; nx <= 1; ++nx) {
        const LatticeImage n{nx, ny, nz};
        bool valid = !isOrigin(n);
        for (int a = 0; a < 3; ++a) valid = valid && (n[a] == 0 || lattice.periodic[a]);
        if (valid) imageShifts.push_back(lattice.shift(n));
      }
  const auto nearTheCell = [&](const Vec3& x) {
    for (int a = 0; a < 3; ++a)
      if (lattice.periodic[a] && (x[a] < lattice.origin[a] - cell || x[a] > lattice.origin[a] + lattice.size[a] + cell))
        return false;
    return true;
  };

  const Shape& s = shapes[shape];
  const double r = s.boundingRadius;
  // Centres are drawn in [lo, hi] (the box, or the ball's bounding cube), then kept inside
  // the ball of radius ballRadius when the region is a ball.
  Vec3 lo = region.boxMin, hi = region.boxMax;
  double ballRadius = 0.0;
  if (region.isBall()) {
    ballRadius = region.radius > r ? region.radius - r : region.radius;
    lo = region.center - Vec3::Constant(ballRadius);
    hi = region.center + Vec3::Constant(ballRadius);
  } else {
    for (int k = 0; k < 3; ++k)
      if (hi[k] - lo[k] > 2.0 * r && !lattice.periodic[k]) {  // a periodic axis has no side to keep off
        lo[k] += r;
        hi[k] -= r;
      }
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ContactGeometry> contacts;
  int done = 0;
  for (int n = 0; n < count; ++n) {
    bool ok = false;
    for (int attempt = 0; attempt < maxAttemptsPerGrain && !ok; ++attempt) {
      const Vec3 x(lo.x() + (hi.x() - lo.x()) * unit(rng), lo.y() + (hi.y() - lo.y()) * unit(rng),
                   lo.z() + (hi.z() - lo.z()) * unit(rng));
      if (region.isBall() && (x - region.center).norm() > ballRadius) continue;
      const Quat q = uniformRandomRotation(rng);
      PosedCopy candidate = pose(s, x, q);
      ok = true;
      // A grain behind a wall or outside a membrane touches it too: one test for both.
      for (size_t b = 0; b < boundaries.size() && ok; ++b) {
        contacts.clear();
        ok = std::visit([&](const auto& boundary) { return boundary.findContacts(candidate.view(), 0.0, contacts); },
                        boundaries[b]) == 0;
      }
      for (size_t image = 0; image < imageShifts.size() && ok; ++image) {
        const Vec3 xi = x + imageShifts[image];
        if (image > 0 && !nearTheCell(xi)) continue;
        const PosedCopy shifted = image > 0 ? pose(s, xi, q) : PosedCopy{};
        const PosedCopy& probe = image > 0 ? shifted : candidate;
        const CellKey key = keyOf(xi);
        for (long dz = -1; dz <= 1 && ok; ++dz)
          for (long dy = -1; dy <= 1 && ok; ++dy)
            for (long dx = -1; dx <= 1 && ok; ++dx) {
              const auto it = grid.find(CellKey{key.x + dx, key.y + dy, key.z + dz});
              if (it == grid.end()) continue;
              for (int other : it->second) {
                const PosedCopy& o = posed[other];
                if ((o.center - xi).norm() >= o.shape->boundingRadius + r) continue;
                contacts.clear();
                if (findContacts(probe.view(), o.view(), 0.0, contacts) > 0 || insideConvexCore(o, xi) ||
                    insideConvexCore(probe, o.center)) {
                  ok = false;
                  break;
                }
              }
            }
      }
      const CellKey key = keyOf(x);
      if (ok) {
        placed.push_back({shape, x, q});
        posed.push_back(std::move(candidate));
        grid[key].push_back(static_cast<int>(posed.size()) - 1);
        ++done;
      }
    }
    if (!ok) break;
  }
  return done;
}

}  // namespace rdem
