#include "app/cli.hpp"

#include <iostream>
#include <vector>

#include "app/commands.hpp"

namespace rdem {

int runCommandLine(int argc, char** argv) {
  CLI::App app{"rdem: discrete element simulation of rigid R-shape grains (sphero-polyhedra)"};
  app.require_subcommand(1);
  const std::vector<Command> commands = {addRunCommand(app), addShapeInfoCommand(app), addCompactCommand(app),
                                         addSweepCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitBadInput;
  }
  for (const Command& c : commands)
    if (c.command->parsed()) return c.run();
  return kExitBadInput;
}

}  // namespace rdem
