#include "app/cli.hpp"

#include <omp.h>

#include <cstdlib>
#include <iostream>
#include <vector>

#include "app/commands.hpp"
#include "app/ranks.hpp"

namespace rdem {

int runCommandLine(int argc, char** argv) {
  // One thread unless asked (--threads, or OMP_NUM_THREADS): results never depend on it,
  // and a user running several rdem side by side should not oversubscribe the cores.
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);
  CLI::App app{"rdem: discrete element simulation of rigid R-shape grains (sphero-polyhedra)"};
  app.require_subcommand(1);
  const std::vector<Command> commands = {addRunCommand(app),   addShapeInfoCommand(app),      addCompactCommand(app),
                                         addSweepCommand(app), addExportRockableCommand(app), addRenderCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitBadInput;
  }
  for (const Command& c : commands) {
    if (!c.command->parsed()) continue;
    if (rankCount() > 1 && !c.overRanks) {
      std::cerr << "rdem: error: <command line>: 'rdem " << c.command->get_name()
                << "' does not run on several MPI ranks (" << rankCount()
                << " launched); run it as one process, or use 'rdem run'" << std::endl;
      return kExitBadInput;
    }
    return c.run();
  }
  return kExitBadInput;
}

}  // namespace rdem
