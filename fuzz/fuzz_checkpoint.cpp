// Fuzz target: a checkpoint (io/checkpoint), decoded and resumed as `rdem run --resume` and
// `rdem compact --resume` do: the saved options give the case, the simulation is set up from
// it, the saved state restored and a few steps taken. The checksum is recomputed over the
// mutated bytes first, so that mutations reach the decoder's checks of the content instead
// of stopping at the checksum (a damaged file is refused there: tested in tests/io).
#include <cstring>

#include <nlohmann/json.hpp>

#include "fuzz_target.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/input_error.hpp"
#include "run/compaction_options.hpp"
#include "simulation/compaction_case.hpp"
#include "simulation/setup.hpp"

namespace {

/// The case a checkpoint's options describe, without its grains (they come from the state).
rdem::CaseDescription caseOf(const rdem::Checkpoint& c) {
  using namespace rdem;
  if (c.command == "compact") {
    CompactionOptions o = CompactionOptions::fromJson(c.options, "fuzz.bin");
    CaseDescription d = compactionCase(o.toRun(o.alpha, o.seed, "/nonexistent").settings);
    d.insertions.clear();
    return d;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(c.options);
    CaseDescription d = readCaseText(j.at("case").get<std::string>(), "fuzz.bin (its case)");
    d.grains.clear();
    d.insertions.clear();
    return d;
  } catch (const nlohmann::json::exception& e) {
    throw InputError("fuzz.bin", 0, "options", e.what());  // as `rdem run --resume` does
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace rdem;
  if (size > 4 * fuzz::kMaxInput || size < 16) return 0;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::uint64_t sum = checkpointChecksum(bytes.data(), size - 8);
  std::memcpy(bytes.data() + size - 8, &sum, 8);
  try {
    const Checkpoint checkpoint = decodeCheckpoint(bytes, "fuzz.bin");
    const CaseDescription c = caseOf(checkpoint);
    if (c.shapes.empty() || checkpoint.simulation.grains.size() > 2000) return 0;
    Simulation sim;
    setUpSimulation(c, sim);
    sim.restore(checkpoint.simulation);
    for (int n = 0; n < 3; ++n) sim.step();
  } catch (const InputError&) {
  } catch (const SimulationError&) {
  } catch (const std::invalid_argument&) {  // Simulation::restore's refusals, printed with the file
  }
  return 0;
}
