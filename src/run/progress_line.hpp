// The progress report of a long run: on a terminal, one line rewritten in place every
// half second; in a log file or a pipe, a plain line every `logInterval` seconds; nothing
// with --quiet. Written to stderr, so that stdout stays the command's result.
#pragma once

#include <chrono>
#include <string>

namespace rdem {

class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;
  ProgressLine(bool quiet, double logInterval);
  /// Time for a new line?
  bool due(Clock::time_point now) const;
  void show(Clock::time_point now, const std::string& line);
  /// Ends the rewritten line (on a terminal), so that what follows starts on its own.
  void end() const;
  bool quiet() const { return quiet_; }

 private:
  bool quiet_, terminal_;
  double interval_;
  Clock::time_point last_;
  bool shown_ = false;
};

/// "1 h 05 min", "3 min 20 s", "12 s": a duration for people.
std::string formatDuration(double seconds);

}  // namespace rdem
