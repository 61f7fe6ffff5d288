// rdem run CASE: read and check the case (rdem's TOML, or a Rockable conf recognised by its
// first word), build the system, integrate for the requested duration, write the time
// series and the final state (also as a Rockable run folder with --rockable).
#include <omp.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "analysis/contact_counts.hpp"
#include "app/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/case_format.hpp"
#include "io/input_error.hpp"
#include "io/rockable_export.hpp"
#include "io/state_writer.hpp"
#include "io/timeseries_writer.hpp"
#include "simulation/setup.hpp"

namespace rdem {
namespace {

struct RunOptions {
  std::string caseFile, outDirectory, format = "auto";
  bool quiet = false, rockable = false;
  int threads = 0;
};

constexpr const char* kRockableSubdirectory = "rockable";

int runCase(const RunOptions& options) {
  if (options.threads < 0) {
    std::cerr << "rdem: error: <command line>: option '--threads': must be >= 1" << std::endl;
    return kExitBadInput;
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  CaseDescription c;
  Simulation sim;
  std::string directory, timeStepKey;
  try {
    LoadedCase loaded = readCase(options.caseFile, caseFormatFromName(options.format));
    c = std::move(loaded.description);
    timeStepKey = loaded.timeStepKey;
    for (const std::string& w : loaded.warnings) std::cerr << "rdem: warning: " << w << "\n";
    directory = options.outDirectory.empty() ? c.output.directory : options.outDirectory;
    setUpSimulation(c, sim);
    if (c.timeStep > 0.0 && c.timeStep > sim.shortestCollisionTime() / 10.0)
      std::cerr << "rdem: warning: " << options.caseFile << ": key '" << timeStepKey << "': " << c.timeStep
                << " is more than a tenth of the shortest collision time " << sim.shortestCollisionTime()
                << "; contacts will be poorly resolved (the default is a 25th)\n";
    sim.initialize();
    // The export checks its input (shape names) now, so that a refusal comes before any output.
    if (options.rockable) makeRockableExport(sim, c);
    prepareOutputDirectory(directory);
  } catch (const InputError& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const SimulationError& e) {
    std::cerr << "rdem: error: " << options.caseFile << ": the initial state is not admissible: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  }

  const auto path = [&](const char* name) { return (std::filesystem::path(directory) / name).string(); };
  TimeSeriesWriter series(path("timeseries.csv"), sim);
  series.write(sim);
  const long steps = static_cast<long>(std::ceil(c.duration / sim.timeStep() - 1e-9));
  if (!options.quiet)
    std::cout << "rdem: " << sim.grains().size() << " grains, " << sim.shapes().size() << " shape(s), time step "
              << sim.timeStep() << " (shortest collision time " << sim.shortestCollisionTime() << "), " << steps
              << " steps\n";
  const auto start = std::chrono::steady_clock::now();
  auto lastReport = start;
  try {
    for (long n = 0; n < steps; ++n) {
      sim.step();
      if ((n + 1) % c.output.every == 0 || n + 1 == steps) series.write(sim);
      const auto now = std::chrono::steady_clock::now();
      if (!options.quiet && std::chrono::duration<double>(now - lastReport).count() > 2.0) {
        lastReport = now;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        std::cout << "  step " << sim.stepCount() << "  t " << sim.time() << "  E_kin " << sim.kineticEnergy()
                  << "  E_el " << sim.elasticEnergy() << "  contacts " << sim.grainContacts().size() << "  "
                  << std::setprecision(3) << (n + 1) / elapsed << " steps/s" << std::setprecision(6) << std::endl;
      }
    }
  } catch (const SimulationError& e) {
    series.finish();
    std::cerr << "rdem: simulation stopped: " << e.what() << std::endl;
    return kExitSimulationFailed;
  }
  series.finish();
  writeState(path("final_state.toml"), sim, c);
  std::string rockableFiles;
  if (options.rockable) {
    const RockableExport exported = makeRockableExport(sim, c);
    for (const std::string& d : exported.dropped) std::cerr << "rdem: warning: Rockable export: dropped " << d << "\n";
    for (const std::string& p : writeRockableExport(path(kRockableSubdirectory), exported)) rockableFiles += ", " + p;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet) {
    const ContactCounts n = countContacts(sim);
    std::cout << "rdem: done, t = " << sim.time() << " after " << sim.stepCount() << " steps in " << elapsed << " s\n"
              << "  kinetic energy " << sim.kineticEnergy() << ", elastic energy " << sim.elasticEnergy() << "\n"
              << "  contacts: " << n.grainGrain << " between grains (vertex-vertex " << n.of(ContactKind::VertexVertex)
              << ", vertex-edge " << n.of(ContactKind::VertexEdge) << ", vertex-face " << n.of(ContactKind::VertexFace)
              << ", edge-edge " << n.of(ContactKind::EdgeEdge) << "), " << n.grainWall << " with walls\n"
              << "  wrote " << path("timeseries.csv") << ", " << path("final_state.toml") << rockableFiles << std::endl;
  }
  return kExitSuccess;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto* c = app.add_subcommand("run", "run a simulation described by a TOML case file or a Rockable conf");
  auto options = std::make_shared<RunOptions>();
  c->add_option("case", options->caseFile, "the case file (TOML, or a Rockable conf; see the README)")->required();
  c->add_option("--format", options->format,
                "auto (a file starting with the word Rockable is a Rockable conf), toml or rockable");
  c->add_flag("--rockable", options->rockable,
              "also write the final state as a Rockable run folder, DIR/rockable/{conf0,shapes.shp,drivingSystem.txt}");
  c->add_option("--out", options->outDirectory, "output directory (default: [output] directory of the case)");
  c->add_flag("--quiet", options->quiet, "print nothing but errors");
  c->add_option("--threads", options->threads, "OpenMP threads (default 1, or OMP_NUM_THREADS); results do not depend on it");
  return {c, [options]() { return runCase(*options); }};
}

}  // namespace rdem
