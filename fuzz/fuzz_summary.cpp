// Fuzz target: a compaction summary (io/compaction_summary), read as `rdem sweep` reads the
// summaries of the points it already has.
#include <stdexcept>

#include "fuzz_target.hpp"
#include "io/compaction_summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace rdem;
  if (size > fuzz::kMaxInput) return 0;
  try {
    readSummary(fuzz::asFile(data, size, ".json"));
  } catch (const std::runtime_error&) {  // its documented refusal, naming the file
  }
  return 0;
}
