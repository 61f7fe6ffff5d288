// The progress report of long runs: in a pipe, plain lines with step, time, phi, E_kin/E_el,
// contacts, steps per second and the time left; on a terminal (a pseudo-terminal made by
// script(1)), one line rewritten in place; with --quiet, nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/run_rdem.hpp"
#include "support/scratch_directory.hpp"

namespace {

class Progress : public rdem::support::ScratchDirectoryTest {
 protected:
  std::string compact(const std::string& extra) const {
    return "compact --shape sphere --np 200 --seed 1 --max-steps 2000 --out " + (dir_ / "out").string() + " " + extra;
  }
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_F(Progress, InAPipePlainLinesWithEveryField) {
  const auto o = rdem::support::runRdem(compact("--progress-interval 0.001"));
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_GE(count(o.stderrText, "\nstep "), 5) << o.stderrText;
  for (const char* field : {"  t ", "  phi ", "  Ekin/Eel ", "  contacts ", " steps/s", " left"})
    EXPECT_NE(o.stderrText.find(field), std::string::npos) << field << " missing in\n" << o.stderrText;
  EXPECT_EQ(o.stderrText.find('\r'), std::string::npos);
}

TEST_F(Progress, OnATerminalOneLineRewrittenInPlace) {
  const std::string log = (dir_ / "terminal.txt").string();
  const std::string command =
      "script -qec '" + std::string(RDEM_BINARY) + " " + compact("") + "' " + log + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_GE(count(text.str(), "\r\033[K"), 1) << text.str();
}

TEST_F(Progress, QuietSaysNothing) {
  const auto o = rdem::support::runRdem(compact("--progress-interval 0.001 --quiet"));
  ASSERT_EQ(o.exitCode, 0);
  EXPECT_EQ(o.stderrText, "");
}

TEST_F(Progress, RunShowsTheTimeLeft) {
  std::ifstream in(std::string(RDEM_SOURCE_DIR) + "/examples/hexapods_in_a_box/case.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string c = text.str();
  c.replace(c.find("duration = 0.5"), 14, "duration = 0.02");
  const std::string file = write(c, "case.toml");
  const auto o = rdem::support::runRdem("run " + file + " --progress-interval 0.001 --out " + (dir_ / "run").string());
  ASSERT_EQ(o.exitCode, 0) << o.stderrText;
  EXPECT_GE(count(o.stderrText, "\nstep "), 2) << o.stderrText;
  EXPECT_NE(o.stderrText.find(" left"), std::string::npos) << o.stderrText;
}
