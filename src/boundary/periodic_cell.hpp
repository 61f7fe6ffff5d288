// A periodic cell (a boundary of boundary/boundary.hpp that grains never touch): the box
// [origin, origin + size) repeated along its periodic axes (geometry/periodic_lattice.hpp).
// Grains leaving it through a face come back through the opposite one, and contacts act
// across the faces between a grain and the nearest image of another (the broad phase pairs
// them, stage 4). Along an open axis the grains are free or held by walls.
// Fixed for now: its size does not change during a run.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"
#include "geometry/periodic_lattice.hpp"

namespace rdem {

struct BoundaryLoad;

struct PeriodicCell {
  static constexpr const char* name = "periodic_cell";
  static constexpr bool takesLoad = false;
  static constexpr bool touchesGrains = false;  ///< no surface: findContacts finds nothing
  PeriodicLattice lattice;

  int findContacts(const PosedShape&, double, std::vector<ContactGeometry>&) const { return 0; }
  Vec3 velocityAt(const Vec3&) const { return Vec3::Zero(); }
  void halfKick(double) {}
  void drift(double) {}
  void takeLoad(const BoundaryLoad&) {}
  std::optional<std::string> failure() const;
  std::string deepOverlapHint() const { return ""; }
  std::string label(int) const { return "the periodic cell"; }
  /// Periodic along x and z, open along y.
  static PeriodicCell example();
  template <class Archive>
  void archive(Archive& a) {
    a(lattice.origin);
    a(lattice.size);
    Vec3 axes(lattice.periodic[0], lattice.periodic[1], lattice.periodic[2]);
    a(axes);
    for (int k = 0; k < 3; ++k) lattice.periodic[k] = axes[k] != 0.0;
  }
};

}  // namespace rdem
