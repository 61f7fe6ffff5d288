#include "io/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

namespace rdem {
namespace {

// The lock files this process holds: flock(2) locks belong to an open file description, so
// a second open and flock of the same file in one process would wait for itself.
std::mutex heldMutex;
std::set<std::string>& held() {
  static std::set<std::string> files;
  return files;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& directory, void (*onWait)(const std::string&)) {
  namespace fs = std::filesystem;
  fs::create_directories(directory);
  const std::string file = (fs::canonical(directory) / ".rdem.lock").string();
  {
    std::lock_guard<std::mutex> guard(heldMutex);
    if (held().count(file)) return;  // taken already by this process: nothing to release
  }
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(file + ": cannot open the folder's lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (onWait) onWait(directory);
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd_);
      throw std::runtime_error(file + ": cannot take the folder's lock: " + why);
    }
  }
  std::lock_guard<std::mutex> guard(heldMutex);
  held().insert(file);
  key_ = file;
}

DirectoryLock::~DirectoryLock() {
  if (key_.empty()) return;
  {
    std::lock_guard<std::mutex> guard(heldMutex);
    held().erase(key_);
  }
  ::close(fd_);  // releases the lock
}

}  // namespace rdem
