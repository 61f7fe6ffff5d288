// A resumed run keeps the time series rows up to its checkpoint's step: rows after it, a row
// cut short by a kill, and (found by fuzzing the resume) a row whose step is not a number end
// the kept rows instead of stopping the run with an exception. A box of ten plane walls (the
// writer sums the forces of eight boundaries per pass) squeezing eight spheres: each
// wall<b>_force column is Simulation::boundaryLoad(b)'s normal force to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/shape_input.hpp"
#include "io/timeseries_writer.hpp"
#include "support/analytic_shapes.hpp"
#include "support/scratch_directory.hpp"

namespace rdem {
namespace {

class TimeSeriesResume : public support::ScratchDirectoryTest {};

TEST_F(TimeSeriesResume, KeepsTheRowsUpToTheStepAndStopsAtARowItCannotRead) {
  ShapeSpec spec;
  spec.kind = "sphere";
  spec.diameter = 1.0;
  Simulation sim;
  sim.addShape(makePreparedShape(spec));
  sim.addGrain(0, Vec3::Zero(), Quat::Identity());
  sim.initialize();
  const std::string path = (dir_ / "timeseries.csv").string();
  std::string header;
  {
    TimeSeriesWriter fresh(path, sim);
    fresh.finish();
    std::ifstream(path) >> header;
  }
  const std::string row = header.substr(header.find(','));  // the columns after the step, as text
  const auto rowAt = [&](const std::string& step) {
    std::string r = step;
    for (char c : row) r += c == ',' ? std::string(",0") : std::string();
    return r + "\n";
  };
  std::ofstream(path) << header << "\n" << rowAt("0") << rowAt("100") << rowAt("1x0") << rowAt("200");
  TimeSeriesWriter resumed(path, sim, 300);
  resumed.finish();
  std::stringstream kept;
  kept << std::ifstream(path).rdbuf();
  EXPECT_EQ(kept.str(), header + "\n" + rowAt("0") + rowAt("100"));
}

class TimeSeriesColumns : public support::ScratchDirectoryTest {};

/// The comma-separated fields of a CSV line.
std::vector<std::string> columnsOf(const std::string& line) {
  std::vector<std::string> columns;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) columns.push_back(c);
  return columns;
}

TEST_F(TimeSeriesColumns, EveryPlaneWallsForceColumnIsItsBoundaryLoadsNormalForce) {
  // Spheres of radius 0.5 on a 2 x 2 x 2 grid of pitch 1 in [0, 2]^3; the six walls of the box
  // 0.01 inside it and four more 0.02 inside, so that every wall pushes grains with its own force.
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.5;
  Simulation sim;
  sim.setForceLaw(law);
  for (int axis = 0; axis < 3; ++axis) {
    sim.addWall(Wall{0.01 * Vec3::Unit(axis), Vec3::Unit(axis), Vec3::Zero()});
    sim.addWall(Wall{1.99 * Vec3::Unit(axis), -Vec3::Unit(axis), Vec3::Zero()});
  }
  sim.addWall(Wall{0.02 * Vec3::UnitZ(), Vec3::UnitZ(), Vec3::Zero()});
  sim.addWall(Wall{0.02 * Vec3::UnitX(), Vec3::UnitX(), Vec3::Zero()});
  sim.addWall(Wall{1.98 * Vec3::UnitY(), -Vec3::UnitY(), Vec3::Zero()});
  sim.addWall(Wall{1.98 * Vec3::UnitZ(), -Vec3::UnitZ(), Vec3::Zero()});
  const int sphere = sim.addShape(support::analyticSphere(0.5));
  for (int k = 0; k < 8; ++k)
    sim.addGrain(sphere, Vec3(0.5 + (k & 1), 0.5 + ((k >> 1) & 1), 0.5 + (k >> 2)), Quat::Identity());
  sim.setTimeStep(sim.shortestCollisionTime() / 25.0);
  sim.initialize();
  sim.step();
  const std::string path = (dir_ / "timeseries.csv").string();
  {
    TimeSeriesWriter writer(path, sim);
    writer.write(sim);
    writer.finish();
  }
  std::ifstream in(path);
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header) && std::getline(in, row));
  const std::vector<std::string> names = columnsOf(header), values = columnsOf(row);
  ASSERT_EQ(names.size(), values.size());
  ASSERT_EQ(sim.boundaries().size(), 10u);
  for (int b = 0; b < static_cast<int>(sim.boundaries().size()); ++b) {
    const auto column = std::find(names.begin(), names.end(), "wall" + std::to_string(b) + "_force");
    ASSERT_NE(column, names.end()) << "wall " << b;
    const double written = std::strtod(values[column - names.begin()].c_str(), nullptr);
    EXPECT_GT(written, 0.0) << "wall " << b << " must push grains";
    EXPECT_EQ(written, sim.boundaryLoad(b).normalForce) << "wall " << b;
  }
}

}  // namespace
}  // namespace rdem
