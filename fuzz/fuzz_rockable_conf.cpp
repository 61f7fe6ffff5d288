// Fuzz target: a Rockable conf (io/rockable/rockable_conf), parsed and imported into a case
// (io/rockable/rockable_import) against a fixed shape library, as `rdem run conf0` does.
#include <fstream>
#include <sstream>

#include "fuzz_target.hpp"
#include "io/input_error.hpp"
#include "io/rockable/rockable_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace rdem;
  if (size > rdem::fuzz::kMaxInput) return 0;
  // The shapes the seed confs name (fuzz/rockable_library.shp).
  static const std::vector<ShapeLibraryEntry> library = [] {
    std::ifstream in(RDEM_FUZZ_DIR "/rockable_library.shp");
    return parseShapeLibraryEntries(in, "rockable_library.shp");
  }();
  try {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    const RockableConf conf = parseRockableConf(in, "fuzz.conf");
    importRockableConf(conf, library, "lib.shp", {}, "");
  } catch (const InputError&) {
  }
  return 0;
}
