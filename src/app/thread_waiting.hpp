// How OpenMP threads wait at the end of a parallel region (libgomp): they spin for
// GOMP_SPINCOUNT iterations, then sleep. libgomp's default (300 000 spins, about a
// millisecond) keeps a step's many short regions fast on an idle machine, but on a machine
// shared with other processes a thread spinning while its partner waits for a core wastes
// that core: 2 threads ran 3-8 x slower than idle (BENCHMARKS.md, "A loaded machine").
// Unless the user chose (OMP_WAIT_POLICY or GOMP_SPINCOUNT set), rdem looks at the machine
// when it starts: alone, its threads spin kSpinCount times (a few microseconds: as fast as
// the default); with other tasks runnable, they sleep at once (OMP_WAIT_POLICY=passive),
// which costs about 40 % of a step's time on an idle machine but degrades with the CPU given.
#pragma once

namespace rdem {

inline constexpr const char* kSpinCount = "1000";

/// The environment variable and value rdem sets, given the tasks runnable on the machine
/// besides this process (/proc/stat's procs_running less one).
struct ThreadWaiting {
  const char* variable;
  const char* value;
};
ThreadWaiting chooseThreadWaiting(int otherRunnableTasks);

/// Runnable tasks on the machine besides this process now (0 when /proc/stat cannot say).
int otherRunnableTasks();

/// When neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set: sets rdem's choice and executes
/// /proc/self/exe again with the same arguments (libgomp, already loaded, read its
/// environment before main). Returns when the user chose, or when the exec failed (then
/// the run goes on with libgomp's default). The Python package makes the same choice
/// before it imports its extension.
void restartWithThreadWaitingChosen(char** argv);

}  // namespace rdem
