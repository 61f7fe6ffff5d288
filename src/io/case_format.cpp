#include "io/case_format.hpp"

#include "io/case_reader.hpp"
#include "io/input_error.hpp"
#include "io/rockable/rockable_conf.hpp"
#include "io/rockable/rockable_import.hpp"

namespace rdem {

CaseFormat caseFormatFromName(const std::string& name) {
  if (name == "auto") return CaseFormat::Automatic;
  if (name == "toml") return CaseFormat::Toml;
  if (name == "rockable") return CaseFormat::Rockable;
  throw InputError("<command line>", 0, "--format", "'" + name + "' is not a format (auto, toml or rockable)");
}

LoadedCase readCase(const std::string& path, CaseFormat format) {
  const bool rockable =
      format == CaseFormat::Rockable || (format == CaseFormat::Automatic && startsLikeRockableConf(path));
  if (!rockable) return {readCaseFile(path), {}, "simulation.time_step"};
  RockableImport imported = readRockableConf(path);
  return {std::move(imported.description), std::move(imported.warnings), "dt"};
}

}  // namespace rdem
