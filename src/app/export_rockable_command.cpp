// rdem export-rockable CASE --out DIR: the state a case describes (an rdem state file, any
// TOML case — its random insertions done — or a Rockable conf) written as a Rockable run
// folder, DIR/conf0 + DIR/shapes.shp + DIR/drivingSystem.txt, to run the same system in
// Rockable (or ExaDEM) and compare.
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "io/case_format.hpp"
#include "io/input_error.hpp"
#include "io/rockable/rockable_export.hpp"
#include "simulation/setup.hpp"

namespace rdem {
namespace {

struct ExportOptions {
  std::string caseFile, outDirectory, format = "auto";
  bool quiet = false;
};

int exportRockable(const ExportOptions& options) {
  RockableExport exported;
  try {
    const LoadedCase loaded = readCase(options.caseFile, caseFormatFromName(options.format));
    for (const std::string& w : loaded.warnings) std::cerr << "rdem: warning: " << w << "\n";
    Simulation sim;
    setUpSimulation(loaded.description, sim);
    sim.initialize();  // the time step, the skin and the accelerations the conf holds
    exported = makeRockableExport(sim, loaded.description);
  } catch (const InputError& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const SimulationError& e) {
    std::cerr << "rdem: error: " << options.caseFile << ": the state is not admissible: " << e.what() << std::endl;
    return kExitBadInput;
  }
  for (const std::string& d : exported.dropped) std::cerr << "rdem: warning: Rockable export: dropped " << d << "\n";
  std::vector<std::string> written;
  try {
    written = writeRockableExport(options.outDirectory, exported);
  } catch (const std::exception& e) {
    std::cerr << "rdem: error: " << e.what() << std::endl;
    return kExitBadInput;
  }
  if (!options.quiet)
    for (const std::string& path : written) std::cout << "rdem: wrote " << path << "\n";
  return kExitSuccess;
}

}  // namespace

Command addExportRockableCommand(CLI::App& app) {
  auto* c = app.add_subcommand(
      "export-rockable", "write the state of a case (e.g. a state.toml rdem wrote) as a Rockable conf0 + shapes.shp");
  auto options = std::make_shared<ExportOptions>();
  c->add_option("case", options->caseFile, "the case or state file (TOML, or a Rockable conf)")->required();
  c->add_option("--out", options->outDirectory, "the folder to write conf0, shapes.shp and drivingSystem.txt into")
      ->required();
  c->add_option("--format", options->format, "auto, toml or rockable (as for run)");
  c->add_flag("--quiet", options->quiet, "print nothing but errors and warnings");
  return {c, [options]() { return exportRockable(*options); }};
}

}  // namespace rdem
