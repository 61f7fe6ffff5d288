// Starting ParaView's Python (pvpython, Debian package paraview) from rdem and its tests.
// Debian's ParaView renders through X even off screen, so without $DISPLAY it is started
// by tools/offscreen.sh under a private Xvfb (package xvfb), which picks a free display
// itself: xvfb-run -a races with servers starting or stopping beside it.
#pragma once

#include <optional>
#include <string>

namespace rdem {

/// True when `program` is an executable file in one of $PATH's folders.
bool onPath(const std::string& program);

/// The command prefix that runs a pvpython script here ("pvpython", or "sh .../offscreen.sh
/// pvpython" without a display), or nothing when pvpython is not installed.
std::optional<std::string> pvpythonCommand();

/// A string as one single-quoted shell word.
std::string shellQuoted(const std::string& text);

}  // namespace rdem
