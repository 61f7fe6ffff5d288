// A case given in either format rdem reads: its own TOML case (io/case_reader.hpp) or a
// Rockable configuration file (io/rockable/rockable_import.hpp). `Automatic` recognises a Rockable
// conf by its first word, `Rockable`; anything else is read as TOML.
#pragma once

#include <string>
#include <vector>

#include "simulation/case_description.hpp"

namespace rdem {

enum class CaseFormat { Automatic, Toml, Rockable };

/// "auto", "toml" or "rockable" (the --format option); else InputError naming the option.
CaseFormat caseFormatFromName(const std::string& name);

struct LoadedCase {
  CaseDescription description;
  std::vector<std::string> warnings;  ///< what a Rockable conf held that rdem ignores
  std::string timeStepKey;            ///< how the file names the time step, for messages
};

LoadedCase readCase(const std::string& path, CaseFormat format);

}  // namespace rdem
