#include "geometry/shape_generators.hpp"

#include <cmath>
#include <sstream>

#include "geometry/convex_faces.hpp"

namespace rdem {
namespace {

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

[[noreturn]] void bad(const ShapeSpec& spec, const std::string& parameter, const std::string& msg) {
  throw ShapeError("shape '" + (spec.name.empty() ? spec.kind : spec.name) + "' (" + spec.kind + "): " + msg,
                   parameter);
}

/// The sweeping radius of a spec: d/2, or `radius`; exactly one must be given.
double sweepRadius(const ShapeSpec& spec) {
  if (spec.diameter != 0.0 && spec.radius != 0.0) bad(spec, "radius", "give either d or radius, not both");
  const double r = spec.diameter != 0.0 ? 0.5 * spec.diameter : spec.radius;
  if (!(r > 0.0)) {
    if (spec.diameter != 0.0) bad(spec, "d", "d must be > 0");
    bad(spec, spec.radius != 0.0 ? "radius" : "d",
        spec.radius != 0.0 ? "radius must be > 0" : "needs d > 0 (or radius > 0)");
  }
  return r;
}

/// L from either alpha or L (eq. 4: alpha = (L + d)/d).
double skeletonLength(const ShapeSpec& spec, double radius) {
  if (spec.alpha != 0.0 && spec.length != 0.0) bad(spec, "L", "give either alpha or L, not both");
  if (spec.alpha != 0.0) {
    if (!(spec.alpha >= 1.0)) bad(spec, "alpha", "alpha must be >= 1 (got " + fmt(spec.alpha) + ")");
    return (spec.alpha - 1.0) * 2.0 * radius;
  }
  if (spec.length < 0.0) bad(spec, "L", "L must be >= 0 (got " + fmt(spec.length) + ")");
  if (spec.length == 0.0) bad(spec, "alpha", "needs alpha >= 1 or L >= 0");
  return spec.length;
}

}  // namespace

const std::vector<std::string>& generatorNames() {
  static const std::vector<std::string> names = {"sphere",       "spherocylinder", "hexapod", "pentagon",
                                                 "box",          "tetrahedron",    "cube",    "octahedron",
                                                 "dodecahedron", "icosahedron"};
  return names;
}

Shape makeSphere(double radius, const std::string& name) { return Shape::build(name, radius, {Vec3::Zero()}, {}, {}); }

Shape makeSpherocylinder(double length, double radius, const std::string& name) {
  if (length <= 0.0) return makeSphere(radius, name);
  return Shape::build(name, radius, {Vec3(0, 0, -0.5 * length), Vec3(0, 0, 0.5 * length)}, {{0, 1}}, {});
}

Shape makeHexapod(double armLength, double radius, const std::string& name) {
  if (armLength <= 0.0) return makeSphere(radius, name);  // alpha = 1: the paper's sphere limit
  const double h = 0.5 * armLength;
  // Three orthogonal segments sharing their centre; no vertex at the centre is needed:
  // the segments themselves carry every contact there.
  std::vector<Vec3> v = {Vec3(-h, 0, 0), Vec3(h, 0, 0), Vec3(0, -h, 0), Vec3(0, h, 0), Vec3(0, 0, -h), Vec3(0, 0, h)};
  return Shape::build(name, radius, v, {{0, 1}, {2, 3}, {4, 5}}, {});
}

Shape makePentagon(double circumscribedDiameter, double radius, const std::string& name) {
  if (circumscribedDiameter <= 0.0) return makeSphere(radius, name);
  std::vector<Vec3> v;
  std::vector<int> loop;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * kPi * k / 5.0;
    v.emplace_back(0.5 * circumscribedDiameter * std::cos(a), 0.5 * circumscribedDiameter * std::sin(a), 0.0);
    loop.push_back(k);
  }
  return Shape::build(name, radius, v, {}, {loop});
}

Shape makeBox(const Vec3& coreSize, double radius, const std::string& name) {
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k)
    v.emplace_back((k & 1 ? 0.5 : -0.5) * coreSize.x(), (k & 2 ? 0.5 : -0.5) * coreSize.y(),
                   (k & 4 ? 0.5 : -0.5) * coreSize.z());
  return Shape::build(name, radius, v, {}, convexHullFaces(v));
}

Shape makePlatonic(const std::string& kind, double edge, double radius) {
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Vec3> v;
  double unitEdge = 0.0;  // edge length of the unscaled vertex set below
  if (kind == "tetrahedron") {
    v = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
    unitEdge = 2.0 * std::sqrt(2.0);
  } else if (kind == "cube") {
    for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    unitEdge = 2.0;
  } else if (kind == "octahedron") {
    v = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
    unitEdge = std::sqrt(2.0);
  } else if (kind == "icosahedron") {
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        v.emplace_back(0, s1, s2 * phi);
        v.emplace_back(s1, s2 * phi, 0);
        v.emplace_back(s2 * phi, 0, s1);
      }
    unitEdge = 2.0;
  } else if (kind == "dodecahedron") {
    for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        v.emplace_back(0, s1 / phi, s2 * phi);
        v.emplace_back(s1 / phi, s2 * phi, 0);
        v.emplace_back(s2 * phi, 0, s1 / phi);
      }
    unitEdge = 2.0 / phi;
  } else {
    throw ShapeError("unknown Platonic solid '" + kind + "'");
  }
  for (Vec3& p : v) p *= edge / unitEdge;
  return Shape::build(kind, radius, v, {}, convexHullFaces(v));
}

Shape generateShape(const ShapeSpec& spec) {
  const std::string name = spec.name.empty() ? spec.kind : spec.name;
  const std::string& k = spec.kind;
  if (k == "sphere") {
    Shape s = makeSphere(sweepRadius(spec), name);
    return s;
  }
  if (k == "spherocylinder" || k == "hexapod" || k == "pentagon") {
    const double r = sweepRadius(spec);
    const double length = skeletonLength(spec, r);
    if (k == "spherocylinder") return makeSpherocylinder(length, r, name);
    if (k == "hexapod") return makeHexapod(length, r, name);
    return makePentagon(length, r, name);
  }
  if (k == "box") {
    if (!(spec.size.minCoeff() > 0.0)) bad(spec, "size", "size must be three lengths > 0");
    return makeBox(spec.size, sweepRadius(spec), name);
  }
  if (k == "tetrahedron" || k == "cube" || k == "octahedron" || k == "dodecahedron" || k == "icosahedron") {
    if (!(spec.edge > 0.0)) bad(spec, "edge", "edge must be > 0");
    Shape s = makePlatonic(k, spec.edge, sweepRadius(spec));
    s.name = name;
    return s;
  }
  std::string known;
  for (const auto& n : generatorNames()) known += (known.empty() ? "" : ", ") + n;
  bad(spec, "kind", "unknown shape name '" + k + "' (known: " + known + ", or an OBJ/.shp file)");
}

}  // namespace rdem
