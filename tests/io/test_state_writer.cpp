// A written state is a case file that reads back to the same system, bit for bit.
#include <gtest/gtest.h>

#include <filesystem>

#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"
#include "io/case_reader.hpp"
#include "io/shape_input.hpp"
#include "io/state_writer.hpp"
#include "simulation/setup.hpp"
#include "support/mixed_shapes.hpp"

using namespace rdem;

TEST(StateWriter, StateReadsBackToTheSameGrainsAndShapes) {
  CaseDescription c;
  c.shapes = support::hexapodPlateAndCube();
  c.duration = 0.1;
  c.gravity = Vec3(0, 0, -9.81);
  for (int k = 0; k < 3; ++k) {
    RandomInsertion in;
    in.shape = k;
    in.count = 5;
    in.region.boxMin = Vec3(-2, -2, 0);
    in.region.boxMax = Vec3(2, 2, 3);
    in.maxSpeed = 1.0;
    in.maxAngularSpeed = 1.0;
    c.insertions.push_back(in);
  }
  c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3(0.1, 0, 0)});
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  for (int n = 0; n < 200; ++n) sim.step();

  const auto path = std::filesystem::temp_directory_path() / "rdem_state_roundtrip.toml";
  writeState(path.string(), sim, c);
  const CaseDescription back = readCaseFile(path.string());
  std::filesystem::remove(path);

  ASSERT_EQ(back.shapes.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const Shape& a = sim.shapes()[k];
    const Shape& b = back.shapes[k];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.volume, b.volume);
    EXPECT_EQ(a.inertiaPerMass, b.inertiaPerMass);
    EXPECT_EQ(a.solid, b.solid);
    ASSERT_EQ(a.vertexCount(), b.vertexCount());
    for (int v = 0; v < a.vertexCount(); ++v) EXPECT_EQ(a.vertices[v], b.vertices[v]);
    EXPECT_EQ(a.edges, b.edges);
    EXPECT_EQ(a.faceCount(), b.faceCount());
  }
  ASSERT_EQ(static_cast<int>(back.grains.size()), sim.grains().size());
  for (int g = 0; g < sim.grains().size(); ++g) {
    EXPECT_EQ(back.grains[g].position, sim.grains().position[g]);
    EXPECT_EQ(back.grains[g].velocity, sim.grains().velocity[g]);
    EXPECT_EQ(back.grains[g].angularVelocity, sim.grains().angularVelocity[g]);
    // Quaternions are renormalised on reading: equal to round-off.
    EXPECT_LT(back.grains[g].orientation.angularDistance(sim.grains().orientation[g]), 1e-15);
  }
  EXPECT_EQ(back.startStep, sim.stepCount());
  EXPECT_EQ(back.startTime, sim.time());
  EXPECT_EQ(std::get<Wall>(back.boundaries[0]).point, std::get<Wall>(sim.boundaries()[0]).point);
}

// Boundaries keep their order (their ids: a wall's wall<b>_force column) through a written
// state: a servo wall between two plain walls stays between them, and a pressure-controlled
// periodic cell comes back with its size, rate and control.
TEST(StateWriter, BoundariesReadBackInTheirOrderWithTheirState) {
  CaseDescription c;
  c.shapes.push_back(makeSphere(0.5));
  moveToPrincipalFrame(c.shapes.back());
  c.duration = 0.1;
  PeriodicCell cell;
  cell.lattice.periodic = {true, true, false};
  cell.lattice.size = cell.sizeAtListBuild = Vec3(6.0, 7.0, 1.0);
  c.boundaries.push_back(cell);
  c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  c.boundaries.push_back(ServoWall{.point = Vec3(0, 0, 3), .normal = -Vec3::UnitZ(), .targetStress = 2.0, .gain = 0.1});
  c.boundaries.push_back(Wall{Vec3(0, 0, 4), -Vec3::UnitZ(), Vec3::Zero()});
  c.grains.push_back(GrainPlacement{0, Vec3(1, 1, 1), Quat::Identity(), Vec3::Zero(), Vec3::Zero()});
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  const auto path = std::filesystem::temp_directory_path() / "rdem_state_boundaries.toml";
  writeState(path.string(), sim, c);
  const CaseDescription back = readCaseFile(path.string());
  ASSERT_EQ(back.boundaries.size(), c.boundaries.size());
  for (size_t b = 0; b < c.boundaries.size(); ++b) EXPECT_EQ(back.boundaries[b].index(), c.boundaries[b].index()) << b;
  EXPECT_EQ(std::get<PeriodicCell>(back.boundaries[0]).lattice.size, cell.lattice.size);
  EXPECT_EQ(std::get<PeriodicCell>(back.boundaries[0]).lattice.periodic, cell.lattice.periodic);

  // A pressure-controlled cell, triply periodic, changing size.
  cell.lattice.periodic = {true, true, true};
  cell.lattice.size = cell.sizeAtListBuild = Vec3(6.0, 6.0, 6.0);
  cell.pressure = 2.0;
  cell.mass = 3.0;
  cell.terminalSpeed = 0.5;
  cell.sizeRate = -0.25;
  c.boundaries = {cell};
  Simulation controlled;
  setUpSimulation(c, controlled);
  controlled.initialize();
  writeState(path.string(), controlled, c);
  const PeriodicCell read = std::get<PeriodicCell>(readCaseFile(path.string()).boundaries.at(0));
  std::filesystem::remove(path);
  EXPECT_EQ(read.pressure, 2.0);
  EXPECT_EQ(read.mass, 3.0);
  EXPECT_EQ(read.terminalSpeed, 0.5);
  EXPECT_EQ(read.sizeRate, -0.25);
}
