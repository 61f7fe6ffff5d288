// What VtkFrameWriter writes and when: frames at multiples of `every` only, once per step,
// the series listing each frame with its time, no temporary file left, bad settings refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/vtk/vtk_frame_content.hpp"
#include "io/vtk/vtk_frame_writer.hpp"
#include "support/analytic_shapes.hpp"
#include "support/scratch_directory.hpp"

using namespace rdem;
namespace fs = std::filesystem;

namespace {

/// Two spheres touching each other, one of them resting on a wall.
void twoSpheres(Simulation& sim) {
  sim.addShape(support::analyticSphere(0.5));
  sim.addGrain(0, Vec3(0, 0, 0.499), Quat::Identity(), Vec3(0.3, 0, 0));
  sim.addGrain(0, Vec3(0, 0, 1.497), Quat::Identity());
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  sim.initialize();
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class VtkFrames : public support::ScratchDirectoryTest {};

}  // namespace

TEST_F(VtkFrames, WritesAFrameEveryNStepsOnceEachWithItsTimeInTheSeries) {
  Simulation sim;
  twoSpheres(sim);
  const fs::path out = dir_ / "vtk";
  VtkFrameWriter vtk(out.string(), sim, 3, 6);
  for (int n = 0; n <= 7; ++n) {
    if (n > 0) sim.step();
    vtk.writeIfDue(sim);
  }
  vtk.write(sim);  // the end of a run: step 7 is not a multiple of 3
  vtk.write(sim);  // the same step again: nothing new
  EXPECT_EQ(vtk.framesWritten(), 4);
  for (long step : {0, 3, 6, 7})
    for (const char* kind : {"grains", "contacts", "boundary"})
      EXPECT_TRUE(fs::exists(out / VtkFrameWriter::frameFileName(kind, step))) << kind << " " << step;
  EXPECT_FALSE(fs::exists(out / VtkFrameWriter::frameFileName("grains", 1)));
  EXPECT_EQ(VtkFrameWriter::frameFileName("grains", 1234), "grains_00001234.vtp");
  for (const char* kind : {"grains", "contacts", "boundary"}) {
    const std::string pvd = readText(out / (std::string(kind) + ".pvd"));
    EXPECT_EQ(occurrences(pvd, "<DataSet "), 4) << kind;
    std::ostringstream last;
    last.precision(17);
    last << "timestep=\"" << sim.time() << "\"";
    EXPECT_NE(pvd.find(last.str() + " group=\"\" part=\"0\" file=\"" + VtkFrameWriter::frameFileName(kind, 7)),
              std::string::npos)
        << pvd;
  }
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(VtkFrames, ContactNetworkHasAPolylineThroughBothCentresPerGrainContact) {
  Simulation sim;
  twoSpheres(sim);
  ASSERT_EQ(sim.grainContacts().size(), 1u);
  ASSERT_EQ(sim.boundaryContacts().size(), 1u);
  const VtkPolyData lines = contactNetwork(sim);
  EXPECT_EQ(lines.cellCount(), 2);
  EXPECT_EQ(lines.offsets, (std::vector<std::int32_t>{3, 5}));  // centre, point, centre; centre, point
  EXPECT_EQ(lines.pointCount(), 5);
  const std::vector<int> perGrain = contactsPerGrain(sim);
  EXPECT_EQ(perGrain, (std::vector<int>{1, 1}));
  EXPECT_FLOAT_EQ(lines.points[2], 0.499f);  // z of grain 0's centre
  EXPECT_FLOAT_EQ(lines.points[8], 1.497f);  // z of grain 1's centre
}

TEST_F(VtkFrames, RefusesBadSettings) {
  Simulation sim;
  twoSpheres(sim);
  EXPECT_THROW(VtkFrameWriter((dir_ / "a").string(), sim, 0, 8), std::invalid_argument);
  EXPECT_THROW(VtkFrameWriter((dir_ / "b").string(), sim, 10, kMinimumMeshResolution - 1), std::invalid_argument);
}
