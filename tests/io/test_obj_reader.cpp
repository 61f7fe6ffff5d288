// OBJ meshes as R-shape skeletons: the examples, the index forms, welding, merging of
// coplanar faces (a triangulated cube must come out as a cube), and errors naming the line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "io/input_error.hpp"
#include "io/obj_reader.hpp"
#include "io/shape_input.hpp"
#include "support/scratch_directory.hpp"

using namespace rdem;
namespace fs = std::filesystem;

namespace {

const std::string kExamples = std::string(RDEM_SOURCE_DIR) + "/examples/shapes/";

class ObjReader : public support::ScratchDirectoryTest {
 protected:
  std::string write(const std::string& text, const std::string& name = "mesh.obj") const {
    return ScratchDirectoryTest::write(text, name);
  }

  void expectError(const std::string& text, int line, const std::string& key) const {
    const std::string path = write(text);
    try {
      readObjShape(path, 0.1);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      if (line > 0) {
        EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(line)), std::string::npos) << e.what();
      }
    }
  }
};

const std::string kCubeVertices =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n";

// The example cube's quads, each split along a diagonal (outward, counter-clockwise).
const std::string kTriangulatedCube = kCubeVertices +
                                      "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                                      "f 3 4 8\nf 3 8 7\nf 2 3 7\nf 2 7 6\nf 1 5 8\nf 1 8 4\n";

double faceArea(const Shape& s, int f) {
  Vec3 twice = Vec3::Zero();
  const auto& loop = s.faces[f].loop;
  for (size_t k = 0; k < loop.size(); ++k) twice += s.vertices[loop[k]].cross(s.vertices[loop[(k + 1) % loop.size()]]);
  return 0.5 * twice.norm();
}

}  // namespace

TEST_F(ObjReader, CubeExampleIsASolidWithEightVerticesTwelveEdgesSixFaces) {
  const Shape s = readObjShape(kExamples + "cube.obj", 0.1);
  EXPECT_EQ(s.name, "cube");
  EXPECT_EQ(s.vertexCount(), 8);
  EXPECT_EQ(s.edgeCount(), 12);
  EXPECT_EQ(s.faceCount(), 6);
  EXPECT_TRUE(s.solid);
  EXPECT_EQ(s.radius, 0.1);
  EXPECT_EQ(s.volume, 0.0);  // mass properties are the caller's job
}

TEST_F(ObjReader, ScaleAndName) {
  const Shape s = readObjShape(kExamples + "cube.obj", 0.1, 4.0, "big");
  EXPECT_EQ(s.name, "big");
  EXPECT_EQ(s.vertices[6], Vec3(2, 2, 2));  // 0.5 * 4, exact in binary
}

TEST_F(ObjReader, TriangulatedCubeIsMergedBackIntoSixSquares) {
  const Shape s = readObjShape(write(kTriangulatedCube), 0.1);
  EXPECT_EQ(s.vertexCount(), 8);
  EXPECT_EQ(s.edgeCount(), 12);  // no diagonals left
  ASSERT_EQ(s.faceCount(), 6);
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(s.faces[f].loop.size(), 4u);
    EXPECT_DOUBLE_EQ(faceArea(s, f), 4.0);
  }
  EXPECT_TRUE(s.solid);
}

TEST_F(ObjReader, MergingCanBeTurnedOff) {
  const Shape s = readObjShape(write(kTriangulatedCube), 0.1, 1.0, "", false);
  EXPECT_EQ(s.edgeCount(), 18);
  EXPECT_EQ(s.faceCount(), 12);
  EXPECT_TRUE(s.solid);
}

TEST_F(ObjReader, FacesOfDifferentPlanesAreNotMerged) {
  const Shape s = readObjShape(write("v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                                     "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n"),
                               0.1);
  EXPECT_EQ(s.vertexCount(), 6);
  EXPECT_EQ(s.edgeCount(), 12);
  EXPECT_EQ(s.faceCount(), 8);
  EXPECT_TRUE(s.solid);
}

TEST_F(ObjReader, FanAroundAnInteriorPointBecomesOnePolygonWithoutThatPoint) {
  // A triangle cut into three around an inner point: no two pieces make a convex polygon,
  // all three do. The inner point then lies inside the face and is dropped.
  const Shape s = readObjShape(write("v 0 0 0\nv 3 0 0\nv 0 3 0\nv 1 1 0\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"), 0.1);
  EXPECT_EQ(s.vertexCount(), 3);
  EXPECT_EQ(s.edgeCount(), 3);
  ASSERT_EQ(s.faceCount(), 1);
  EXPECT_DOUBLE_EQ(faceArea(s, 0), 4.5);
  EXPECT_FALSE(s.solid);
}

TEST_F(ObjReader, LPrismExampleHasItsCapsSplitIntoConvexPieces) {
  const Shape s = readObjShape(kExamples + "l_prism.obj", 0.05);
  EXPECT_EQ(s.vertexCount(), 12);
  EXPECT_TRUE(s.solid);
  int capPieces = 0;
  double capArea = 0.0;
  for (int f = 0; f < s.faceCount(); ++f)
    if (std::abs(s.faces[f].normal.z()) > 0.5) {
      ++capPieces;
      capArea += faceArea(s, f);
    }
  // An L needs two convex pieces, and the merge reaches that here.
  EXPECT_EQ(capPieces, 4);
  EXPECT_DOUBLE_EQ(capArea, 2 * 3.0);
  EXPECT_EQ(s.faceCount(), 6 + capPieces);
}

TEST_F(ObjReader, IndexFormsNegativeIndicesAndIgnoredStatements) {
  const Shape s = readObjShape(write("# tetrahedron\nmtllib t.mtl\no t\ng all\n"
                                     "v 1 1 1\nv 1 -1 -1\nv -1 1 -1 # a comment\nv -1 -1 1 0.5 0.5 0.5\n"
                                     "vt 0 0\nvn 0 0 1\nusemtl stone\ns off\n"
                                     "f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\n"
                                     "f -4/1 -1/1 -2/1\r\nf 2 \\\n3 4\n"),
                               0.1);
  EXPECT_EQ(s.vertexCount(), 4);
  EXPECT_EQ(s.edgeCount(), 6);
  EXPECT_EQ(s.faceCount(), 4);
  EXPECT_TRUE(s.solid);
}

TEST_F(ObjReader, IdenticalVerticesAreWelded) {
  // Each cube face with its own four vertices, as STL-derived meshes come.
  const std::string corner[8] = {"-1 -1 -1", "1 -1 -1", "1 1 -1", "-1 1 -1", "-1 -1 1", "1 -1 1", "1 1 1", "-1 1 1"};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  std::string text;
  for (const auto& q : quads) {
    for (int c : q) text += "v " + corner[c] + "\n";
    text += "f -4 -3 -2 -1\n";
  }
  const Shape s = readObjShape(write(text), 0.1);
  EXPECT_EQ(s.vertexCount(), 8);
  EXPECT_EQ(s.edgeCount(), 12);
  EXPECT_TRUE(s.solid);
}

TEST_F(ObjReader, PolylinesGiveEdges) {
  const Shape s = readObjShape(write("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 5 5 5\nl 1 2 3\n"), 0.1);
  EXPECT_EQ(s.vertexCount(), 4);  // the unused vertex stays: a ball of the skeleton
  EXPECT_EQ(s.edgeCount(), 2);
  EXPECT_EQ(s.faceCount(), 0);
}

TEST_F(ObjReader, TooFewCoordinates) { expectError("v 0 0 0\nv 1 2\n", 2, "v"); }
TEST_F(ObjReader, NonNumericCoordinate) { expectError("v 0 0 0\nv 1 a 2\n", 2, "v"); }
TEST_F(ObjReader, IndexOutOfRange) { expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\n# x\nf 1 2 9\n", 5, "f"); }
TEST_F(ObjReader, IndexZero) { expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "f"); }
TEST_F(ObjReader, RelativeIndexBeforeTheFirstVertex) { expectError("v 0 0 0\nv 1 0 0\nf -1 -2 -3\n", 3, "f"); }
TEST_F(ObjReader, NotAnIndex) { expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x/1\n", 4, "f"); }
TEST_F(ObjReader, FaceWithTwoVertices) { expectError("v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "f"); }
TEST_F(ObjReader, NonPlanarFace) { expectError("v 0 0 0\nv 1 0 0\nv 1 1 0.5\nv 0 1 0\nf 1 2 4\nf 1 2 3 4\n", 6, "f"); }
TEST_F(ObjReader, FaceRepeatingAVertex) { expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 1\n", 5, "f"); }
TEST_F(ObjReader, UnsupportedStatement) { expectError("v 0 0 0\ncurv 0 1 1 2\n", 2, "curv"); }
TEST_F(ObjReader, NoVertices) { expectError("# empty\n", 0, "v"); }

TEST_F(ObjReader, CoordinateOverflowingWithTheScale) {
  const std::string path = write("v 0 0 0\nv 1e300 0 0\n");
  try {
    readObjShape(path, 0.1, 1e10);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "v");
  }
}

TEST_F(ObjReader, BadArgumentsAndMissingFile) {
  const std::string cube = kExamples + "cube.obj";
  EXPECT_THROW(readObjShape(cube, 0.0), InputError);
  EXPECT_THROW(readObjShape(cube, 0.1, -1.0), InputError);
  try {
    readObjShape((dir_ / "absent.obj").string(), 0.1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "absent.obj").string());
  }
}

// Inputs the fuzz campaign found (fuzz/regressions/obj): a coordinate so large that the mass
// properties overflow, one that makes the skeleton reach 10^9 radii (minutes of integration),
// a repeated face, and a polygon of more edges than the mass properties take in seconds.
TEST_F(ObjReader, ACoordinateBeyondTheRangeOfLengthsIsRefusedAtItsLine) {
  expectError("v 0 0 0\nv 1e308 0 0\nv 0 1 0\nf 1 2 3\n", 2, "v");
}

TEST_F(ObjReader, RepeatedFacesAreRefused) {
  expectError(kCubeVertices + "f 1 2 3 4\nf 5 6 7 8\nf 2 3 4 1\n", 11, "f");  // the 8 vertex lines first
}

TEST_F(ObjReader, ShapesWhoseMassPropertiesWouldTakeMinutesAreRefusedWithTheReason) {
  ShapeSpec spec;
  spec.kind = "obj";
  spec.radius = 0.05;
  spec.file = write("v 0 1e8 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\n");
  try {
    makePreparedShape(spec);
    ADD_FAILURE() << "a skeleton of 2e9 radii was prepared";
  } catch (const ShapeError& e) {
    EXPECT_NE(std::string(e.what()).find("radii R"), std::string::npos) << e.what();
  }
  std::string polygon;
  for (int k = 0; k < 600; ++k)
    polygon +=
        "v " + std::to_string(std::cos(2 * kPi * k / 600)) + " " + std::to_string(std::sin(2 * kPi * k / 600)) + " 0\n";
  polygon += "f";
  for (int k = 1; k <= 600; ++k) polygon += " " + std::to_string(k);
  spec.file = write(polygon + "\n", "polygon.obj");
  try {
    makePreparedShape(spec);
    ADD_FAILURE() << "a 600-gon was prepared";
  } catch (const ShapeError& e) {
    EXPECT_NE(std::string(e.what()).find("600 edges"), std::string::npos) << e.what();
  }
}
