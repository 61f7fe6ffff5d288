// Rockable's force controls and tritri servos (drivingSystem.txt) onto rdem's servo walls:
// each supported form parsed into its per-axis controls (a value on the next line included),
// each unsupported form refused naming its line and key; a box of six driven plates imported as
// fixed walls, moving walls and mass-driven servo walls (mass = density x volume x h^3, as
// Rockable's); and an imported box of eight spheres under tritriIsostaticCompression, run to
// rest, against the closed form of its size and the pressure on its walls.
#include <gtest/gtest.h>

#include "support/rockable_library.hpp"
#include "support/scratch_directory.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "boundary/wall_box.hpp"
#include "io/input_error.hpp"
#include "io/rockable/rockable_driving_system.hpp"
#include "io/rockable/rockable_import.hpp"
#include "simulation/setup.hpp"

using namespace rdem;

namespace {

using Kind = RockableControlKind;

const std::string kFile = "drivingSystem.txt";

std::map<long long, RockableBodyControl> parse(const std::string& text) {
  std::istringstream in(text);
  return parseRockableDrivingSystem(in, kFile);
}

void expectAxis(const std::map<long long, RockableBodyControl>& controls, long long body, int axis, Kind kind,
                double value, int line) {
  ASSERT_TRUE(controls.count(body)) << "body " << body;
  const RockableAxisControl& a = controls.at(body).axes[axis];
  EXPECT_EQ(a.kind, kind) << "body " << body << " axis " << axis;
  EXPECT_EQ(a.value, value) << "body " << body << " axis " << axis;
  EXPECT_EQ(a.line, line) << "body " << body << " axis " << axis;
}

/// A tritri servo's six bodies, in the servo's order (Xmin Xmax Ymin Ymax Zmin Zmax): body
/// bodies[k] controlled along axis k / 2 as expected[k] says (its kind and value), at `line`.
void expectBoxControls(const std::map<long long, RockableBodyControl>& controls, const std::array<long long, 6>& bodies,
                       const std::array<std::pair<Kind, double>, 6>& expected, int line) {
  for (int k = 0; k < 6; ++k) expectAxis(controls, bodies[k], k / 2, expected[k].first, expected[k].second, line);
}

/// Parsing must fail naming kFile, this line and key, and the message must contain `says`.
void expectRefused(const std::string& text, int line, const std::string& key, const std::string& says) {
  try {
    parse(text);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), kFile) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_NE(what.find(kFile + ":" + std::to_string(line) + ": key '" + key + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(says), std::string::npos) << what;
  }
}

}  // namespace

TEST(RockableDrivingSystem, ControlLinesGiveVelocityAndForceComponents) {
  const auto c = parse("# a comment\nControl _x_Vel_ 0 0.5\nControl _y_For_ 1 -3\n! another\nControl _z_For_ 0 7\n");
  ASSERT_EQ(c.size(), 2u);
  expectAxis(c, 0, 0, Kind::velocity, 0.5, 2);
  expectAxis(c, 0, 1, Kind::none, 0.0, 0);
  expectAxis(c, 0, 2, Kind::force, 7.0, 5);
  expectAxis(c, 1, 1, Kind::force, -3.0, 3);
  EXPECT_EQ(c.at(0).line, 2);
  EXPECT_EQ(c.at(0).key, "Control");
}

TEST(RockableDrivingSystem, IsostaticCompressionWithThePressureOnTheNextLine) {
  // As the stock isoComprSpheres example writes it.
  const auto c = parse("# the box\nServo tritriIsostaticCompression 0 1 2 3 4 5\n1000\n");
  ASSERT_EQ(c.size(), 6u);
  for (int axis = 0; axis < 3; ++axis) {
    expectAxis(c, 2 * axis, axis, Kind::velocity, 0.0, 2);        // min walls fixed
    expectAxis(c, 2 * axis + 1, axis, Kind::stress, -1000.0, 2);  // max walls pushed by -p x face
    for (int other = 0; other < 3; ++other)
      if (other != axis) {
        EXPECT_FALSE(c.at(2 * axis).controlled(other));
        EXPECT_FALSE(c.at(2 * axis + 1).controlled(other));
      }
  }
  EXPECT_EQ(c.at(3).key, "Servo");
}

TEST(RockableDrivingSystem, BiaxialCompressionMovesYmaxAtMinusTheVelocity) {
  const auto c = parse("Servo tritriBiaxialCompression 5 4 3 2 1 0\n1000 0.01\n");
  expectBoxControls(c, {5, 4, 3, 2, 1, 0},
                    {{{Kind::velocity, 0.0},
                      {Kind::stress, -1000.0},
                      {Kind::velocity, 0.0},
                      {Kind::velocity, -0.01},
                      {Kind::velocity, 0.0},
                      {Kind::stress, -1000.0}}},
                    1);
}

TEST(RockableDrivingSystem, CustomServoFlipsTheMaxWallsValues) {
  const auto c = parse("Servo tritriCustom 0 1 2 3 4 5\n1 100\n1 250\n0 0.5\n0 0.02\n0 0\n1 300\n");
  expectBoxControls(c, {0, 1, 2, 3, 4, 5},
                    {{{Kind::stress, 100.0},
                      {Kind::stress, -250.0},
                      {Kind::velocity, 0.5},
                      {Kind::velocity, -0.02},
                      {Kind::velocity, 0.0},
                      {Kind::stress, -300.0}}},
                    1);
}

TEST(RockableDrivingSystem, UnsupportedFormsAreRefusedAtTheirLine) {
  expectRefused("Control _x_Vel_ 0 1\nControl _xrot_Vel_ 0 1\n", 2, "Control", "do not rotate");
  expectRefused("Control _zrot_Mom_ 0 1\n", 1, "Control", "do not rotate");
  expectRefused("Control _xyzrot_Vel_ 0 1 2 3\n", 1, "Control", "do not rotate");
  expectRefused("Control _w_Vel_ 0 1\n", 1, "Control", "unknown");
  expectRefused("# x\nServo tritriLodeAngle 0 1 2 3 4 5 1000 30 10\n", 2, "Servo", "grow with time");
  for (const char* shaker : {"shaker", "triangle_shaker", "sawtooth_shaker"})
    expectRefused(std::string("\n\nServo ") + shaker + " 0 0 1 0 0.01 10\n", 3, "Servo", "changes with time");
  expectRefused("Servo ramp _x_Vel_ 0 0 1 0 1\n", 1, "Servo", "changes with time");
  expectRefused("Servo tritriFrobnicate 0 1 2 3 4 5 1\n", 1, "Servo", "unknown servo");
  expectRefused("PeriodicLoading IsotropicCompression 1000\n", 1, "PeriodicLoading", "periodic cell");
  expectRefused("Servo tritriIsostaticCompression 0 1 2 3 4 5 10\nServo tritriIsostaticCompression 6 7 8 9 10 11 10\n",
                2, "Servo", "second Servo");
  // Body 1 is Xmax: two controls along x.
  expectRefused("Control _x_Vel_ 1 0\nServo tritriIsostaticCompression 0 1 2 3 4 5 10\n", 2, "Servo",
                "second control along x");
  expectRefused("Servo tritriCustom 0 1 2 3 4 5  0 0  2 250  0 0  0 0  0 0  1 1\n", 1, "Servo",
                "0: velocity, 1: stress");
  expectRefused("Servo tritriIsostaticCompression 0 1 2 3 4 5\n", 1, "Servo", "the pressure");
  expectRefused("Servo tritriIsostaticCompression 0 1 2 -3 4 5 1\n", 1, "Servo", "body index");
  expectRefused("Control _x_For_ 0\n", 1, "Control", "the force");
  expectRefused("Frobnicate 1 2\n", 1, "Frobnicate", "Servo tritriIsostaticCompression");
}

// ---- import of a box of six driven plates ----

namespace {

constexpr double kR = 0.1;         // the spheres' radius
constexpr double kPlateR = 0.01;   // the plates' radius
constexpr double kPlateV = 0.004;  // the plates' volume (light walls, that come to rest fast)
constexpr double kGap = 0.004;     // the box's side is 4 kR + kGap at the start
constexpr double kKn = 1e5;        // normal stiffness
constexpr double kWallDensity = 2500, kGrainDensity = 1000;

// Square plates of side 1 in the x = 0, y = 0 and z = 0 planes (the stock example's x-wall,
// y-wall and z-wall), and a ball of radius kR.
const std::string kBoxLibrary = support::rockableSquarePlate("x-wall", 0, 0.5, kPlateR, kPlateV) +
                                support::rockableSquarePlate("y-wall", 1, 0.5, kPlateR, kPlateV) +
                                support::rockableSquarePlate("z-wall", 2, 0.5, kPlateR, kPlateV) +
                                support::kRockableBall;

std::string particle(const std::string& name, long long group, double h, const Vec3& pos, double tiltAboutX = 0.0) {
  std::ostringstream s;
  s.precision(17);
  s << name << " " << group << " 0 " << h << "  " << pos.x() << " " << pos.y() << " " << pos.z() << "  0 0 0  0 0 0  "
    << std::cos(0.5 * tiltAboutX) << " " << std::sin(0.5 * tiltAboutX) << " 0 0  0 0 0  0 0 0";
  return s.str();
}

/// A box [0, 4R + gap]^3 (plate surfaces) of six plates, Xmin Xmax Ymin Ymax Zmin Zmax, in
/// group 0, around eight balls of group 1 on a 2 x 2 x 2 grid, touching nothing. The Xmax
/// plate is scaled by `xmaxHomothety` (its surface stays at the same place). Lines: the
/// Particles keyword is line 17, the plates lines 18 to 23. `zmaxTilt` turns the Zmax plate
/// about x by that angle.
std::string boxConf(double xmaxHomothety = 1.0, bool wallDensity = true, double zmaxTilt = 0.0) {
  const double top = 4 * kR + kGap, mid = 0.5 * top;
  std::vector<std::string> lines = {
      "Rockable 21-08-2022",                                                                         // 1
      "t 0",                                                                                         // 2
      "tmax 1",                                                                                      // 3
      "dt 5e-5",                                                                                     // 4
      wallDensity ? "density 0 " + std::to_string(kWallDensity) : std::string("# no wall density"),  // 5
      "density 1 " + std::to_string(kGrainDensity),                                                  // 6
      "forceLaw Default",                                                                            // 7
      "knContact 0 1 1e5",                                                                           // 8
      "en2Contact 0 1 0.01",                                                                         // 9
      "knContact 1 1 1e5",                                                                           // 10
      "en2Contact 1 1 0.01",                                                                         // 11
      "gravity 0 0 0",                                                                               // 12
      "nDriven 6",                                                                                   // 13
      "shapeFile box.shp",                                                                           // 14
      "# walls Xmin Xmax Ymin Ymax Zmin Zmax, then the balls",                                       // 15
      "# name group cluster homothety pos vel acc Q vrot arot",                                      // 16
      "Particles 14",                                                                                // 17
      particle("x-wall", 0, 1, Vec3(-kPlateR, mid, mid)),                                            // 18
      particle("x-wall", 0, xmaxHomothety, Vec3(top + xmaxHomothety * kPlateR, mid, mid)),           // 19
      particle("y-wall", 0, 1, Vec3(mid, -kPlateR, mid)),                                            // 20
      particle("y-wall", 0, 1, Vec3(mid, top + kPlateR, mid)),                                       // 21
      particle("z-wall", 0, 1, Vec3(mid, mid, -kPlateR)),                                            // 22
      particle("z-wall", 0, 1, Vec3(mid, mid, top + kPlateR), zmaxTilt),                             // 23
  };
  for (int i = 0; i < 8; ++i) {
    const Vec3 at(i & 1 ? 3.02 * kR : 1.01 * kR, i & 2 ? 3.02 * kR : 1.01 * kR, i & 4 ? 3.02 * kR : 1.01 * kR);
    lines.push_back(particle("Ball", 1, 1, at));
  }
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

class RockableServoImport : public support::ScratchDirectoryTest {
 protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    write(kBoxLibrary, "box.shp");
  }
  RockableImport read(const std::string& drivingSystem, const std::string& conf = boxConf()) const {
    write(drivingSystem, "drivingSystem.txt");
    return readRockableConf(write(conf, "conf0"));
  }
  void expectError(const std::string& drivingSystem, const std::string& file, int line, const std::string& key,
                   const std::string& says, const std::string& conf = boxConf()) const {
    try {
      read(drivingSystem, conf);
      ADD_FAILURE() << "no error for:\n" << drivingSystem;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), (dir_ / file).string()) << what;
      EXPECT_EQ(e.line(), line) << what;
      EXPECT_EQ(e.key(), key) << what;
      EXPECT_NE(what.find(says), std::string::npos) << what;
    }
  }
};

using support::mentions;

Vec3 axisVector(int axis, double sign) {
  Vec3 v = Vec3::Zero();
  v[axis] = sign;
  return v;
}

}  // namespace

TEST_F(RockableServoImport, IsostaticCompressionGivesThreeFixedWallsAndThreeMassDrivenStressWalls) {
  const double h = 2.0;  // the Xmax plate scaled: its mass is h^3 times the others'
  const RockableImport imported = read("Servo tritriIsostaticCompression 0 1 2 3 4 5\n250\n", boxConf(h));
  const std::vector<Boundary>& b = imported.description.boundaries;
  ASSERT_EQ(b.size(), 6u);
  const double top = 4 * kR + kGap;
  for (int axis = 0; axis < 3; ++axis) {
    const Wall* low = std::get_if<Wall>(&b[2 * axis]);
    ASSERT_NE(low, nullptr) << "axis " << axis;
    EXPECT_EQ(low->normal, axisVector(axis, 1.0));
    EXPECT_EQ(low->point[axis], 0.0);
    EXPECT_EQ(low->velocity, Vec3::Zero());
    const ServoWall* high = std::get_if<ServoWall>(&b[2 * axis + 1]);
    ASSERT_NE(high, nullptr) << "axis " << axis;
    EXPECT_EQ(high->normal, axisVector(axis, -1.0));
    EXPECT_NEAR(high->point[axis], top, 1e-15);
    EXPECT_EQ(high->targetStress, 250.0);
    EXPECT_EQ(high->gain, 0.0);
    EXPECT_EQ(high->speed, 0.0);
    const double scale = axis == 0 ? h : 1.0;
    EXPECT_EQ(high->mass, (scale * scale * scale * kPlateV) * kWallDensity) << "axis " << axis;
  }
  EXPECT_TRUE(mentions(imported.warnings, "becomes a servo wall"));
  EXPECT_TRUE(mentions(imported.warnings, "target stress 250"));
}

TEST_F(RockableServoImport, BiaxialCompressionMovesYmaxAsAWall) {
  const std::vector<Boundary> b = read("Servo tritriBiaxialCompression 0 1 2 3 4 5\n250 0.01\n").description.boundaries;
  ASSERT_EQ(b.size(), 6u);
  const Wall* ymax = std::get_if<Wall>(&b[3]);
  ASSERT_NE(ymax, nullptr);
  EXPECT_EQ(ymax->velocity, Vec3(0, -0.01, 0));
  EXPECT_EQ(ymax->normal, Vec3(0, -1, 0));
  for (int k : {1, 5}) {
    const ServoWall* s = std::get_if<ServoWall>(&b[k]);
    ASSERT_NE(s, nullptr) << k;
    EXPECT_EQ(s->targetStress, 250.0);
  }
  for (int k : {0, 2, 4}) EXPECT_EQ(std::get<Wall>(b[k]).velocity, Vec3::Zero());
}

TEST_F(RockableServoImport, CustomServoOnAMinWallPushesItInwards) {
  const std::vector<Boundary> b =
      read("Servo tritriCustom 0 1 2 3 4 5  1 100  1 250  0 0  0 0.02  0 0  1 300\n").description.boundaries;
  ASSERT_EQ(b.size(), 6u);
  const ServoWall& xmin = std::get<ServoWall>(b[0]);
  EXPECT_EQ(xmin.normal, Vec3(1, 0, 0));
  EXPECT_EQ(xmin.targetStress, 100.0);
  EXPECT_EQ(std::get<ServoWall>(b[1]).targetStress, 250.0);
  EXPECT_EQ(std::get<Wall>(b[3]).velocity, Vec3(0, -0.02, 0));
  EXPECT_EQ(std::get<ServoWall>(b[5]).targetStress, 300.0);
}

TEST_F(RockableServoImport, ForceControlGivesATargetForceAlongTheNormal) {
  // Xmax faces -x: an imposed force -30 along x pushes it towards the grains with 30; its y
  // velocity held at 0 is what a servo wall does anyway.
  const RockableImport imported = read("Control _x_For_ 1 -30\nControl _y_Vel_ 1 0\n");
  const std::vector<Boundary>& b = imported.description.boundaries;
  ASSERT_EQ(b.size(), 6u);
  const ServoWall& s = std::get<ServoWall>(b[1]);
  EXPECT_EQ(s.targetForce, 30.0);
  EXPECT_EQ(s.targetStress, 0.0);
  EXPECT_EQ(s.normal, Vec3(-1, 0, 0));
  EXPECT_EQ(s.mass, kPlateV * kWallDensity);
  for (int k : {0, 2, 3, 4, 5}) EXPECT_TRUE(std::holds_alternative<Wall>(b[k])) << k;
  EXPECT_TRUE(mentions(imported.warnings, "target force 30"));
}

TEST_F(RockableServoImport, WhatAServoWallCannotDoIsRefused) {
  // A pulling force, a force across the plate's normal, a sideways velocity.
  expectError("# pull\nControl _x_For_ 1 30\n", kFile, 2, "Control", "only pushes");
  expectError("Control _y_For_ 1 -30\n", kFile, 1, "Control", "must be the axis");
  expectError("Control _x_For_ 1 -30\nControl _y_Vel_ 1 0.5\n", kFile, 2, "Control", "moves only along its normal");
  expectError("Control _x_For_ 1 -30\nControl _y_For_ 1 0\n", kFile, 2, "Control", "moves only along its normal");
  // A negative pressure pulls the max walls out.
  expectError("Servo tritriIsostaticCompression 0 1 2 3 4 5 -250\n", kFile, 1, "Servo", "only pushes");
  // Walls in the wrong order: "Xmax" (body 0) is the low wall, and Rockable's -p pulls it.
  expectError("Servo tritriIsostaticCompression 1 0 2 3 4 5 250\n", kFile, 1, "Servo", "only pushes");
  // No density for the plates' group: Rockable's mass would be 0.
  expectError("Servo tritriIsostaticCompression 0 1 2 3 4 5 250\n", "conf0", 19, "density", "density",
              boxConf(1.0, false));
  // A stress without a box: the Zmax plate, tilted by 0.01 rad, closes no box along z, so
  // Xmax has no face for its stress.
  expectError("# custom\nServo tritriCustom 0 1 2 3 4 5  0 0  1 250  0 0  0 0  0 0  0 0\n", kFile, 2, "Servo",
              "do not close a box", boxConf(1.0, true, 0.01));
  // A control of a free grain.
  expectError("Control _x_For_ 6 -1\n", kFile, 1, "Control", "not a driven body");
}

// ---- physics: an imported box at rest under the servo's pressure ----

TEST_F(RockableServoImport, IsostaticBoxComesToRestUnderThePressure) {
  // Eight frictionless balls on a 2 x 2 x 2 grid, each in a corner of the box: along each
  // axis a chain wall-ball-ball-wall of three contacts carrying the same force f, so the box's
  // side is L = 4R - 3 f / kn, and each wall carries 4 f = p L^2. Hence
  // (3 p / (4 kn)) L^2 + L - 4R = 0.
  const double p = 250.0;
  const CaseDescription c =
      read("Servo tritriIsostaticCompression 0 1 2 3 4 5\n" + std::to_string(p) + "\n").description;
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  const int steps = static_cast<int>(std::llround(c.duration / c.timeStep));
  for (int n = 0; n < steps; ++n) sim.step();

  const double a = 3.0 * p / (4.0 * kKn);
  const double side = (-1.0 + std::sqrt(1.0 + 16.0 * a * kR)) / (2.0 * a);
  const double compression = 4.0 * kR - side;  // 3 f / kn, about 3e-4
  const Vec3 extent = wallBoxOf(sim.boundaries()).extent();
  int servos = 0;
  for (const Boundary& boundary : sim.boundaries()) {
    const ServoWall* s = std::get_if<ServoWall>(&boundary);
    if (!s) continue;
    ++servos;
    const double face = s->faceArea(extent);
    EXPECT_NEAR(s->pushingForce / face, p, 0.01 * p) << "servo wall facing " << s->normal.transpose();
    EXPECT_LT(std::abs(s->speed), 1e-6);
    std::printf("servo wall facing (%g, %g, %g): F / face = %.9g (p = %g), speed %.3g\n", s->normal.x(), s->normal.y(),
                s->normal.z(), s->pushingForce / face, p, s->speed);
  }
  EXPECT_EQ(servos, 3);
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(extent[axis], side, 0.01 * compression) << "axis " << axis;
  std::printf("box %.12g %.12g %.12g, closed form %.12g (compression %.3g)\n", extent.x(), extent.y(), extent.z(), side,
              compression);
}

// A plate whose orientation was written rounded (here Zmax tilted by 1e-12 rad) faces its
// axis exactly in rdem, so that the walls still close the box the stress walls need.
TEST_F(RockableServoImport, APlateWithinRoundingOfAnAxisFacesItExactlyAndClosesTheBox) {
  const RockableImport imported =
      read("Servo tritriCustom 0 1 2 3 4 5\n0 0  1 250  0 0  1 250  0 0  0 0\n", boxConf(1.0, true, 1e-12));
  const std::vector<Boundary>& b = imported.description.boundaries;
  ASSERT_EQ(b.size(), 6u);
  const Wall* lid = std::get_if<Wall>(&b[5]);
  ASSERT_NE(lid, nullptr);
  EXPECT_EQ(lid->normal, axisVector(2, -1.0));
  EXPECT_TRUE(std::holds_alternative<ServoWall>(b[1]));
  EXPECT_TRUE(std::holds_alternative<ServoWall>(b[3]));
}
