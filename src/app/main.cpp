// The rdem executable. libgomp reads how its threads wait from the environment when it is
// loaded, before main: when the user has not chosen, main sets rdem's choice
// (app/thread_waiting.hpp) and starts itself again with it, once. Started by an MPI launcher,
// it runs on the launch's ranks (app/ranks.hpp).
#include "app/cli.hpp"
#include "app/ranks.hpp"
#include "app/thread_waiting.hpp"

int main(int argc, char** argv) {
  rdem::restartWithThreadWaitingChosen(argv);
  const rdem::RankSession ranks(argc, argv);
  return rdem::runCommandLine(argc, argv);
}
