// Rockable .shp shape libraries: round trips, hand-written Rockable blocks (after the files in
// richefeu/rockable's examples and tests), and one test per kind of malformed input, each
// checking the file, line and key the error names.
#include <gtest/gtest.h>

#include "support/scratch_directory.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"
#include "io/input_error.hpp"
#include "io/rockable/shp_format.hpp"

using namespace rdem;
namespace fs = std::filesystem;

namespace {

class ShpFormat : public support::ScratchDirectoryTest {
 protected:
  std::string write(const std::string& text, const std::string& name = "lib.shp") const {
    return ScratchDirectoryTest::write(text, name);
  }

  /// Reading `text` must fail with an InputError naming this file, line and key.
  void expectError(const std::string& text, int line, const std::string& key) const {
    const std::string path = write(text);
    try {
      readShapeLibrary(path);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      const std::string what = e.what();
      EXPECT_NE(what.find(path + (line > 0 ? ":" + std::to_string(line) : std::string(":"))), std::string::npos)
          << what;
      EXPECT_NE(what.find("key '" + key + "'"), std::string::npos) << what;
    }
  }
};

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// A valid square plate; line k of the file is plate()[k - 1].
std::vector<std::string> plate() {
  return {"<",     "name plate", "radius 0.1", "preCompDone y", "volume 1", "I/m 1 1 1", "nv 4",      "0 0 0",
          "1 0 0", "1 1 0",      "0 1 0",      "ne 1",          "0 2",      "nf 1",      "4 0 1 2 3", ">"};
}
std::vector<std::string> replaced(std::vector<std::string> lines, int line, const std::string& text) {
  lines.at(line - 1) = text;
  return lines;
}
std::vector<std::string> erased(std::vector<std::string> lines, int first, int last) {
  lines.erase(lines.begin() + first - 1, lines.begin() + last);
  return lines;
}

// Non-trivial doubles everywhere: a rotation by an irrational angle and made-up mass data
// whose decimal forms are not short, so that a round trip that loses a digit shows.
Shape withMassData(Shape s) {
  s.transform(Vec3(0.1, -0.2, 0.3), Eigen::AngleAxisd(1.0 / 3.0, Vec3(1, 2, 3).normalized()).toRotationMatrix());
  s.volume = std::sqrt(2.0) / 3.0;
  s.inertiaPerMass = Vec3(1.0 / 7.0, std::exp(-1.0), kPi / 3.0);
  return s;
}

void expectSameShape(const Shape& a, const Shape& b) {
  EXPECT_EQ(a.name, b.name);
  // The writer prints the shortest decimal that reads back to the same double, so the
  // round trip is exact: equality, no tolerance.
  EXPECT_EQ(a.radius, b.radius);
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  for (int v = 0; v < a.vertexCount(); ++v) EXPECT_EQ(a.vertices[v], b.vertices[v]) << "vertex " << v;
  EXPECT_EQ(a.edges, b.edges);
  ASSERT_EQ(a.faceCount(), b.faceCount());
  for (int f = 0; f < a.faceCount(); ++f) EXPECT_EQ(a.faces[f].loop, b.faces[f].loop);
  EXPECT_EQ(a.solid, b.solid);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.inertiaPerMass, b.inertiaPerMass);
}

std::vector<Shape> generatorShapes() {
  return {makeHexapod(2.0, 0.5),
          makePentagon(3.0, 0.5),
          makeBox(Vec3(1, 2, 3), 0.2),
          makePlatonic("icosahedron", 1.0, 0.1),
          makeSphere(0.3),
          makeSpherocylinder(1.0, 0.25)};
}

}  // namespace

TEST_F(ShpFormat, RoundTripKeepsTopologyVerticesAndMassDataExactly) {
  std::vector<Shape> shapes;
  for (const Shape& s : generatorShapes()) shapes.push_back(withMassData(s));
  const std::string path = (dir_ / "round.shp").string();
  writeShapeLibrary(path, shapes);
  const std::vector<Shape> back = readShapeLibrary(path);
  ASSERT_EQ(back.size(), shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) {
    SCOPED_TRACE(shapes[i].name);
    expectSameShape(shapes[i], back[i]);
  }
}

TEST_F(ShpFormat, RoundTripOfShapesInTheirPrincipalFrame) {
  std::vector<Shape> shapes = generatorShapes();
  for (Shape& s : shapes) moveToPrincipalFrame(s);
  const std::string path = (dir_ / "principal.shp").string();
  writeShapeLibrary(path, shapes);
  const std::vector<ShapeLibraryEntry> back = [&] {
    std::ifstream in(path);
    return parseShapeLibraryEntries(in, path);
  }();
  ASSERT_EQ(back.size(), shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) {
    SCOPED_TRACE(shapes[i].name);
    EXPECT_TRUE(back[i].massPrecomputed);  // written with preCompDone y
    expectSameShape(shapes[i], back[i].shape);
  }
}

TEST_F(ShpFormat, SurfacesAreMarkedIsSurfaceAndSolidsAreNot) {
  const std::string path = (dir_ / "s.shp").string();
  writeShapeLibrary(path, {withMassData(makePentagon(3.0, 0.5)), withMassData(makeBox(Vec3(1, 2, 3), 0.2))});
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t box = text.find("name box");
  ASSERT_NE(box, std::string::npos);
  EXPECT_NE(text.find("isSurface"), std::string::npos);
  EXPECT_LT(text.find("isSurface"), box);                     // in the pentagon's block
  EXPECT_EQ(text.find("isSurface", box), std::string::npos);  // not in the box's
}

TEST_F(ShpFormat, ReadsAHandWrittenRockableBlockWithPrecomputedMass) {
  // The prism of rockable's test/input/2_prismes_gravity, with comments and values split
  // over lines and a rotated `orientation` (Rockable's order: w x y z).
  const std::string path = write(
      "# a prism\r\n"
      "<\n"
      "name Prisme\n"
      "radius 0.06546536707079771\n"
      "preCompDone y\n"
      "nv 6\n"
      "0.21393749345122037 -0.12351686943381589 0.26186146828319085\n"
      "0.0 0.24703373886763175 0.26186146828319085\n"
      "-0.21393749345122037 -0.12351686943381589 0.26186146828319085\n"
      "0.21393749345122037 -0.12351686943381589 -0.26186146828319085\n"
      "0.0 0.24703373886763175 -0.26186146828319085\n"
      "-0.21393749345122037 -0.12351686943381589 -0.26186146828319085\n"
      "ne 9\n0 1\n2 1\n2 0\n3 4\n4 5\n5 3\n0 3\n1 4\n2 5\n"
      "nf 5\n3 0 1 2 \n3 3 4 5 \n4 0 2 5 3 \n4 0 1 4 3 \n4 1 2 5 4 \n"
      "obb.extent 0.32732683535398854 0.28347335475692037 0.32732683535398854\n"
      "obb.e1 1.0 0.0 0.0\nobb.e2 0.0 1.0 0.0\nobb.e3 0.0 0.0 1.0\nobb.center 0.0 0.09449111825230676 0.0\n"
      "OBBtreeLevel 0 MCnstep 10000 fibObbOption 0\n"
      "position 1 2 3\n"
      "orientation 0.7071067811865476 0 0\n 0.7071067811865476  # 90 degrees about z\n"
      "volume\n0.1214885806101087\n"
      "I/m 0.05357142857142856 0.05357142857142856 0.035714285714285705\n"
      ">\n");
  std::ifstream in(path);
  const auto entries = parseShapeLibraryEntries(in, path);
  ASSERT_EQ(entries.size(), 1u);
  const ShapeLibraryEntry& e = entries[0];
  EXPECT_EQ(e.line, 2);
  EXPECT_TRUE(e.massPrecomputed);
  EXPECT_EQ(e.shape.name, "Prisme");
  EXPECT_EQ(e.shape.radius, 0.06546536707079771);
  EXPECT_EQ(e.shape.vertexCount(), 6);
  EXPECT_EQ(e.shape.edgeCount(), 9);
  EXPECT_EQ(e.shape.faceCount(), 5);
  EXPECT_TRUE(e.shape.solid);  // closed, no isSurface
  EXPECT_EQ(e.shape.vertices[1], Vec3(0.0, 0.24703373886763175, 0.26186146828319085));
  EXPECT_EQ(e.shape.volume, 0.1214885806101087);  // trusted as is
  EXPECT_EQ(e.shape.inertiaPerMass, Vec3(0.05357142857142856, 0.05357142857142856, 0.035714285714285705));
  EXPECT_EQ(e.position, Vec3(1, 2, 3));
  // w first: the quaternion turns x into y (a z-rotation by 90 degrees).
  EXPECT_NEAR((e.orientation * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-15);
}

TEST_F(ShpFormat, ReadsRockableHelloWorldPlanAndSphere) {
  const std::string path = write(
      "<\nname Plan\nradius 0.05\npreCompDone y\nnv 4\n2 0 0.5\n2 0 -0.5\n-2 0 -0.5\n-2 0 0.5\n"
      "ne 4\n0 1\n1 2\n2 3\n3 0\nnf 1\n4 0 1 2 3\nobb.extent 2.05 0.05 0.55\nobb.e1 1 0 0\nobb.e2 0 1 0\n"
      "obb.e3 0 0 1\nobb.center 0 0 0\nvolume 1\nI/m 1 1 1\n>\n\n"
      "<\nname Sphere\nradius 0.08\npreCompDone y\nnv 1\n0 0 0\nne 0\nnf 0\nobb.extent 0.08 0.08 0.08\n"
      "volume 0.002144660584851\nI/m 0.00256 0.00256 0.00256\n>\n");
  const std::vector<Shape> shapes = readShapeLibrary(path);
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_EQ(shapes[0].faceCount(), 1);
  EXPECT_EQ(shapes[0].edgeCount(), 4);
  EXPECT_FALSE(shapes[0].solid);  // one face closes nothing
  EXPECT_EQ(shapes[1].vertexCount(), 1);
  EXPECT_EQ(readShapeFromLibrary(path, "Sphere").radius, 0.08);
  try {
    readShapeFromLibrary(path, "Rice");
    ADD_FAILURE() << "no error for a missing name";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "name");
    EXPECT_NE(std::string(e.what()).find("Plan, Sphere"), std::string::npos) << e.what();
  }
}

TEST_F(ShpFormat, PrecompDoneNComputesMassPropertiesAndThePrincipalFrame) {
  // "Rice" of rockable's examples/helloworld: a spherocylinder along y, L = 0.32, R = 0.08.
  const std::string path = write(
      "<\nname Rice\nradius 0.08\npreCompDone n\nnv 3\n0 -0.16 0\n0 0 0\n0 0.16 0\nne 2\n0 1\n1 2\nnf 0\n"
      "volume 0.008578642339403\nI/m 0.00493333 0.00493333 0.0032\n>\n");
  std::ifstream in(path);
  const auto entries = parseShapeLibraryEntries(in, path);
  ASSERT_EQ(entries.size(), 1u);
  const ShapeLibraryEntry& e = entries[0];
  EXPECT_FALSE(e.massPrecomputed);
  const double R = 0.08, L = 0.32;
  const double cylinder = kPi * R * R * L, ball = 4.0 / 3.0 * kPi * R * R * R;
  // Closed forms: cylinder plus two hemispheres (centroid 3R/8 from their flat face,
  // moment 83/320 m R^2 about a transverse axis through it).
  const double axial = (cylinder * R * R / 2 + ball * 2 * R * R / 5) / (cylinder + ball);
  const double arm = L / 2 + 3 * R / 8;
  const double transverse =
      (cylinder * (R * R / 4 + L * L / 12) + ball * (83.0 / 320.0 * R * R + arm * arm)) / (cylinder + ball);
  // computeMassProperties' default target is 1e-9 relative; 1e-7 leaves room for its error
  // estimate being an estimate.
  EXPECT_NEAR(e.shape.volume, cylinder + ball, 1e-7 * (cylinder + ball));
  EXPECT_NEAR(e.shape.inertiaPerMass.x(), axial, 1e-7 * transverse);
  EXPECT_NEAR(e.shape.inertiaPerMass.y(), transverse, 1e-7 * transverse);
  EXPECT_NEAR(e.shape.inertiaPerMass.z(), transverse, 1e-7 * transverse);
  // Smallest moment first: the axis is now x, and the file's centre is the centre of mass.
  // The frame comes from the same computation, so it carries the same relative error.
  const double frameTolerance = 1e-7 * L;
  EXPECT_NEAR(std::abs(e.shape.vertices[0].x()), L / 2, frameTolerance);
  EXPECT_NEAR(e.shape.vertices[0].tail<2>().norm(), 0.0, frameTolerance);
  EXPECT_NEAR(e.position.norm(), 0.0, frameTolerance);
}

TEST_F(ShpFormat, ValidPlateReads) {
  // The base of the malformed cases below must itself be valid.
  const auto shapes = readShapeLibrary(write(join(plate())));
  ASSERT_EQ(shapes.size(), 1u);
  EXPECT_EQ(shapes[0].edgeCount(), 5);  // the diagonal plus the face's 4 sides
}

TEST_F(ShpFormat, UnknownKeyword) { expectError(join(replaced(plate(), 5, "volum 1")), 5, "volum"); }
TEST_F(ShpFormat, TokenOutsideABlock) { expectError("hello\n" + join(plate()), 1, "hello"); }
TEST_F(ShpFormat, MissingValueBeforeTheNextKeyword) { expectError(join(replaced(plate(), 3, "radius")), 3, "radius"); }
TEST_F(ShpFormat, MissingNameBeforeEndOfBlock) {
  auto lines = erased(plate(), 2, 2);
  lines.insert(lines.end() - 1, "name");
  expectError(join(lines), 15, "name");
}
TEST_F(ShpFormat, NonNumericValue) { expectError(join(replaced(plate(), 9, "1 x 0")), 9, "nv"); }
TEST_F(ShpFormat, NotFiniteValue) { expectError(join(replaced(plate(), 3, "radius nan")), 3, "radius"); }
TEST_F(ShpFormat, NegativeCount) { expectError(join(replaced(plate(), 12, "ne -1")), 12, "ne"); }
TEST_F(ShpFormat, FractionalCount) { expectError(join(replaced(plate(), 7, "nv 4.0")), 7, "nv"); }
TEST_F(ShpFormat, EdgeVertexIdOutOfRange) { expectError(join(replaced(plate(), 13, "0 4")), 13, "ne"); }
TEST_F(ShpFormat, FaceVertexIdOutOfRange) { expectError(join(replaced(plate(), 15, "4 0 1 2 9")), 15, "nf"); }
TEST_F(ShpFormat, FaceWithTwoVertices) { expectError(join(replaced(plate(), 15, "2 0 1")), 15, "nf"); }
TEST_F(ShpFormat, TruncatedInTheVertexList) { expectError(join(erased(plate(), 10, 16)), 7, "nv"); }
TEST_F(ShpFormat, TruncatedBeforeTheClosingBracket) { expectError(join(erased(plate(), 16, 16)), 1, ">"); }
TEST_F(ShpFormat, MissingClosingBracketBeforeTheNextBlock) {
  auto lines = erased(plate(), 16, 16);
  for (auto l : replaced(plate(), 2, "name other")) lines.push_back(l);
  expectError(join(lines), 1, ">");
}
TEST_F(ShpFormat, ZeroRadius) { expectError(join(replaced(plate(), 3, "radius 0")), 3, "radius"); }
TEST_F(ShpFormat, NegativeRadius) { expectError(join(replaced(plate(), 3, "radius -0.1")), 3, "radius"); }
TEST_F(ShpFormat, BlockWithoutName) { expectError(join(erased(plate(), 2, 2)), 1, "name"); }
TEST_F(ShpFormat, BlockWithoutRadius) { expectError(join(erased(plate(), 3, 3)), 1, "radius"); }
TEST_F(ShpFormat, BlockWithoutVertices) { expectError(join(erased(plate(), 7, 15)), 1, "nv"); }
TEST_F(ShpFormat, BlockWithZeroVertices) { expectError(join(replaced(erased(plate(), 8, 15), 7, "nv 0")), 7, "nv"); }
TEST_F(ShpFormat, DuplicateNames) { expectError(join(plate()) + join(plate()), 18, "name"); }
TEST_F(ShpFormat, KeywordGivenTwice) {
  auto lines = plate();
  lines.insert(lines.begin() + 4, "radius 0.2");
  expectError(join(lines), 5, "radius");
}
TEST_F(ShpFormat, BadPrecompDoneValue) { expectError(join(replaced(plate(), 4, "preCompDone yes")), 4, "preCompDone"); }
TEST_F(ShpFormat, PrecompDoneWithoutVolume) { expectError(join(erased(plate(), 5, 5)), 1, "volume"); }
TEST_F(ShpFormat, PrecompDoneWithNonPositiveVolume) {
  expectError(join(replaced(plate(), 5, "volume 0")), 5, "volume");
}
TEST_F(ShpFormat, ZeroLengthEdge) {
  // Vertex 1 on vertex 0: edge "0 1" (line 13) has zero length.
  expectError(join(replaced(replaced(plate(), 9, "0 0 0"), 13, "0 1")), 13, "ne");
}
TEST_F(ShpFormat, NonPlanarFace) {
  auto lines = replaced(plate(), 10, "1 1 0.5");
  lines.insert(lines.begin() + 14, "3 0 1 3");  // a good face first: the bad one is on line 16
  lines[13] = "nf 2";
  expectError(join(lines), 16, "nf");
}
TEST_F(ShpFormat, EmptyFile) { expectError("# nothing here\n", 0, "<"); }

TEST_F(ShpFormat, MissingFile) {
  const std::string path = (dir_ / "absent.shp").string();
  try {
    readShapeLibrary(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
  }
}

TEST_F(ShpFormat, WritingIsAtomicAndRefusesShapesWithoutMassData) {
  const std::string path = (dir_ / "lib.shp").string();
  writeShapeLibrary(path, {withMassData(makeSphere(0.5))});
  writeShapeLibrary(path, {withMassData(makeSphere(0.25))});  // replaces it
  EXPECT_EQ(readShapeLibrary(path).at(0).radius, 0.25);
  int files = 0;
  for ([[maybe_unused]] const auto& f : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1);  // no temporary left behind

  EXPECT_THROW(writeShapeLibrary(path, {makeSphere(0.5)}), InputError);  // volume 0
  Shape spaced = withMassData(makeSphere(0.5));
  spaced.name = "two words";
  EXPECT_THROW(writeShapeLibrary(path, {spaced}), InputError);
  EXPECT_THROW(writeShapeLibrary(path, {withMassData(makeSphere(0.5)), withMassData(makeSphere(0.6))}), InputError);
  EXPECT_EQ(readShapeLibrary(path).at(0).radius, 0.25);  // failed writes left the file alone
  EXPECT_THROW(writeShapeLibrary((dir_ / "no" / "such" / "dir.shp").string(), {withMassData(makeSphere(0.5))}),
               InputError);
}
