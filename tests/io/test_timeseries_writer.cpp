// A resumed run keeps the time series rows up to its checkpoint's step: rows after it, a row
// cut short by a kill, and (found by fuzzing the resume) a row whose step is not a number end
// the kept rows instead of stopping the run with an exception.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/shape_input.hpp"
#include "io/timeseries_writer.hpp"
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

}  // namespace
}  // namespace rdem
