// Named shape generators: sphere, spherocylinder, hexapod, pentagon, box and the five
// Platonic solids. Sizes follow the paper: d is the diameter of the sweeping sphere
// (R = d/2), L the skeleton length, alpha = (L + d) / d (eq. 4). Shapes come out in
// their construction frame, centred on the origin; prepareShape() moves them to the
// principal frame.
#pragma once

#include <string>
#include <vector>

#include "geometry/shape.hpp"

namespace rdem {

/// What a user asks for. Unset values are 0; the generator says which it needs.
struct ShapeSpec {
  std::string kind;     ///< one of generatorNames(), or "obj"
  std::string name;     ///< label of the shape; defaults to kind
  double alpha = 0.0;   ///< aspect ratio (L + d) / d, >= 1
  double length = 0.0;  ///< L: arm length (hexapod), segment length (spherocylinder), circumscribed diameter (pentagon)
  double diameter = 0.0;     ///< d = 2R
  double radius = 0.0;       ///< rounding radius R (box, Platonic, obj); alternative to d
  double edge = 0.0;         ///< edge length of a Platonic core
  Vec3 size = Vec3::Zero();  ///< box core sides
  std::string file;          ///< OBJ file
  double scale = 1.0;        ///< OBJ scale factor
};

/// The generator names accepted by --shape and by `kind` in TOML.
const std::vector<std::string>& generatorNames();

/// Build the skeleton a spec describes. Throws ShapeError on a bad spec (unknown kind,
/// alpha < 1, a missing or non-positive size) naming the parameter.
Shape generateShape(const ShapeSpec& spec);

Shape makeSphere(double radius, const std::string& name = "sphere");
Shape makeSpherocylinder(double length, double radius, const std::string& name = "spherocylinder");
Shape makeHexapod(double armLength, double radius, const std::string& name = "hexapod");
Shape makePentagon(double circumscribedDiameter, double radius, const std::string& name = "pentagon");
Shape makeBox(const Vec3& coreSize, double radius, const std::string& name = "box");
/// kind: tetrahedron, cube, octahedron, dodecahedron, icosahedron.
Shape makePlatonic(const std::string& kind, double edge, double radius);

}  // namespace rdem
