#include "boundary/outlet.hpp"

namespace rdem {

Outlet Outlet::example() {
  Outlet out;
  out.region.center = Vec3(0.5, -0.5, -4.0);
  out.region.radius = 1.5;
  out.removed = 4.0;
  out.removedMass = 2.5;
  return out;
}

}  // namespace rdem
