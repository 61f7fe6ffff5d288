// An output folder taken by one process at a time: an advisory lock (flock(2)) on DIR/.rdem.lock,
// held while a run or a sweep point works in DIR, so that two commands given the same folder
// (two sweeps, a plan's line run twice) do not write it together: the second waits, then
// finds the first's results. The kernel releases the lock when the process ends, killed or
// not; the empty file stays. Taking it again in the process that holds it is a no-op.
#pragma once

#include <string>

namespace rdem {

class DirectoryLock {
 public:
  /// Creates DIR if needed and takes its lock; when another process holds it, calls
  /// onWait(DIR) once (if given) and waits. Throws std::runtime_error when the lock file
  /// cannot be opened.
  explicit DirectoryLock(const std::string& directory, void (*onWait)(const std::string&) = nullptr);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  std::string key_;  ///< the lock file's canonical path; empty when the process held it already
  int fd_ = -1;
};

}  // namespace rdem
