// What `--resume DIR` lets the command line change, shared by `rdem compact` and `rdem run`:
// how often things are written, how long it runs, how fast (threads) and how loudly; never
// the physics, which comes from the checkpoint's saved options.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace rdem {

/// Long names, without dashes.
const std::vector<std::string>& optionsChangeableOnResume();

/// Throws InputError naming the first option (or positional argument) given on `command`
/// that a resume may not change; `checkpointFile` is named in the message.
void refuseOptionsFixedByTheCheckpoint(const CLI::App& command, const std::string& checkpointFile);

}  // namespace rdem
