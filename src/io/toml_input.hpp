// Checked access to a TOML table for the case-file readers: every value is looked up by a
// known key, its type and range checked, and any problem (unknown key, wrong type, value
// out of range, missing key) becomes an InputError naming the file, the line and the
// dotted key ("shape[2].alpha"). Integers are accepted where numbers are expected.
#pragma once

#include <initializer_list>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <toml.hpp>

#include "geometry/math.hpp"
#include "io/input_error.hpp"

namespace rdem {

class TomlTable {
 public:
  TomlTable(const toml::value* table, std::shared_ptr<const toml::value> root, std::string file, std::string path);

  /// Refuse any key not listed.
  void allowOnly(std::initializer_list<const char*> keys) const;
  void allowOnly(const std::vector<std::string>& keys) const;
  bool has(const std::string& key) const;
  /// Line of the table itself (its header), or of one of its keys.
  int line() const;
  int line(const std::string& key) const;
  /// The dotted path of a key, for messages.
  std::string keyPath(const std::string& key) const;
  const std::string& file() const { return file_; }

  double number(const std::string& key) const;
  double number(const std::string& key, double defaultValue) const;
  /// A number in [lo, hi] (bounds open when the flags say so).
  double number(const std::string& key, double defaultValue, double lo, double hi, bool loIncluded = true,
                bool hiIncluded = true) const;
  /// An integer in [minimum, maximum].
  long integer(const std::string& key, long defaultValue, long minimum,
               long maximum = std::numeric_limits<long>::max()) const;
  bool boolean(const std::string& key, bool defaultValue) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& defaultValue) const;
  /// The index in `options` of the string value (the default when absent).
  int choice(const std::string& key, const std::vector<const char*>& options, int defaultOption) const;
  /// Arrays of numbers / integers, e.g. vertex lists.
  std::vector<std::vector<double>> numberRows(const std::string& key, size_t rowLength) const;
  std::vector<std::vector<long>> integerRows(const std::string& key) const;
  Vec3 vector3(const std::string& key, const Vec3& defaultValue) const;
  Vec3 vector3(const std::string& key) const;
  /// A quaternion [w, x, y, z], normalised (it must not be zero).
  Quat quaternion(const std::string& key, const Quat& defaultValue) const;

  /// Sub-table (an empty table when absent).
  TomlTable table(const std::string& key) const;
  /// Whether key holds an array (e.g. [[key]] tables) rather than one table.
  bool isArray(const std::string& key) const;
  /// An array of strings.
  std::vector<std::string> strings(const std::string& key) const;
  /// Array of tables ([[key]]); empty when absent.
  std::vector<TomlTable> tables(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const toml::value& at(const std::string& key) const;
  double toNumber(const toml::value& v, const std::string& key) const;

  const toml::value* table_;  // null: an absent, empty table
  std::shared_ptr<const toml::value> root_;
  std::string file_, path_;
};

/// Parse a TOML file; syntax errors and missing files become InputErrors.
TomlTable parseTomlFile(const std::string& path);
/// The same for TOML held in memory; `name` stands for the file in error messages.
TomlTable parseTomlText(const std::string& text, const std::string& name);

}  // namespace rdem
