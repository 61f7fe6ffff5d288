// rdem.Shape: a grain's R-shape in its principal frame (skeleton vertices, edges, faces and
// the sweeping radius R) with its mass properties per unit density; made by the generators
// of geometry/shape_generators.hpp through the same ShapeSpec as a case's [[shape]] table.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "geometry/rshape_mesh.hpp"
#include "io/rockable/shp_format.hpp"
#include "io/shape_input.hpp"

namespace py = pybind11;

namespace rdem::python {
namespace {

py::array_t<double> vectorRows(const std::vector<Vec3>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto rows = out.mutable_unchecked<2>();
  for (size_t k = 0; k < v.size(); ++k)
    for (int a = 0; a < 3; ++a) rows(k, a) = v[k][a];
  return out;
}

py::array_t<int> edgeRows(const Shape& s) {
  py::array_t<int> out({static_cast<py::ssize_t>(s.edges.size()), py::ssize_t{2}});
  auto rows = out.mutable_unchecked<2>();
  for (size_t k = 0; k < s.edges.size(); ++k)
    for (int a = 0; a < 2; ++a) rows(k, a) = s.edges[k][a];
  return out;
}

Shape makeShape(const std::string& kind, const std::string& name, double alpha, double length, double d, double radius,
                double edge, const std::array<double, 3>& size, const std::string& file, double scale) {
  ShapeSpec spec;
  spec.kind = kind;
  spec.name = name.empty() ? kind : name;
  spec.alpha = alpha;
  spec.length = length;
  spec.diameter = d;
  spec.radius = radius;
  spec.edge = edge;
  spec.size = Vec3(size[0], size[1], size[2]);
  spec.file = file;
  spec.scale = scale;
  return makePreparedShape(spec);
}

/// The triangulated surface of geometry/rshape_mesh.hpp as (points (n, 3), triangles (m, 3)).
py::tuple surface(const Shape& s, int resolution) {
  if (resolution < kMinimumMeshResolution || resolution > kMaximumMeshResolution)
    throw py::value_error("surface: resolution must be in [" + std::to_string(kMinimumMeshResolution) + ", " +
                          std::to_string(kMaximumMeshResolution) + "], not " + std::to_string(resolution));
  const RShapeMesh mesh = meshRShape(s, resolution);
  py::array_t<int> triangles({static_cast<py::ssize_t>(mesh.surface.triangles.size()), py::ssize_t{3}});
  auto rows = triangles.mutable_unchecked<2>();
  for (size_t k = 0; k < mesh.surface.triangles.size(); ++k)
    for (int a = 0; a < 3; ++a) rows(k, a) = mesh.surface.triangles[k][a];
  return py::make_tuple(vectorRows(mesh.surface.points), triangles);
}

}  // namespace

void bindShapes(py::module_& m) {
  py::class_<Shape>(m, "Shape", "An R-shape in its principal frame (made by rdem.shapes)")
      .def_readonly("name", &Shape::name)
      .def_readonly("radius", &Shape::radius, "the sweeping radius R")
      .def_readonly("volume", &Shape::volume)
      .def_readonly("bounding_radius", &Shape::boundingRadius, "the largest distance of its surface from its centre")
      .def_property_readonly(
          "inertia_per_mass",
          [](const Shape& s) {
            return std::array<double, 3>{s.inertiaPerMass.x(), s.inertiaPerMass.y(), s.inertiaPerMass.z()};
          },
          "principal moments of inertia over the mass")
      .def_property_readonly(
          "vertices", [](const Shape& s) { return vectorRows(s.vertices); }, "skeleton vertices (n, 3), a copy")
      .def_property_readonly("edges", &edgeRows, "skeleton edges (n, 2) as vertex indices, a copy")
      .def_property_readonly(
          "faces",
          [](const Shape& s) {
            std::vector<std::vector<int>> loops;
            for (const Face& f : s.faces) loops.push_back(f.loop);
            return loops;
          },
          "skeleton faces, each a list of vertex indices (counter-clockwise seen from outside)")
      .def("surface", &surface, py::arg("resolution") = kDefaultMeshResolution,
           "the triangulated surface (points (n, 3), triangles (m, 3) counter-clockwise from outside) in the "
           "shape's frame: a sphere per vertex, a cylinder per edge, a slab per face, `resolution` segments "
           "around (the mesh of VTK output)")
      .def("__repr__", [](const Shape& s) {
        return "<rdem.Shape '" + s.name + "': " + std::to_string(s.vertexCount()) + " vertices, " +
               std::to_string(s.edgeCount()) + " edges, " + std::to_string(s.faceCount()) +
               " faces, R = " + std::to_string(s.radius) + ">";
      });
  m.def("make_shape", &makeShape, py::arg("kind"), py::kw_only(), py::arg("name") = "", py::arg("alpha") = 0.0,
        py::arg("L") = 0.0, py::arg("d") = 0.0, py::arg("radius") = 0.0, py::arg("edge") = 0.0,
        py::arg("size") = std::array<double, 3>{0.0, 0.0, 0.0}, py::arg("file") = "", py::arg("scale") = 1.0,
        "A shape as a case's [[shape]] table describes it (same keys); see rdem.shapes");
  m.def("read_shape_library", &readShapeFromLibrary, py::arg("file"), py::arg("name"),
        "the shape called `name` in a Rockable shape library (.shp)");
  m.def("generator_names", &generatorNames, "the shape kinds rdem generates");
}

}  // namespace rdem::python
