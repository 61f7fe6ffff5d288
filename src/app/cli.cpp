#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

namespace rdem {

int runCommandLine(int argc, char** argv) {
  CLI::App app{"rdem: discrete element simulation of rigid R-shape grains"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return 0;
}

}  // namespace rdem
