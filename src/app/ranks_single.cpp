// app/ranks.hpp without MPI: one process.
#include <iostream>

#include "app/ranks.hpp"

namespace rdem {

RankSession::RankSession(int&, char**&) {}
RankSession::~RankSession() = default;
int rankCount() { return 1; }
int thisRank() { return 0; }
int largestOverRanks(int value) { return value; }
std::unique_ptr<SteppedSystem> steppedSystemOf(Simulation& sim) { return std::make_unique<LocalSystem>(sim); }

int endEveryRank(int exitCode, const std::string& message) {
  std::cerr << message << std::endl;
  return exitCode;
}

}  // namespace rdem
