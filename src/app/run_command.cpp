// rdem run CASE.toml: read and check the case, build the system, integrate for the
// requested duration, write the time series and the final state.
#include <omp.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "analysis/contact_counts.hpp"
#include "app/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/case_reader.hpp"
#include "io/input_error.hpp"
#include "io/state_writer.hpp"
#include "io/timeseries_writer.hpp"
#include "io/vtk_frame_writer.hpp"
#include "simulation/setup.hpp"

namespace rdem {
namespace {

struct RunOptions {
  std::string caseFile, outDirectory;
  bool quiet = false;
  int threads = 0;
  long vtkEvery = -1;      ///< -1: [output] vtk_every of the case
  int vtkResolution = -1;  ///< -1: [output] vtk_resolution of the case
};

int runCase(const RunOptions& options) {
  if (options.threads < 0) {
    std::cerr << "rdem: error: <command line>: option '--threads': must be >= 1" << std::endl;
    return kExitBadInput;
  }
  const auto badOption = [](const char* option, const std::string& why) {
    std::cerr << "rdem: error: <command line>: option '" << option << "': " << why << std::endl;
    return kExitBadInput;
  };
  if (options.vtkEvery < -1) return badOption("--vtk-every", "must be >= 0");
  if (options.vtkResolution != -1 &&
      (options.vtkResolution < kMinimumMeshResolution || options.vtkResolution > kMaximumMeshResolution))
    return badOption("--vtk-resolution", "must be in [" + std::to_string(kMinimumMeshResolution) + ", " +
                                             std::to_string(kMaximumMeshResolution) + "]");
  if (options.threads > 0) omp_set_num_threads(options.threads);
  CaseDescription c;
  Simulation sim;
  std::string directory;
  std::optional<VtkFrameWriter> vtk;  // frames at the start, every vtk_every steps, at the end
  try {
    c = readCaseFile(options.caseFile);
    if (options.vtkEvery >= 0) c.output.vtkEvery = options.vtkEvery;
    if (options.vtkResolution != -1) c.output.vtkResolution = options.vtkResolution;
    directory = options.outDirectory.empty() ? c.output.directory : options.outDirectory;
    setUpSimulation(c, sim);
    if (c.timeStep > 0.0 && c.timeStep > sim.shortestCollisionTime() / 10.0)
      std::cerr << "rdem: warning: " << options.caseFile << ": key 'simulation.time_step': " << c.timeStep
                << " is more than a tenth of the shortest collision time " << sim.shortestCollisionTime()
                << "; contacts will be poorly resolved (the default is a 25th)\n";
    sim.initialize();
    prepareOutputDirectory(directory);
    if (c.output.vtkEvery > 0)
      vtk.emplace((std::filesystem::path(directory) / "vtk").string(), sim, c.output.vtkEvery, c.output.vtkResolution);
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
  if (vtk) vtk->write(sim);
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
      if (vtk) vtk->writeIfDue(sim);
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
  if (vtk) vtk->write(sim);
  writeState(path("final_state.toml"), sim, c);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet) {
    const ContactCounts n = countContacts(sim);
    std::cout << "rdem: done, t = " << sim.time() << " after " << sim.stepCount() << " steps in " << elapsed << " s\n"
              << "  kinetic energy " << sim.kineticEnergy() << ", elastic energy " << sim.elasticEnergy() << "\n"
              << "  contacts: " << n.grainGrain << " between grains (vertex-vertex " << n.of(ContactKind::VertexVertex)
              << ", vertex-edge " << n.of(ContactKind::VertexEdge) << ", vertex-face " << n.of(ContactKind::VertexFace)
              << ", edge-edge " << n.of(ContactKind::EdgeEdge) << "), " << n.grainWall << " with walls\n"
              << "  wrote " << path("timeseries.csv") << " and " << path("final_state.toml") << std::endl;
  }
  return kExitSuccess;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto* c = app.add_subcommand("run", "run a simulation described by a TOML case file");
  auto options = std::make_shared<RunOptions>();
  c->add_option("case", options->caseFile, "the case file (TOML; see the README for its keys)")->required();
  c->add_option("--out", options->outDirectory, "output directory (default: [output] directory of the case)");
  c->add_flag("--quiet", options->quiet, "print nothing but errors");
  c->add_option("--threads", options->threads, "OpenMP threads (default 1, or OMP_NUM_THREADS); results do not depend on it");
  c->add_option("--vtk-every", options->vtkEvery, "steps between VTK frames in DIR/vtk (default: [output] vtk_every; 0: none)");
  c->add_option("--vtk-resolution", options->vtkResolution,
                "segments around a grain's spheres and cylinders in VTK frames (default: [output] vtk_resolution)");
  return {c, [options]() { return runCase(*options); }};
}

}  // namespace rdem
