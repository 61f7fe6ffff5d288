// A simulation that blows up stops with exit code 1 and a diagnostic naming the step,
// the grains and the likely cause (a time step too large for the stiffness).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

// Collision time of two such spheres: pi sqrt(m/2 / k_n) ~ 7e-4 s; the step is 3e-3 s,
// which rdem refuses unless the case opts in (tests/app/test_bad_input.cpp).
const char* kTwoFastSpheres = R"([simulation]
duration = 0.2
time_step = 3e-3
allow_large_time_step = true

[material]
density = 1000.0
kn = 1e3
en = 0.9

[[shape]]
name = "ball"
kind = "sphere"
d = 0.02

[[grain]]
shape = "ball"
position = [0.0, 0.0, 0.0]
velocity = [2.0, 0.0, 0.0]

[[grain]]
shape = "ball"
position = [0.05, 0.0, 0.0]
velocity = [-2.0, 0.0, 0.0]
)";

}  // namespace

TEST(BlowUp, TooLargeATimeStepStopsWithADiagnostic) {
  const fs::path dir = fs::temp_directory_path() / ("rdem_blow_up_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << kTwoFastSpheres;
  const std::string err = (dir / "stderr.txt").string();
  const std::string command = std::string(RDEM_BINARY) + " run " + (dir / "case.toml").string() + " --out " +
                              (dir / "out").string() + " > /dev/null 2> " + err;
  const int status = std::system(command.c_str());
  std::stringstream text;
  text << std::ifstream(err).rdbuf();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << text.str();
  EXPECT_NE(text.str().find("step "), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("grain 0 and grain 1"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("time step"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("warning"), std::string::npos) << "the too-large step was not warned about";
  // The time series up to the failure is kept; no final state is written.
  EXPECT_TRUE(fs::exists(dir / "out" / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "final_state.toml"));
  fs::remove_all(dir);
}

// A run that blows up in the folder of an earlier run leaves nothing of that run there: no
// old final state beside the new, partial time series (io/earlier_run).
TEST(BlowUp, AFailedRunLeavesNothingOfTheEarlierRunInItsFolder) {
  const fs::path dir = fs::temp_directory_path() / ("rdem_blow_up_earlier_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "out" / "vtk");
  std::ofstream(dir / "out" / "final_state.toml") << "# an earlier run's\n";
  std::ofstream(dir / "out" / "timeseries.csv") << "an earlier run's\n";
  std::ofstream(dir / "out" / "vtk" / "grains.pvd") << "an earlier run's\n";
  std::ofstream(dir / "out" / "notes.txt") << "the user's own\n";
  std::ofstream(dir / "case.toml") << kTwoFastSpheres;
  const std::string command = std::string(RDEM_BINARY) + " run " + (dir / "case.toml").string() + " --out " +
                              (dir / "out").string() + " > /dev/null 2> /dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_FALSE(fs::exists(dir / "out" / "final_state.toml"));
  EXPECT_FALSE(fs::exists(dir / "out" / "vtk"));
  std::string header;
  std::getline(std::ifstream(dir / "out" / "timeseries.csv"), header);
  EXPECT_EQ(header.rfind("step,time,", 0), 0u) << header;
  EXPECT_TRUE(fs::exists(dir / "out" / "notes.txt"));
  fs::remove_all(dir);
}
