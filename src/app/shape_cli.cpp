#include "app/shape_cli.hpp"

namespace rdem {

void addShapeOptions(CLI::App& c, ShapeOptions& o, bool withAlpha) {
  std::string names;
  for (const auto& n : generatorNames()) names += (names.empty() ? "" : ", ") + n;
  c.add_option("--shape", o.kind, "shape generator: " + names + ", or obj (with --obj)");
  if (withAlpha) c.add_option("--alpha", o.alpha, "aspect ratio (L+d)/d >= 1 (hexapod, pentagon, spherocylinder)");
  c.add_option("--L", o.length, "skeleton length L (alternative to --alpha)");
  c.add_option("--d", o.diameter, "diameter d = 2R of the sweeping sphere");
  c.add_option("--radius", o.radius, "rounding radius R (box, Platonic, obj; alternative to --d)");
  c.add_option("--edge", o.edge, "core edge length (Platonic solids)");
  c.add_option("--size", o.size, "core sides a b c (box)")->expected(3);
  c.add_option("--obj", o.objFile, "OBJ polyhedron file (with --shape obj)");
  c.add_option("--scale", o.scale, "scale factor of the OBJ coordinates");
  c.add_option("--shape-file", o.shapeFile, "Rockable shape library (.shp)");
  c.add_option("--name", o.libraryName, "name of the shape in the --shape-file library");
}

}  // namespace rdem
