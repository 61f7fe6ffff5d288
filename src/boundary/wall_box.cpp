#include "boundary/wall_box.hpp"

#include <algorithm>
#include <cmath>

namespace rdem {

bool WallBox::bounds(int axis) const {
  return std::isfinite(low[axis]) && std::isfinite(high[axis]) && high[axis] > low[axis];
}

Vec3 WallBox::extent() const {
  Vec3 e = Vec3::Zero();
  for (int axis = 0; axis < 3; ++axis)
    if (bounds(axis)) e[axis] = high[axis] - low[axis];
  return e;
}

double WallBox::volume() const { return extent().prod(); }

WallBox wallBoxOf(const std::vector<Boundary>& boundaries) {
  WallBox box;
  for (const Boundary& b : boundaries) {
    if (const PeriodicCell* cell = std::get_if<PeriodicCell>(&b)) {
      for (int axis = 0; axis < 3; ++axis)
        if (cell->lattice.periodic[axis]) {
          box.low[axis] = cell->lattice.origin[axis];
          box.high[axis] = cell->lattice.origin[axis] + cell->lattice.size[axis];
        }
      continue;
    }
    Wall plane;
    if (const Wall* w = std::get_if<Wall>(&b))
      plane = *w;
    else if (const ServoWall* s = std::get_if<ServoWall>(&b))
      plane = s->plane();
    else
      continue;
    for (int axis = 0; axis < 3; ++axis) {
      if (plane.normal[axis] == 1.0) box.low[axis] = std::max(box.low[axis], plane.point[axis]);
      if (plane.normal[axis] == -1.0) box.high[axis] = std::min(box.high[axis], plane.point[axis]);
    }
  }
  return box;
}

}  // namespace rdem
