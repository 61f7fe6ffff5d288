// Simulation::validate() (simulation/validation.cpp) finds nothing wrong along real runs (a
// frictional pour of plates on a floor with its Verlet rebuilds, candidate skips and wall
// contacts; hexapods squeezed by the membrane), and it does find a state whose Verlet lists
// were built from poses the grains have since left: a touching pair missing from the list.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/shape_input.hpp"
#include "simulation/compaction_case.hpp"
#include "simulation/setup.hpp"
#include "support/frictional_pour.hpp"
#include "support/hexapod_compaction.hpp"

namespace rdem {
namespace {

void expectValidAlong(const CaseDescription& c, int steps) {
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  size_t mostContacts = 0;
  for (int n = 0; n < steps; ++n) {
    sim.step();
    mostContacts = std::max(mostContacts, sim.grainContacts().size());
    if (n % 25 != 0) continue;
    const std::vector<std::string> problems = sim.validate();
    ASSERT_TRUE(problems.empty()) << "step " << sim.stepCount() << ": " << problems.front();
  }
  EXPECT_GT(sim.neighborListBuilds(), 1);
  EXPECT_GT(mostContacts, 0u) << "no grain contact was checked";
}

TEST(Validation, APourOfPlatesKeepsEveryInvariant) { expectValidAlong(support::frictionalPentagonPour(4), 3000); }

TEST(Validation, HexapodsInTheMembraneKeepEveryInvariant) { expectValidAlong(support::hexapodCompaction(3), 1500); }

TEST(Validation, ListsBuiltFromStalePosesAreCaught) {
  // Two spheres of radius 0.5 at rest, 3 apart; the checkpoint claims the lists were built
  // when grain 1 was 100 away (so no pair), and now they overlap by 0.01.
  CaseDescription c;
  ShapeSpec spec;
  spec.kind = "sphere";
  spec.diameter = 1.0;
  c.shapes.push_back(makePreparedShape(spec));
  c.grains.push_back(GrainPlacement{0, Vec3(0, 0, 0)});
  c.grains.push_back(GrainPlacement{0, Vec3(3, 0, 0)});
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  ASSERT_TRUE(sim.validate().empty());
  RestartState state = sim.restartState();
  state.grains.position[1] = Vec3(0.99, 0, 0);
  state.positionsAtListBuild[1] = Vec3(100, 0, 0);
  CaseDescription bare = c;
  bare.grains.clear();
  Simulation stale;
  setUpSimulation(bare, stale);
  stale.restore(state);
  const std::vector<std::string> problems = stale.validate();
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("grains 0 and 1 touch but are not a neighbour pair"), std::string::npos)
      << problems.front();
}

}  // namespace
}  // namespace rdem

namespace rdem {
namespace {

// fuzz/regressions/checkpoint/spin_that_overflows_the_orientation.bin: a grain spinning so
// fast that its rotation in one step is not a number. The state check of the step names the
// grain (its orientation was not checked, so the step went on with it).
TEST(Validation, AnOrientationThatIsNotANumberStopsTheStep) {
  CaseDescription c;
  ShapeSpec spec;
  spec.kind = "hexapod";
  spec.alpha = 2.0;
  spec.diameter = 1.0;
  c.shapes.push_back(makePreparedShape(spec));
  c.grains.push_back(GrainPlacement{0, Vec3(0, 0, 0), Quat::Identity(), Vec3::Zero(), Vec3(1e308, 1e308, 0)});
  Simulation sim;
  setUpSimulation(c, sim);
  sim.initialize();
  try {
    sim.step();
    FAIL() << "the step went on";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("grain 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rdem
