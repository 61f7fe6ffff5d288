// Three shapes of different kinds for state round-trip tests: a hexapod (alpha = 2,
// d = 0.5, no faces), a pentagonal plate (alpha = 5, d = 0.2, faces) and a rounded cube
// (edge 0.5, R = 0.05, a closed solid), each prepared (principal frame, mass data) and named.
#pragma once

#include <vector>

#include "io/shape_input.hpp"

namespace rdem::support {

inline std::vector<Shape> hexapodPlateAndCube() {
  ShapeSpec hex;
  hex.kind = "hexapod";
  hex.alpha = 2.0;
  hex.diameter = 0.5;
  hex.name = "hex";
  ShapeSpec plate;
  plate.kind = "pentagon";
  plate.alpha = 5.0;
  plate.diameter = 0.2;
  plate.name = "plate";
  ShapeSpec cube;
  cube.kind = "cube";
  cube.edge = 0.5;
  cube.radius = 0.05;
  cube.name = "cube";
  std::vector<Shape> shapes;
  for (const ShapeSpec& s : {hex, plate, cube}) shapes.push_back(makePreparedShape(s));
  return shapes;
}

}  // namespace rdem::support
