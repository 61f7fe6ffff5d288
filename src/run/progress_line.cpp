#include "run/progress_line.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace rdem {

ProgressLine::ProgressLine(bool quiet, double logInterval)
    : quiet_(quiet),
      terminal_(isatty(fileno(stderr)) != 0),
      interval_(terminal_ ? 0.5 : logInterval),
      last_(Clock::now()) {}

bool ProgressLine::due(Clock::time_point now) const {
  return !quiet_ && std::chrono::duration<double>(now - last_).count() >= interval_;
}

void ProgressLine::show(Clock::time_point now, const std::string& line) {
  if (quiet_) return;
  last_ = now;
  shown_ = true;
  if (terminal_)
    std::cerr << "\r\033[K" << line << std::flush;
  else
    std::cerr << line << std::endl;
}

void ProgressLine::end() const {
  if (!quiet_ && terminal_ && shown_) std::cerr << "\n";
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  std::ostringstream s;
  const long total = std::lround(seconds);
  if (total >= 3600) {
    s << total / 3600 << " h " << (total % 3600) / 60 << " min";
  } else if (total >= 60) {
    s << total / 60 << " min " << total % 60 << " s";
  } else {
    s << total << " s";
  }
  return s.str();
}

}  // namespace rdem
