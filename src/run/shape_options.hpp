// The options that describe one shape (--shape NAME with its sizes, or --shape-file F.shp
// --name NAME), shared by the sub-commands that need a shape and by rdem.compact in Python.
// app/shape_cli.hpp puts them on a command line; errors name the option (--alpha).
#pragma once

#include <string>
#include <vector>

#include "geometry/shape_generators.hpp"

namespace rdem {

struct ShapeOptions {
  std::string kind;
  double alpha = 0.0, length = 0.0, diameter = 0.0, radius = 0.0, edge = 0.0, scale = 1.0;
  std::vector<double> size;
  std::string objFile, shapeFile, libraryName;

  /// The shape in its principal frame; `centerOfMass` receives its centre in the frame the
  /// shape was described in. Throws InputError naming the offending option.
  Shape build(Vec3* centerOfMass = nullptr, Mat3* principalAxes = nullptr) const;

 private:
  /// An option given for a generator it does not apply to (--alpha for a sphere): refused
  /// rather than ignored. Throws InputError naming the option.
  void refuseOptionsOfOtherShapes() const;
};

}  // namespace rdem
