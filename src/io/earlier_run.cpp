#include "io/earlier_run.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/input_error.hpp"

namespace rdem {
namespace {

namespace fs = std::filesystem;

/// What each command writes in its folder, and what only it writes (its marks).
struct Results {
  std::vector<const char*> written, marks;
};

const Results& resultsOf(const std::string& command) {
  static const Results run{
      {"timeseries.csv", "timeseries.csv.partial", "final_state.toml", "checkpoint.bin", "vtk", "rockable"},
      {"final_state.toml", "rockable"}};
  static const Results compact{
      {"timeseries.csv", "timeseries.csv.partial", "state.toml", "summary.json", "checkpoint.bin", "vtk"},
      {"state.toml", "summary.json"}};
  if (command == "run") return run;
  if (command == "compact") return compact;
  throw std::logic_error("clearEarlierRun: unknown command " + command);
}

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

}  // namespace

bool clearEarlierRun(const std::string& directory, const std::string& command) {
  const std::string other = command == "run" ? "compact" : "run";
  const auto refuse = [&](const std::string& what) {
    throw InputError("<command line>", 0, "--out",
                     directory + " holds " + what + " of `rdem " + other + "`; write this run elsewhere (--out) " +
                         "or remove them");
  };
  for (const char* mark : resultsOf(other).marks)
    if (present(fs::path(directory) / mark)) refuse(std::string("the results (") + mark + ")");
  const fs::path checkpoint = fs::path(directory) / "checkpoint.bin";
  if (present(checkpoint)) {
    std::string owner;
    try {
      owner = readCheckpoint(checkpoint.string()).command;
    } catch (const InputError&) {
      owner = command;  // a damaged checkpoint: this command's own, cut short
    }
    if (owner != command) refuse("the checkpoint");
  }
  bool removed = false;
  for (const char* name : resultsOf(command).written) {
    const fs::path p = fs::path(directory) / name;
    if (!present(p)) continue;
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec) throw std::runtime_error("cannot remove the earlier run's " + p.string() + ": " + ec.message());
    removed = true;
  }
  return removed;
}

}  // namespace rdem
