// The lattice of a periodic cell: the axis-aligned box [origin, origin + size) repeated along
// its periodic axes (any of x, y, z; the others are open). A grain j seen from grain i is
// the image x_j + shift(n) for an integer image n (n_a = 0 along open axes); the minimum
// image is the one nearest to i; with Lees–Edwards shear the images above and below are
// offset along x and slide. Pure geometry: the cell's dynamics are boundary/periodic_cell.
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
  /// Lees–Edwards simple shear (gradient along y, flow along x; needs x and y periodic): the
  /// images above the cell (n_y = 1) are offset along x by `shear`, kept in [-Lx/2, Lx/2),
  /// and move at shearRate Ly along x, the velocity of the mean flow v_x = shearRate y
  /// across one period.
  double shear = 0.0;
  double shearRate = 0.0;

  bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
  bool sheared() const { return shear != 0.0 || shearRate != 0.0; }

  /// The translation of image n.
  Vec3 shift(const LatticeImage& n) const { return {n[0] * size.x() + n[1] * shear, n[1] * size.y(), n[2] * size.z()}; }
  /// The velocity of image n relative to its grain (non-zero across a sheared face).
  Vec3 shiftVelocity(const LatticeImage& n) const { return {n[1] * shearRate * size.y(), 0.0, 0.0}; }

  /// The image of j nearest to i (d = x_i - x_j): n_a = round(d_a / L_a) on periodic axes,
  /// y first, x then taken past the image's shear offset.
  LatticeImage nearestImage(const Vec3& d) const {
    LatticeImage n{0, 0, 0};
    if (periodic[1]) n[1] = static_cast<std::int8_t>(std::lround(d.y() / size.y()));
    if (periodic[0]) n[0] = static_cast<std::int8_t>(std::lround((d.x() - n[1] * shear) / size.x()));
    if (periodic[2]) n[2] = static_cast<std::int8_t>(std::lround(d.z() / size.z()));
    return n;
  }

  /// How many periods x lies beyond the cell along each periodic axis (y first, then x past
  /// the shear offset of that many periods): x - shift of them is in [origin, origin + size).
  std::array<double, 3> periodsOut(const Vec3& x) const {
    std::array<double, 3> k{0.0, 0.0, 0.0};
    if (periodic[1]) k[1] = std::floor((x.y() - origin.y()) / size.y());
    if (periodic[0]) k[0] = std::floor((x.x() - k[1] * shear - origin.x()) / size.x());
    if (periodic[2]) k[2] = std::floor((x.z() - origin.z()) / size.z());
    return k;
  }

  /// x moved by whole periods into [origin, origin + size) along the periodic axes.
  Vec3 wrap(const Vec3& x) const {
    const std::array<double, 3> k = periodsOut(x);
    Vec3 out(x.x() - k[0] * size.x() - k[1] * shear, x.y() - k[1] * size.y(), x.z() - k[2] * size.z());
    for (int a = 0; a < 3; ++a)  // rounding of a point just below the top
      if (periodic[a] && out[a] >= origin[a] + size[a]) out[a] = origin[a];
    return out;
  }
  /// A velocity as its grain's image in the cell has it after wrap(x): less the image
  /// velocity of the periods it crossed.
  Vec3 wrapVelocity(const Vec3& x, const Vec3& v) const {
    return {v.x() - periodsOut(x)[1] * shearRate * size.y(), v.y(), v.z()};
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
