// Output files appear whole or not at all: they are written to a temporary file in the
// same directory, flushed, then renamed over the destination (rename is atomic on POSIX),
// so a crash or a kill never leaves a half-written result under the final name.
#pragma once

#include <fstream>
#include <string>

namespace rdem {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // discards the temporary file unless commit() was called
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flush, close and rename into place. Throws std::runtime_error on I/O failure.
  void commit();
  const std::string& temporaryPath() const { return temporary_; }

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Write a whole file atomically.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Create a directory (and its parents) and check that files can be created in it;
/// throws std::runtime_error saying why not.
void prepareOutputDirectory(const std::string& directory);

}  // namespace rdem
