// Every case in examples/ reads and sets up: a key renamed or a range tightened in the reader
// must not leave an example that users copy refused. (What each example shows is measured in
// its README.)
#include <gtest/gtest.h>

#include <filesystem>

#include "io/case_reader.hpp"
#include "simulation/setup.hpp"

using namespace rdem;

TEST(ExampleCases, EveryExampleCaseReadsAndInitialises) {
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(RDEM_SOURCE_DIR) + "/examples")) {
    const std::filesystem::path file = entry.path() / "case.toml";
    if (!std::filesystem::exists(file)) continue;
    ++cases;
    SCOPED_TRACE(file.string());
    const CaseDescription c = readCaseFile(file.string());
    Simulation sim;
    EXPECT_NO_THROW({
      setUpSimulation(c, sim);
      sim.initialize();
    });
  }
  EXPECT_GE(cases, 4);
}
