// Fuzz target: a Rockable shape library (.shp, io/rockable/shp_format), parsed and each shape
// made ready (principal frame, mass properties) as `rdem run` does for a case that names it.
#include <sstream>

#include "fuzz_target.hpp"
#include "io/input_error.hpp"
#include "io/rockable/shp_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace rdem;
  if (size > fuzz::kMaxInput) return 0;
  try {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    parseShapeLibrary(in, "fuzz.shp");
  } catch (const InputError&) {
  }
  return 0;
}
