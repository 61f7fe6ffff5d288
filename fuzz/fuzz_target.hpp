// What every fuzz target shares: the input as a file (the readers take paths), and the
// contract they check. A reader of outside data may refuse its input only with an InputError
// (file, line, key: exit 2 from the command line) or, where the command line maps them to a
// clean exit too, SimulationError and std::invalid_argument from the set-up; anything else
// escaping (std::out_of_range, std::bad_alloc, a crash, a sanitizer report) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace rdem::fuzz {

/// Writes the input to this process's scratch file (same name every call) and returns it.
inline std::string asFile(const std::uint8_t* data, size_t size, const std::string& extension) {
  const std::string path = "/tmp/rdem_fuzz_" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// Inputs larger than this are skipped: the readers' cost is what the size says, not a finding.
inline constexpr size_t kMaxInput = 64 * 1024;

}  // namespace rdem::fuzz
