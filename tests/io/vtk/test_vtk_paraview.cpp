// The VTK frames read by a real ParaView: a small packing (hexapods, spheres and pentagonal
// plates falling on a wall inside a pressure sphere) writes its frames; the test writes what
// the Simulation says they hold (numbers of points and cells, bounds, the range of every
// field, the frames' times) to a JSON file, and tools/check_vtk.py, run by pvpython, opens
// the .pvd series with ParaView's readers, compares, and renders a PNG. pvpython missing is
// a failure, not a skip: `make test` installs Debian's paraview.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "app/pvpython.hpp"
#include "io/shape_input.hpp"
#include "io/vtk/vtk_frame_writer.hpp"
#include "simulation/setup.hpp"
#include "support/scratch_directory.hpp"

using namespace rdem;
using nlohmann::json;

namespace {

/// Float32 rounding of a double: |float(x) - x| <= 2^-24 |x| (round to nearest), and the
/// rounding is monotone, so the range of the rounded values is the rounded range.
const double kFloat32Rounding = std::ldexp(1.0, -24);

CaseDescription smallPacking() {
  CaseDescription c;
  const auto shape = [](const char* kind, double alpha, double d) {
    ShapeSpec spec;
    spec.kind = kind;
    spec.alpha = alpha;
    spec.diameter = d;
    return makePreparedShape(spec);
  };
  c.shapes = {shape("hexapod", 1.5, 0.4), shape("sphere", 1.0, 0.4), shape("pentagon", 3.0, 0.2)};
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.3;
  law.tangentialStiffness = 2e3;
  law.friction = 0.4;
  c.law = law;
  c.gravity = Vec3(0, 0, -9.81);
  c.seed = 3;
  for (const auto& [shape, count] : {std::pair{0, 10}, {1, 10}, {2, 4}}) {
    RandomInsertion in;
    in.shape = shape;
    in.count = count;
    in.region.boxMin = Vec3(-1.0, -1.0, -0.95);
    in.region.boxMax = Vec3(1.0, 1.0, 0.6);
    in.maxSpeed = 0.5;
    in.maxAngularSpeed = 2.0;
    c.insertions.push_back(in);
  }
  c.boundaries.push_back(Wall{Vec3(0, 0, -1), Vec3::UnitZ(), Vec3::Zero()});
  PressureSphere sphere;
  sphere.radius = 1.9;
  sphere.mass = 1.0;
  sphere.pressure = 0.05;
  sphere.terminalSpeed = 1.0;
  c.boundaries.push_back(sphere);
  return c;
}

/// Component-wise ranges of a field, as [[min, max], ...].
struct Ranges {
  std::vector<std::pair<double, double>> r;
  explicit Ranges(int components)
      : r(components, {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {}
  void add(int c, double v) {
    r[c].first = std::min(r[c].first, v);
    r[c].second = std::max(r[c].second, v);
  }
  void add(const Vec3& v) {
    for (int c = 0; c < 3; ++c) add(c, v[c]);
  }
  json toJson() const {
    json out = json::array();
    for (const auto& [lo, hi] : r) out.push_back({lo, hi});
    return out;
  }
};

json grainsFrame(const Simulation& sim, const std::vector<RShapeMesh>& meshes) {
  const GrainSet& g = sim.grains();
  std::vector<int> contacts(g.size(), 0);
  for (const Contact& c : sim.grainContacts().contacts()) ++contacts[c.i], ++contacts[c.j];
  long points = 0, cells = 0;
  Ranges bounds(3), id(1), shape(1), velocity(3), speed(1), spin(3), contactCount(1);
  for (int k = 0; k < g.size(); ++k) {
    const TriangleMesh& m = meshes[g.shape[k]].surface;
    points += static_cast<long>(m.points.size());
    cells += static_cast<long>(m.triangles.size());
    const Mat3 rotation = g.orientation[k].toRotationMatrix();
    for (const Vec3& p : m.points) bounds.add(g.position[k] + rotation * p);
    id.add(0, k);
    shape.add(0, g.shape[k]);
    velocity.add(g.velocity[k]);
    speed.add(0, g.velocity[k].norm());
    spin.add(g.angularVelocity[k]);
    contactCount.add(0, contacts[k]);
  }
  json b = json::array();
  for (const auto& [lo, hi] : bounds.r) b.push_back(lo), b.push_back(hi);
  return {{"time", sim.time()},
          {"points", points},
          {"cells", cells},
          {"cell_size", 3},
          {"bounds", b},
          {"point_ranges",
           {{"grain_id", id.toJson()},
            {"shape_id", shape.toJson()},
            {"velocity", velocity.toJson()},
            {"speed", speed.toJson()},
            {"angular_velocity", spin.toJson()},
            {"contacts", contactCount.toJson()}}}};
}

json contactsFrame(const Simulation& sim) {
  Ranges fn(1), ft(1), overlap(1), type(1), gi(1), gj(1), boundary(1);
  long points = 0, cells = 0;
  for (const Contact& c : sim.grainContacts().contacts()) {
    points += 3, ++cells;
    fn.add(0, c.normalForce), ft.add(0, c.tangentialForce.norm()), overlap.add(0, c.geometry.overlap);
    type.add(0, static_cast<int>(c.geometry.type)), gi.add(0, c.i), gj.add(0, c.j), boundary.add(0, -1);
  }
  for (const Contact& c : sim.boundaryContacts().contacts()) {
    points += 2, ++cells;
    fn.add(0, c.normalForce), ft.add(0, c.tangentialForce.norm()), overlap.add(0, c.geometry.overlap);
    type.add(0, static_cast<int>(c.geometry.type)), gi.add(0, c.i), gj.add(0, -1), boundary.add(0, c.j);
  }
  return {{"time", sim.time()},
          {"points", points},
          {"cells", cells},
          {"cell_ranges",
           {{"normal_force", fn.toJson()},
            {"tangential_force", ft.toJson()},
            {"overlap", overlap.toJson()},
            {"type", type.toJson()},
            {"grain_i", gi.toJson()},
            {"grain_j", gj.toJson()},
            {"boundary", boundary.toJson()}}}};
}

json boundaryFrame(const Simulation& sim, int sphereResolution) {
  // Two triangles per wall patch; the UV sphere: n segments, n/2 bands, n (bands - 1) + 2
  // points and 2 n (bands - 1) triangles.
  const long walls = static_cast<long>(boundariesOfType<Wall>(sim.boundaries()).size());
  const long n = sphereResolution, bands = n / 2;
  Ranges id(1);
  for (long w = 0; w < walls; ++w) id.add(0, w);
  id.add(0, sim.pressureSphereId());
  return {{"time", sim.time()},
          {"points", 4 * walls + n * (bands - 1) + 2},
          {"cells", 2 * walls + 2 * n * (bands - 1)},
          {"cell_size", 3},
          {"cell_ranges", {{"boundary", id.toJson()}}}};
}

class VtkParaView : public support::ScratchDirectoryTest {};

TEST_F(VtkParaView, ParaViewReadsTheCountsFieldsAndTimesTheSimulationWrote) {
  const std::optional<std::string> pvpython = pvpythonCommand();
  ASSERT_TRUE(pvpython.has_value()) << "pvpython is not installed (Debian package paraview; make test installs it)";

  Simulation sim;
  setUpSimulation(smallPacking(), sim);
  sim.initialize();
  const int resolution = 8;
  const long every = 1000, steps = 4000;
  const std::string zlibDir = (dir_ / "zlib").string(), rawDir = (dir_ / "raw").string();
  VtkFrameWriter zlib(zlibDir, sim, every, resolution, VtkCompression::ZLib);
  VtkFrameWriter raw(rawDir, sim, every, resolution, VtkCompression::None);
  json grains = json::array(), contacts = json::array(), boundary = json::array();
  for (long n = 0; n <= steps; ++n) {
    if (n > 0) sim.step();
    const int before = zlib.framesWritten();
    zlib.writeIfDue(sim);
    raw.writeIfDue(sim);
    if (zlib.framesWritten() == before) continue;
    grains.push_back(grainsFrame(sim, zlib.meshes()));
    contacts.push_back(contactsFrame(sim));
    boundary.push_back(boundaryFrame(sim, 4 * resolution));
  }
  ASSERT_EQ(grains.size(), size_t(steps / every + 1));
  // The check means something only if the last frame has both kinds of contact.
  ASSERT_GT(sim.grainContacts().size(), 0u);
  ASSERT_GT(sim.boundaryContacts().size(), 0u);

  for (const std::string& directory : {zlibDir, rawDir}) {
    SCOPED_TRACE(directory);
    const json expected = {{"directory", directory},
                           {"png", directory + "/check.png"},
                           {"relative_tolerance", kFloat32Rounding},
                           {"series", {{"grains", grains}, {"contacts", contacts}, {"boundary", boundary}}}};
    const std::string expectedPath = directory + "/expected.json", log = directory + "/check.log";
    std::ofstream(expectedPath) << expected.dump(1);
    const std::string command = *pvpython + " " + shellQuoted(std::string(RDEM_SOURCE_DIR) + "/tools/check_vtk.py") +
                                " " + shellQuoted(expectedPath) + " > " + shellQuoted(log) + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(status, 0) << command << "\n" << output;
    EXPECT_NE(output.find("check_vtk: 0 failure(s)"), std::string::npos) << output;
    EXPECT_TRUE(std::filesystem::exists(directory + "/check.png"));
  }
}

}  // namespace
