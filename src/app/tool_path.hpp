// Where the commands find the scripts they start (tools/render.py, tools/figure4.py,
// tools/offscreen.sh): $RDEM_TOOLS_DIR when set, else share/rdem/tools beside the binary (the
// build tree) or under its prefix (an installed rdem: <prefix>/bin/rdem and
// <prefix>/share/rdem/tools). The binary holds no path of the source tree.
#pragma once

#include <string>

namespace rdem {

/// The path of tool `name`; throws std::runtime_error naming the folders searched when it is
/// in none of them.
std::string toolPath(const std::string& name);

}  // namespace rdem
