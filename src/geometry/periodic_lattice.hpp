// The lattice of a periodic cell: the axis-aligned box [origin, origin + size) repeated along
// its periodic axes (any of x, y, z; the others are open). A grain j seen from grain i is
// the image x_j + shift(n) for an integer image n (n_a = 0 along open axes); the minimum
// image is the one nearest to i. Pure geometry: the cell's dynamics are boundary/periodic_cell.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "geometry/math.hpp"

namespace rdem {

/// Which copy of a grain: its position plus the cell's size times these (each -1, 0 or 1
/// for grains within half a cell of each other).
using LatticeImage = std::array<std::int8_t, 3>;

inline bool isOrigin(const LatticeImage& n) { return (n[0] | n[1] | n[2]) == 0; }

struct PeriodicLattice {
  std::array<bool, 3> periodic{false, false, false};
  Vec3 origin = Vec3::Zero();
  Vec3 size = Vec3::Zero();  ///< edge lengths; used along the periodic axes only

  bool any() const { return periodic[0] || periodic[1] || periodic[2]; }

  /// The translation of image n.
  Vec3 shift(const LatticeImage& n) const { return {n[0] * size.x(), n[1] * size.y(), n[2] * size.z()}; }

  /// The image of j nearest to i (d = x_i - x_j): n_a = round(d_a / L_a) on periodic axes.
  LatticeImage nearestImage(const Vec3& d) const {
    LatticeImage n{0, 0, 0};
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) n[a] = static_cast<std::int8_t>(std::lround(d[a] / size[a]));
    return n;
  }

  /// x moved by whole periods into [origin, origin + size) along the periodic axes.
  Vec3 wrap(const Vec3& x) const {
    Vec3 out = x;
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) {
        out[a] -= std::floor((x[a] - origin[a]) / size[a]) * size[a];
        if (out[a] >= origin[a] + size[a]) out[a] = origin[a];  // rounding of a point just below the top
      }
    return out;
  }

  /// The cell's volume, with unit length along the open axes.
  double volume() const {
    double v = 1.0;
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) v *= size[a];
    return v;
  }
};

}  // namespace rdem
