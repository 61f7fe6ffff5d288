// Benchmark fixture: N hexapods (alpha = 3, d = 1) jammed in a box. They are inserted at
// random at a low packing fraction, then the six walls close in, each servoed to the
// target pressure p (inward speed proportional to the pressure deficit, at most 0.3 d per
// unit time so that the contact dashpots do not resist a wall more than p does), until
// the grains hold at least 4.5 contacts each on average and their kinetic energy is below
// a fifth of the elastic one: a dense, nearly jammed packing with k_n / (p d) = 1e4 (the
// walls still hunt around the target pressure; issue 3's compaction gives true jammed
// states, this is a realistic load for timing a step). (Issue 3's
// pressure-controlled compaction will give the paper's packings; this is only a
// realistic load for timing a step.) The state is cached (a case file that `rdem run`
// reads) so that the preparation runs once per N.
#pragma once

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/case_reader.hpp"
#include "io/shape_input.hpp"
#include "io/state_writer.hpp"
#include "simulation/setup.hpp"

namespace rdem::bench {

inline CaseDescription hexapodGas(int count) {
  CaseDescription c;
  ShapeSpec spec;
  spec.kind = "hexapod";
  spec.alpha = 3.0;
  spec.diameter = 1.0;
  c.shapes.push_back(makePreparedShape(spec));
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.2;
  law.friction = 0.0;
  c.law = law;
  c.density = 1.0;
  c.seed = 2026;
  c.duration = 1.0;
  const double half = 0.5 * std::cbrt(count * c.shapes[0].volume / 0.10);  // packing fraction 0.10
  RandomInsertion in;
  in.shape = 0;
  in.count = count;
  in.region.boxMin = Vec3::Constant(-half);
  in.region.boxMax = Vec3::Constant(half);
  in.maxSpeed = 0.1;
  c.insertions.push_back(in);
  for (int k = 0; k < 3; ++k) {
    c.boundaries.push_back(Wall{-half * Vec3::Unit(k), Vec3::Unit(k), Vec3::Zero()});
    c.boundaries.push_back(Wall{half * Vec3::Unit(k), -Vec3::Unit(k), Vec3::Zero()});
  }
  return c;
}

/// Path of the cached jammed state for N grains (prepared on first use).
inline std::string jammedHexapods(int count, const std::string& cacheDirectory) {
  const std::string path = cacheDirectory + "/jammed_hexapods_a3_" + std::to_string(count) + ".toml";
  if (std::filesystem::exists(path)) return path;
  std::filesystem::create_directories(cacheDirectory);
  const CaseDescription c = hexapodGas(count);
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  const double pressure = 1.0, speed = 0.3;
  for (long n = 0; n < 400000; ++n) {
    double fastest = 0.0;
    const auto wallOf = [&](int w) -> Wall& { return std::get<Wall>(sim.boundaries()[w]); };
    for (int w = 0; w < static_cast<int>(sim.boundaries().size()); ++w) {
      Wall& wall = wallOf(w);
      // The area a wall presses on: the box's cross-section across its normal.
      const int axis = std::abs(wall.normal.x()) > 0.5 ? 0 : std::abs(wall.normal.y()) > 0.5 ? 1 : 2;
      double area = 1.0;
      for (int k = 0; k < 3; ++k)
        if (k != axis) area *= std::abs(wallOf(2 * k).point[k] - wallOf(2 * k + 1).point[k]);
      const double push = sim.boundaryLoad(w).force.dot(-wall.normal);
      const double deficit = 1.0 - push / (pressure * area);
      wall.velocity = speed * std::clamp(deficit, -1.0, 1.0) * wall.normal;
      fastest = std::max(fastest, wall.velocity.norm());
    }
    sim.step();
    if (n % 5000 == 0)
      std::fprintf(stderr, "preparing %d hexapods: step %ld, wall speed %.3g, E_kin/E_el %.3g, contacts %zu\n", count,
                   n, fastest, sim.kineticEnergy() / std::max(1e-300, sim.elasticEnergy()), sim.grainContacts().size());
    (void)fastest;
    if (n > 1000 && sim.grainContacts().size() >= 4.5 * count && sim.kineticEnergy() < 0.2 * sim.elasticEnergy()) break;
  }
  for (Boundary& b : sim.boundaries()) std::get<Wall>(b).velocity.setZero();
  writeState(path, sim, c);
  return path;
}

}  // namespace rdem::bench

namespace rdem::bench {

/// The cached jammed packing of `baseCount` grains repeated on an nx x ny x nz lattice of
/// boxes, one set of six walls around the whole: a jammed load of any size without
/// preparing it (the seams, where the walls were, are the only different regions).
inline CaseDescription tiledJammedHexapods(int baseCount, int nx, int ny, int nz, const std::string& cacheDirectory) {
  const CaseDescription base = readCaseFile(jammedHexapods(baseCount, cacheDirectory));
  // The box is the six walls' planes (the state holds them where the servo left them);
  // boxes touch, so grains across a seam overlap by the sum of their wall overlaps.
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  for (const Wall& w : boundariesOfType<Wall>(base.boundaries))
    for (int k = 0; k < 3; ++k)
      if (std::abs(w.normal[k]) > 0.5) (w.normal[k] > 0 ? lo[k] : hi[k]) = w.point[k];
  const Vec3 period = hi - lo;
  CaseDescription c = base;
  c.grains.clear();
  c.boundaries.clear();
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      for (int iz = 0; iz < nz; ++iz)
        for (GrainPlacement g : base.grains) {
          g.position += period.cwiseProduct(Vec3(ix, iy, iz));
          c.grains.push_back(g);
        }
  const Vec3 top = lo + period.cwiseProduct(Vec3(nx, ny, nz));
  for (int k = 0; k < 3; ++k) {
    c.boundaries.push_back(Wall{lo, Vec3::Unit(k), Vec3::Zero()});
    c.boundaries.push_back(Wall{top, -Vec3::Unit(k), Vec3::Zero()});
  }
  return c;
}

}  // namespace rdem::bench
