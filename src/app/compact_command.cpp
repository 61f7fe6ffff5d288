// rdem compact: the paper's radial compaction of Np grains of one shape under a constant
// pressure (section 3.2), with the packing analysis of section 4 in DIR/summary.json.
// Every option is checked before any work is done.
#include <iostream>
#include <memory>
#include <omp.h>

#include "app/commands.hpp"
#include "app/compaction_options.hpp"
#include "app/compaction_run.hpp"
#include "io/input_error.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

Command addCompactCommand(CLI::App& app) {
  auto* c = app.add_subcommand("compact", "radial compaction under constant pressure (paper, section 3.2)");
  auto options = std::make_shared<CompactionOptions>();
  options->addTo(*c, /*withAlphaList=*/false);
  return {c, [options]() {
            CompactionRun run;
            try {
              run = options->toRun(options->alpha, options->seed, options->outDirectory);
            } catch (const InputError& e) {
              std::cerr << "rdem: error: " << e.what() << std::endl;
              return kExitBadInput;
            }
            omp_set_num_threads(run.threads);
            try {
              const CompactionSummary s = runCompaction(run);
              if (!run.quiet) std::cout << toJson(s);
            } catch (const SimulationError& e) {
              std::cerr << "\nrdem: compaction stopped: " << e.what() << std::endl;
              return kExitSimulationFailed;
            } catch (const std::exception& e) {
              std::cerr << "rdem: error: " << e.what() << std::endl;
              return kExitBadInput;
            }
            return kExitSuccess;
          }};
}

}  // namespace rdem
