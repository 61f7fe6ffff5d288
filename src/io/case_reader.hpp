// Read a simulation case from a TOML file (every key is documented in the README, with
// its default and unit). All validation happens here, before anything is written: bad
// input raises InputError naming the file, line and key.
#pragma once

#include <string>

#include "simulation/case_description.hpp"

namespace rdem {

CaseDescription readCaseFile(const std::string& path);

}  // namespace rdem
