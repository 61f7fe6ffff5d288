// Running the rdem binary from a test: its exit code and what it wrote on stderr
// (stdout is discarded). RDEM_BINARY is defined by CMake.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rdem::support {

struct Outcome {
  int exitCode;
  std::string stderrText;
};

inline Outcome runRdem(const std::string& arguments) {
  namespace fs = std::filesystem;
  const fs::path err = fs::temp_directory_path() / ("rdem_stderr_" + std::to_string(::getpid()) + ".txt");
  const std::string command = std::string(RDEM_BINARY) + " " + arguments + " > /dev/null 2> " + err.string();
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

}  // namespace rdem::support
