#include "app/resume_options.hpp"

#include <algorithm>

#include "io/input_error.hpp"

namespace rdem {

const std::vector<std::string>& optionsChangeableOnResume() {
  static const std::vector<std::string> names = {"resume",    "max-steps",        "threads",
                                                 "quiet",     "checkpoint-every", "progress-interval",
                                                 "vtk-every", "vtk-resolution"};
  return names;
}

void refuseOptionsFixedByTheCheckpoint(const CLI::App& command, const std::string& checkpointFile) {
  const std::vector<std::string>& changeable = optionsChangeableOnResume();
  for (const CLI::Option* option : command.get_options()) {
    if (option->count() == 0) continue;
    const bool positional = option->get_lnames().empty();
    const std::string name = positional ? option->get_name() : option->get_lnames().front();
    if (!positional && std::find(changeable.begin(), changeable.end(), name) != changeable.end()) continue;
    throw InputError("<command line>", 0, positional ? name : "--" + name,
                     "cannot be given with --resume: the run goes on with the case and options saved in " +
                         checkpointFile + " (only --max-steps, --threads, --quiet and the output cadences may change)");
  }
}

}  // namespace rdem
