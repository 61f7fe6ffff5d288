// What the Rockable tests share: hand-written Rockable shape library entries, in their
// principal frames (preCompDone y): a rod (segment of length 0.2, R = 0.05), a ball
// (R = 0.1) and square plates; the library of a rod, a ball and a ground plate (the y = 0
// plane, R = 0.01); and a look-up in the warnings of an import.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace rdem::support {

/// The library entry "Rod": a segment of length 0.2 along x, R = 0.05.
inline constexpr const char* kRockableRod = R"(<
name Rod
radius 0.05
preCompDone y
volume 0.0020943951023931952
I/m 0.001 0.0052 0.0052
nv 2
-0.1 0 0
0.1 0 0
ne 1
0 1
nf 0
>
)";

/// The library entry "Ball": a sphere of radius 0.1.
inline constexpr const char* kRockableBall = R"(<
name Ball
radius 0.1
preCompDone y
volume 0.004188790204786391
I/m 0.004 0.004 0.004
nv 1
0 0 0
ne 0
nf 0
>
)";

/// The library entry `name`: a square plate of side 2 `halfSide` centred on the origin, in the
/// plane normal to axis `normalAxis` (0, 1, 2: x, y, z), of radius `radius` and volume
/// `volume`, with I/m 1 1 1. Its corners run (-, -), (+, -), (+, +), (-, +) over the two other
/// axes, in increasing order; one face.
inline std::string rockableSquarePlate(const std::string& name, int normalAxis, double halfSide, double radius,
                                       double volume) {
  const int u = normalAxis == 0 ? 1 : 0, v = normalAxis == 2 ? 1 : 2;
  std::ostringstream s;
  s << "<\nname " << name << "\nradius " << radius << "\npreCompDone y\nvolume " << volume << "\nI/m 1 1 1\nnv 4\n";
  const int signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& sign : signs) {
    double corner[3] = {0.0, 0.0, 0.0};
    corner[u] = sign[0] * halfSide;
    corner[v] = sign[1] * halfSide;
    s << corner[0] << " " << corner[1] << " " << corner[2] << "\n";
  }
  s << "ne 4\n0 1\n1 2\n2 3\n3 0\nnf 1\n4 0 1 2 3\n>\n";
  return s.str();
}

/// The rod, the ball and "Ground": a plate of side 4 in the y = 0 plane, R = 0.01, volume 1.
inline const std::string kRockableLibrary =
    std::string(kRockableRod) + kRockableBall + rockableSquarePlate("Ground", 1, 2.0, 0.01, 1.0);

/// Whether one of `warnings` contains `text`.
inline bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace rdem::support
