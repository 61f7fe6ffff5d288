#include "run/interrupt.hpp"

#include <csignal>

#include "io/checkpoint.hpp"

namespace rdem {
namespace {

volatile std::sig_atomic_t received = 0;

void recordSignal(int signalNumber) { received = signalNumber; }

}  // namespace

void installInterruptHandlers() {
  received = 0;
  struct sigaction action {};
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the handler runs once; the next signal takes the default action.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

ScopedInterruptHandlers::ScopedInterruptHandlers() {
  sigaction(SIGINT, nullptr, &previousInterrupt_);
  sigaction(SIGTERM, nullptr, &previousTerminate_);
  installInterruptHandlers();
}

ScopedInterruptHandlers::~ScopedInterruptHandlers() {
  sigaction(SIGINT, &previousInterrupt_, nullptr);
  sigaction(SIGTERM, &previousTerminate_, nullptr);
}

int pendingInterrupt() { return received; }

std::string interruptedMessage(int signalNumber, long step, const std::string& directory, const std::string& command) {
  return "interrupted by signal " + std::to_string(signalNumber) + " at step " + std::to_string(step) +
         "; the run is saved in " + checkpointPath(directory) + " and `rdem " + command + " --resume " + directory +
         "` continues it";
}

}  // namespace rdem
