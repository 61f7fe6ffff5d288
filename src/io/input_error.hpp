// The one error type for bad user input (case files, shape files, command-line values).
// Its message always names the file, the line (0 when not known) and the key, so that the
// CLI can print it as is and exit with code 2 before anything is written.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace rdem {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(compose(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)),
        message_(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  /// What is wrong, without the file, line and key.
  const std::string& message() const { return message_; }

 private:
  static std::string compose(const std::string& file, int line, const std::string& key, const std::string& message) {
    std::ostringstream s;
    s << (file.empty() ? std::string("<input>") : file);
    if (line > 0) s << ':' << line;
    s << ": ";
    if (!key.empty()) s << "key '" << key << "': ";
    s << message;
    return s.str();
  }
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace rdem
