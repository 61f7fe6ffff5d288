#include "app/pvpython.hpp"

#include "app/tool_path.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace rdem {

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "/usr/bin:/bin");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::string candidate = (std::filesystem::path(folder.empty() ? "." : folder) / program).string();
    if (::access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) return true;
  }
  return false;
}

std::optional<std::string> pvpythonCommand() {
  if (!onPath("pvpython")) return std::nullopt;
  const char* display = std::getenv("DISPLAY");
  if ((display == nullptr || *display == '\0') && onPath("Xvfb"))
    return "sh " + shellQuoted(toolPath("offscreen.sh")) + " pvpython";
  return std::string("pvpython");
}

std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace rdem
