// Starting ParaView's Python (pvpython, Debian package paraview) from rdem and its tests.
// Debian's ParaView renders through X even off screen, so without $DISPLAY it is started
// under xvfb-run (package xvfb: a virtual X server for the duration of the command).
#pragma once

#include <optional>
#include <string>

namespace rdem {

/// True when `program` is an executable file in one of $PATH's folders.
bool onPath(const std::string& program);

/// The command prefix that runs a pvpython script here ("pvpython", or "xvfb-run ... pvpython"
/// without a display), or nothing when pvpython is not installed.
std::optional<std::string> pvpythonCommand();

/// A string as one single-quoted shell word.
std::string shellQuoted(const std::string& text);

}  // namespace rdem
