// A simulation that blows up stops with exit code 1 and a diagnostic naming the step,
// the grains and the likely cause (a time step too large for the stiffness).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(BlowUp, TooLargeATimeStepStopsWithADiagnostic) {
  const fs::path dir = fs::temp_directory_path() / ("rdem_blow_up_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Collision time of two such spheres: pi sqrt(m/2 / k_n) ~ 7e-4 s; the step is 3e-3 s.
  std::ofstream(dir / "case.toml") << R"([simulation]
duration = 0.2
time_step = 3e-3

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
