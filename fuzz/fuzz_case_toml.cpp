// Fuzz target: a TOML case, read (io/case_reader) and, when it asks for at most a few hundred
// grains, set up, initialised and stepped a few times, as `rdem run CASE` does.
#include "fuzz_target.hpp"
#include "io/case_reader.hpp"
#include "io/input_error.hpp"
#include "simulation/setup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  using namespace rdem;
  if (size > fuzz::kMaxInput) return 0;
  try {
    const CaseDescription c = readCaseText(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    long grains = static_cast<long>(c.grains.size());
    for (const RandomInsertion& in : c.insertions) grains += in.count;
    if (grains > 200) return 0;
    Simulation sim;
    setUpSimulation(c, sim);
    if (c.timeStep > kLargestTimeStepFraction * sim.shortestCollisionTime()) return 0;  // refused by rdem run
    sim.initialize();
    for (int n = 0; n < 5; ++n) sim.step();
  } catch (const InputError&) {
  } catch (const SimulationError&) {
  }
  return 0;
}
