#include "boundary/periodic_cell.hpp"

namespace rdem {

PeriodicCell PeriodicCell::example() {
  PeriodicCell c;
  c.lattice.periodic = {true, false, true};
  c.lattice.origin = Vec3(-1.0, -2.0, 0.5);
  c.lattice.size = Vec3(4.0, 3.0, 5.0);
  return c;
}

std::optional<std::string> PeriodicCell::failure() const {
  for (int a = 0; a < 3; ++a)
    if (lattice.periodic[a] && !(lattice.size[a] > 0.0 && std::isfinite(lattice.size[a])))
      return std::string("its size along ") + "xyz"[a] + " is not a positive number";
  if (!lattice.origin.allFinite()) return "its origin is not finite";
  return std::nullopt;
}

}  // namespace rdem
