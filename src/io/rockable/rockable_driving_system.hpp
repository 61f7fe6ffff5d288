// Rockable's drivingSystem.txt: how the driven bodies (the first nDriven particles of a conf)
// move. Checked in github.com/richefeu/rockable, src/Core/DrivingSystem.cpp (DrivingSystem::
// read: `Control <type> <body> <value>` lines, '#', '/' or '!' comment lines) and Rockable::
// velocityControlledDrive in src/Core/Rockable.cpp (_x_Vel_ sets vel.x and moves pos.x by
// dt * value each step; a driven body without a control does not move at all).
// rdem reads and writes only the translation velocity controls _x_Vel_, _y_Vel_, _z_Vel_,
// which are exactly its moving walls; any other control, a servo or a periodic loading is an
// InputError naming the file, the line and the key.
#pragma once

#include <array>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "geometry/math.hpp"

namespace rdem {

/// The controlled velocity components of one driven body.
struct RockableVelocityControl {
  Vec3 velocity = Vec3::Zero();
  std::array<bool, 3> controlled{false, false, false};
  int line = 0;  ///< first Control line of this body
};

/// By body index. fileName is used in error messages only.
std::map<long long, RockableVelocityControl> parseRockableDrivingSystem(std::istream& in, const std::string& fileName);

/// Three Control lines (x, y, z) per moving body; a comment only when none moves.
std::string formatRockableDrivingSystem(const std::vector<std::pair<int, Vec3>>& bodyVelocities);

}  // namespace rdem
