#include "app/thread_waiting.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace rdem {

ThreadWaiting chooseThreadWaiting(int otherRunnableTasks) {
  if (otherRunnableTasks > 0) return {"OMP_WAIT_POLICY", "passive"};
  return {"GOMP_SPINCOUNT", kSpinCount};
}

int otherRunnableTasks() {
  std::ifstream in("/proc/stat");
  std::string word;
  long running = 0;
  while (in >> word)
    if (word == "procs_running" && in >> running) break;
  return running > 1 ? static_cast<int>(running - 1) : 0;
}

void restartWithThreadWaitingChosen(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  const ThreadWaiting choice = chooseThreadWaiting(otherRunnableTasks());
  if (setenv(choice.variable, choice.value, 0) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure
}

}  // namespace rdem
