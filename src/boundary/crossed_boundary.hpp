// What every boundary that grains never touch has in common (the periodic cell, inlets,
// outlets): no surface, so no contacts and no surface velocity, and by default no dynamics,
// no load and nothing that can fail. Such a boundary derives from it and declares
// `touchesGrains = false` (boundary/boundary.hpp); its own members hide these defaults.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

struct BoundaryLoad;

struct CrossedBoundary {
  static constexpr bool touchesGrains = false;
  int findContacts(const PosedShape&, double, std::vector<ContactGeometry>&) const { return 0; }
  Vec3 velocityAt(const Vec3&) const { return Vec3::Zero(); }
  void halfKick(double) {}
  void drift(double) {}
  void takeLoad(const BoundaryLoad&) {}
  std::optional<std::string> failure() const { return std::nullopt; }
  std::string deepOverlapHint() const { return ""; }
};

}  // namespace rdem
