// Ctrl-C (SIGINT) and SIGTERM as a request to stop cleanly. The commands that run long
// loops install the handlers; the loops poll pendingInterrupt() once per step, save what
// lets the run resume, and exit with 128 + the signal. The handler only records the signal
// (async-signal-safe) and restores the default action, so a second signal ends the process
// at once, as if no handler had been installed.
#pragma once

#include <signal.h>

#include <stdexcept>
#include <string>

namespace rdem {

/// Install the SIGINT and SIGTERM handlers (again after a signal was taken).
void installInterruptHandlers();

/// The handlers installed for its lifetime and the previous ones put back after: a host
/// with its own (Python's KeyboardInterrupt) gets them back when the run is over.
class ScopedInterruptHandlers {
 public:
  ScopedInterruptHandlers();
  ~ScopedInterruptHandlers();
  ScopedInterruptHandlers(const ScopedInterruptHandlers&) = delete;
  ScopedInterruptHandlers& operator=(const ScopedInterruptHandlers&) = delete;

 private:
  struct sigaction previousInterrupt_ {
  }, previousTerminate_{};
};

/// 0, or the number of the first signal received since the handlers were installed.
int pendingInterrupt();

/// What a stopped run says: the signal, the step, and the command that continues it.
std::string interruptedMessage(int signalNumber, long step, const std::string& directory, const std::string& command);

/// Thrown by a loop that stopped on a signal after saving its checkpoint.
struct Interrupted : std::runtime_error {
  Interrupted(int signalNumber, const std::string& what) : std::runtime_error(what), signal(signalNumber) {}
  int signal;
  /// The shell's convention for a process ended by a signal.
  int exitCode() const { return 128 + signal; }
};

}  // namespace rdem
