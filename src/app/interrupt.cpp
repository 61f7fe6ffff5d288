#include "app/interrupt.hpp"

#include <csignal>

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

int pendingInterrupt() { return received; }

}  // namespace rdem
