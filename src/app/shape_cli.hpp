// The shape's options on a command line (--shape NAME with its sizes, or --shape-file F.shp
// --name NAME), for the sub-commands that need a shape; run/shape_options.hpp checks them.
#pragma once

#include <CLI/CLI.hpp>

#include "run/shape_options.hpp"

namespace rdem {

/// withAlpha = false leaves --alpha to the caller (a sweep takes a list).
void addShapeOptions(CLI::App& command, ShapeOptions& options, bool withAlpha = true);

}  // namespace rdem
