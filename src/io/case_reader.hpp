// Read a simulation case from a TOML file (every key is documented in the README, with
// its default and unit). All validation happens here, before anything is written: bad
// input raises InputError naming the file, line and key.
#pragma once

#include <string>

#include "simulation/case_description.hpp"

namespace rdem {

CaseDescription readCaseFile(const std::string& path);
/// A case held in memory (a checkpoint's); `name` stands for the file in error messages,
/// and relative shape paths are taken from the working directory.
CaseDescription readCaseText(const std::string& text, const std::string& name);

}  // namespace rdem
