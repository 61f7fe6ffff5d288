// app/thread_waiting.hpp: unless the user chose, rdem's threads spin kSpinCount times on an
// idle machine and sleep at once when other tasks are runnable. libgomp prints the values it
// runs with (OMP_DISPLAY_ENV=verbose) when it is loaded: the last block printed is the one of
// the process that runs the command.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "app/thread_waiting.hpp"

namespace {

/// What libgomp printed last for `name` (OMP_WAIT_POLICY or GOMP_SPINCOUNT).
std::string runWith(const std::string& environment, const std::string& name) {
  const std::string command = environment + " OMP_DISPLAY_ENV=verbose " RDEM_BINARY " --help 2>&1 >/dev/null";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[512];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) out += buffer;
  if (pipe) pclose(pipe);
  const std::string key = name + " = '";
  const size_t at = out.rfind(key);
  if (at == std::string::npos) return "";
  const size_t from = at + key.size();
  return out.substr(from, out.find('\'', from) - from);
}

TEST(ThreadWaiting, AloneTheThreadsSpinBrieflyWithOthersRunnableTheySleep) {
  EXPECT_STREQ(rdem::chooseThreadWaiting(0).variable, "GOMP_SPINCOUNT");
  EXPECT_STREQ(rdem::chooseThreadWaiting(0).value, rdem::kSpinCount);
  EXPECT_STREQ(rdem::chooseThreadWaiting(1).variable, "OMP_WAIT_POLICY");
  EXPECT_STREQ(rdem::chooseThreadWaiting(1).value, "passive");
}

TEST(ThreadWaiting, TheExecutableRunsWithItsChoiceUnlessTheUserChose) {
  // Which of the two depends on what else runs now (ctest -j runs other tests).
  const std::string spin = runWith("env -u GOMP_SPINCOUNT -u OMP_WAIT_POLICY", "GOMP_SPINCOUNT");
  const std::string policy = runWith("env -u GOMP_SPINCOUNT -u OMP_WAIT_POLICY", "OMP_WAIT_POLICY");
  EXPECT_TRUE(spin == rdem::kSpinCount || (policy == "PASSIVE" && spin == "0")) << spin << " " << policy;
  EXPECT_EQ(runWith("env -u OMP_WAIT_POLICY GOMP_SPINCOUNT=77", "GOMP_SPINCOUNT"), "77");
  EXPECT_EQ(runWith("env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=active", "OMP_WAIT_POLICY"), "ACTIVE");
}

}  // namespace
