#include "app/tool_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace rdem {

std::string toolPath(const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> folders;
  if (const char* dir = std::getenv("RDEM_TOOLS_DIR"); dir != nullptr && *dir != '\0') folders.emplace_back(dir);
  std::error_code ec;
  const fs::path binary = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    folders.push_back(binary.parent_path() / "share/rdem/tools");
    folders.push_back(binary.parent_path().parent_path() / "share/rdem/tools");
  }
  std::string searched;
  for (const fs::path& folder : folders) {
    const fs::path candidate = folder / name;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    searched += (searched.empty() ? "" : ", ") + folder.string();
  }
  throw std::runtime_error("cannot find the tool " + name + " (looked in " +
                           (searched.empty() ? "no folder" : searched) +
                           "; set RDEM_TOOLS_DIR to the folder that holds it)");
}

}  // namespace rdem
