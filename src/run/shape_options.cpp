#include "run/shape_options.hpp"

#include <fstream>

#include "geometry/mass_properties.hpp"
#include "io/input_error.hpp"
#include "io/obj_reader.hpp"
#include "io/rockable/shp_format.hpp"

namespace rdem {

void ShapeOptions::refuseOptionsOfOtherShapes() const {
  const auto refuse = [&](const char* option, const std::string& which) {
    throw InputError("<command line>", 0, option, "applies to " + which + " only, not to --shape " + kind);
  };
  const bool platonic = kind == "tetrahedron" || kind == "cube" || kind == "octahedron" || kind == "dodecahedron" ||
                        kind == "icosahedron";
  if ((alpha != 0.0 || length != 0.0) && kind != "hexapod" && kind != "pentagon" && kind != "spherocylinder")
    refuse(alpha != 0.0 ? "--alpha" : "--L", "hexapod, pentagon and spherocylinder");
  if (edge != 0.0 && !platonic) refuse("--edge", "the Platonic solids");
  if (!size.empty() && kind != "box") refuse("--size", "box");
  if ((!objFile.empty() || scale != 1.0) && kind != "obj") refuse(objFile.empty() ? "--scale" : "--obj", "obj");
  if (!libraryName.empty()) refuse("--name", "--shape-file");
}

Shape ShapeOptions::build(Vec3* centerOfMass, Mat3* principalAxes) const {
  if (!shapeFile.empty()) {
    if (!kind.empty())
      throw InputError("<command line>", 0, "--shape", "give either --shape or --shape-file, not both");
    if (libraryName.empty()) throw InputError("<command line>", 0, "--name", "--shape-file needs --name NAME");
    std::ifstream in(shapeFile);
    if (!in) throw InputError(shapeFile, 0, "--shape-file", "no such file or not readable");
    for (ShapeLibraryEntry& e : parseShapeLibraryEntries(in, shapeFile))
      if (e.shape.name == libraryName) {
        if (centerOfMass) *centerOfMass = e.position;
        if (principalAxes) *principalAxes = e.orientation.toRotationMatrix();
        return e.shape;
      }
    return readShapeFromLibrary(shapeFile, libraryName);  // throws, listing the names it has
  }
  if (kind.empty())
    throw InputError("<command line>", 0, "--shape", "a shape is needed: --shape NAME or --shape-file F --name N");
  refuseOptionsOfOtherShapes();
  try {
    Shape s;
    if (kind == "obj") {
      if (objFile.empty()) throw InputError("<command line>", 0, "--obj", "--shape obj needs --obj FILE");
      const double r = radius > 0.0 ? radius : 0.5 * diameter;
      if (!(r > 0.0)) throw InputError("<command line>", 0, "--radius", "an OBJ shape needs --radius R > 0 (or --d)");
      s = readObjShape(objFile, r, scale, "obj");
    } else {
      ShapeSpec spec;
      spec.kind = kind;
      spec.alpha = alpha;
      spec.length = length;
      spec.diameter = diameter;
      spec.radius = radius;
      spec.edge = edge;
      if (size.size() == 3) spec.size = Vec3(size[0], size[1], size[2]);
      s = generateShape(spec);
    }
    const MassProperties mp = moveToPrincipalFrame(s);
    if (centerOfMass) *centerOfMass = mp.centerOfMass;
    if (principalAxes) *principalAxes = mp.principalAxes;
    return s;
  } catch (const ShapeError& e) {
    throw InputError("<command line>", 0,
                     "--" + (e.parameter.empty() || e.parameter == "kind" ? std::string("shape") : e.parameter),
                     e.what());
  }
}

}  // namespace rdem
