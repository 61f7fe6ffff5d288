// Invariant checks, as Box2D's B2_ASSERT and b2ValidateSolverSets: RDEM_ASSERT(condition,
// message) stops the program with the file, line and message when the condition is false;
// it is compiled in Debug builds and with RDEM_VALIDATE (CMake options; the macro
// RDEM_ENABLE_ASSERT), and costs nothing otherwise. kValidate (RDEM_VALIDATE, the macro
// RDEM_ENABLE_VALIDATE) turns on the costly checks that Simulation::step() runs after every
// step (Simulation::validate: contact groups, neighbour index, candidates, quaternions).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace rdem {

#if defined(RDEM_ENABLE_VALIDATE)
inline constexpr bool kValidate = true;
#else
inline constexpr bool kValidate = false;
#endif

[[noreturn]] inline void assertionFailed(const char* condition, const char* file, int line,
                                         const std::string& message) {
  std::fprintf(stderr, "rdem: internal error: %s:%d: assertion '%s' failed: %s\n", file, line, condition,
               message.c_str());
  std::abort();
}

}  // namespace rdem

#if defined(RDEM_ENABLE_ASSERT)
#define RDEM_ASSERT(condition, message) \
  ((condition) ? void(0) : ::rdem::assertionFailed(#condition, __FILE__, __LINE__, (message)))
#else
#define RDEM_ASSERT(condition, message) ((void)0)
#endif
