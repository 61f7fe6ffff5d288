#include "io/toml_input.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace rdem {
namespace {

std::string describe(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

TomlTable::TomlTable(const toml::value* table, std::shared_ptr<const toml::value> root, std::string file,
                     std::string path)
    : table_(table), root_(std::move(root)), file_(std::move(file)), path_(std::move(path)) {}

std::string TomlTable::keyPath(const std::string& key) const {
  if (path_.empty()) return key;
  return key.empty() ? path_ : path_ + "." + key;
}

void TomlTable::fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, key.empty() || !has(key) ? line() : line(key), keyPath(key), message);
}

bool TomlTable::has(const std::string& key) const {
  return table_ != nullptr && table_->is_table() && table_->as_table().count(key) > 0;
}

int TomlTable::line() const { return table_ ? static_cast<int>(table_->location().line()) : 0; }

int TomlTable::line(const std::string& key) const {
  return has(key) ? static_cast<int>(table_->as_table().at(key).location().line()) : line();
}

const toml::value& TomlTable::at(const std::string& key) const {
  if (!has(key)) fail(key, "is required but missing");
  return table_->as_table().at(key);
}

void TomlTable::allowOnly(std::initializer_list<const char*> keys) const {
  allowOnly(std::vector<std::string>(keys.begin(), keys.end()));
}

void TomlTable::allowOnly(const std::vector<std::string>& keys) const {
  if (!table_) return;
  const std::set<std::string> allowed(keys.begin(), keys.end());
  for (const auto& [key, value] : table_->as_table()) {
    if (allowed.count(key)) continue;
    std::string known;
    for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
    throw InputError(file_, static_cast<int>(value.location().line()), keyPath(key),
                     "unknown key (known keys here: " + known + ")");
  }
}

double TomlTable::toNumber(const toml::value& v, const std::string& key) const {
  if (v.is_floating()) {
    // A literal beyond the double range (1e309) is read as the largest double: refused, as
    // no value of a case is that large.
    if (std::abs(v.as_floating()) == std::numeric_limits<double>::max()) fail(key, "is out of the range of a number");
    return v.as_floating();
  }
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  fail(key, "must be a number");
}

double TomlTable::number(const std::string& key) const {
  const double x = toNumber(at(key), key);
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double TomlTable::number(const std::string& key, double defaultValue) const {
  return has(key) ? number(key) : defaultValue;
}

double TomlTable::number(const std::string& key, double defaultValue, double lo, double hi, bool loIncluded,
                         bool hiIncluded) const {
  const double x = number(key, defaultValue);
  const bool aboveLo = loIncluded ? x >= lo : x > lo;
  const bool belowHi = hiIncluded ? x <= hi : x < hi;
  if (!aboveLo || !belowHi) {
    std::string range =
        "in " + std::string(loIncluded ? "[" : "(") + describe(lo) + ", " + describe(hi) + (hiIncluded ? "]" : ")");
    if (std::isinf(hi)) range = std::string(loIncluded ? ">= " : "> ") + describe(lo);
    fail(key, "must be " + range + " (got " + describe(x) + ")");
  }
  return x;
}

long TomlTable::integer(const std::string& key, long defaultValue, long minimum, long maximum) const {
  if (!has(key)) return defaultValue;
  const toml::value& v = at(key);
  if (!v.is_integer()) fail(key, "must be an integer");
  const long x = static_cast<long>(v.as_integer());
  if (x < minimum) fail(key, "must be >= " + std::to_string(minimum) + " (got " + std::to_string(x) + ")");
  if (x > maximum) fail(key, "must be <= " + std::to_string(maximum) + " (got " + std::to_string(x) + ")");
  return x;
}

bool TomlTable::boolean(const std::string& key, bool defaultValue) const {
  if (!has(key)) return defaultValue;
  const toml::value& v = at(key);
  if (!v.is_boolean()) fail(key, "must be true or false");
  return v.as_boolean();
}

std::string TomlTable::string(const std::string& key) const {
  const toml::value& v = at(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.as_string().str;
}

std::string TomlTable::string(const std::string& key, const std::string& defaultValue) const {
  return has(key) ? string(key) : defaultValue;
}

int TomlTable::choice(const std::string& key, const std::vector<const char*>& options, int defaultOption) const {
  if (!has(key)) return defaultOption;
  const std::string value = string(key);
  std::string known;
  for (size_t k = 0; k < options.size(); ++k) {
    if (value == options[k]) return static_cast<int>(k);
    known += std::string(k ? ", " : "") + '"' + options[k] + '"';
  }
  fail(key, "is \"" + value + "\"; it must be one of " + known);
}

std::vector<std::vector<double>> TomlTable::numberRows(const std::string& key, size_t rowLength) const {
  const toml::value& v = at(key);
  if (!v.is_array()) fail(key, "must be an array of arrays of " + std::to_string(rowLength) + " numbers");
  std::vector<std::vector<double>> rows;
  for (const toml::value& row : v.as_array()) {
    if (!row.is_array() || row.as_array().size() != rowLength)
      throw InputError(file_, static_cast<int>(row.location().line()), keyPath(key),
                       "each entry must be an array of " + std::to_string(rowLength) + " numbers");
    std::vector<double> r;
    for (const toml::value& x : row.as_array()) r.push_back(toNumber(x, key));
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::vector<long>> TomlTable::integerRows(const std::string& key) const {
  const toml::value& v = at(key);
  if (!v.is_array()) fail(key, "must be an array of arrays of integers");
  std::vector<std::vector<long>> rows;
  for (const toml::value& row : v.as_array()) {
    if (!row.is_array())
      throw InputError(file_, static_cast<int>(row.location().line()), keyPath(key),
                       "each entry must be an array of integers");
    std::vector<long> r;
    for (const toml::value& x : row.as_array()) {
      if (!x.is_integer())
        throw InputError(file_, static_cast<int>(x.location().line()), keyPath(key), "vertex ids must be integers");
      r.push_back(static_cast<long>(x.as_integer()));
    }
    rows.push_back(r);
  }
  return rows;
}

Vec3 TomlTable::vector3(const std::string& key) const {
  const toml::value& v = at(key);
  if (!v.is_array() || v.as_array().size() != 3) fail(key, "must be an array of 3 numbers");
  Vec3 out;
  for (int k = 0; k < 3; ++k) out[k] = toNumber(v.as_array()[k], key);
  if (!out.allFinite()) fail(key, "must be finite");
  return out;
}

Vec3 TomlTable::vector3(const std::string& key, const Vec3& defaultValue) const {
  return has(key) ? vector3(key) : defaultValue;
}

Quat TomlTable::quaternion(const std::string& key, const Quat& defaultValue) const {
  if (!has(key)) return defaultValue;
  const toml::value& v = at(key);
  if (!v.is_array() || v.as_array().size() != 4) fail(key, "must be an array of 4 numbers [w, x, y, z]");
  double c[4];
  for (int k = 0; k < 4; ++k) c[k] = toNumber(v.as_array()[k], key);
  Quat q(c[0], c[1], c[2], c[3]);
  if (!(q.norm() > 0.0) || !std::isfinite(q.norm())) fail(key, "must be a non-zero quaternion");
  return q.normalized();
}

TomlTable TomlTable::table(const std::string& key) const {
  if (!has(key)) return TomlTable(nullptr, root_, file_, keyPath(key));
  const toml::value& v = at(key);
  if (!v.is_table()) fail(key, "must be a table ([" + keyPath(key) + "])");
  return TomlTable(&v, root_, file_, keyPath(key));
}

bool TomlTable::isArray(const std::string& key) const { return has(key) && at(key).is_array(); }

std::vector<std::string> TomlTable::strings(const std::string& key) const {
  const toml::value& v = at(key);
  if (!v.is_array()) fail(key, "must be an array of strings");
  std::vector<std::string> out;
  for (const toml::value& item : v.as_array()) {
    if (!item.is_string()) fail(key, "must be an array of strings");
    out.push_back(item.as_string());
  }
  return out;
}

std::vector<TomlTable> TomlTable::tables(const std::string& key) const {
  std::vector<TomlTable> out;
  if (!has(key)) return out;
  const toml::value& v = at(key);
  if (!v.is_array()) fail(key, "must be an array of tables ([[" + keyPath(key) + "]])");
  const auto& array = v.as_array();
  for (size_t k = 0; k < array.size(); ++k) {
    const std::string path = keyPath(key) + "[" + std::to_string(k) + "]";
    if (!array[k].is_table())
      throw InputError(file_, static_cast<int>(array[k].location().line()), path, "must be a table");
    out.emplace_back(&array[k], root_, file_, path);
  }
  return out;
}

namespace {

/// TOML nests arrays, inline tables and dotted keys without bound, and toml11 parses them by
/// recursion: a deep enough input overflows the stack, and a long dotted header takes
/// quadratic time. No case nests more than a few levels, so deeper ones are refused first,
/// by a scan that follows strings and comments: the line of the first level past the bound,
/// or 0.
constexpr int kMaxTomlNesting = 32;

int tooDeeplyNested(const std::string& text) {
  int line = 1, brackets = 0, dots = 0;
  bool inComment = false, inKey = true;  // inKey: before the '=' of a key, or in a [header]
  char quote = 0;                        // strings are taken to end with their line
  for (size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '\n') {
      ++line;
      inComment = false;
      quote = 0;
      inKey = brackets == 0;
      dots = 0;
      continue;
    }
    if (inComment) continue;
    if (quote != 0) {
      if (c == '\\' && quote == '"')
        ++k;
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '#')
      inComment = true;
    else if (c == '"' || c == '\'')
      quote = c;
    else if (c == '=')
      inKey = false;
    else if (c == '.' && inKey)
      ++dots;
    else if ((c == '[' || c == '{') && !(inKey && brackets == 0))
      ++brackets;  // a header's [ is not a level
    else if ((c == ']' || c == '}') && brackets > 0 && !inKey)
      --brackets;
    if (brackets > kMaxTomlNesting || dots > kMaxTomlNesting) return line;
  }
  return 0;
}

/// TOML is UTF-8 text without control characters but tab and line ends (TOML 1.0). toml11
/// reads past the end of its buffer on some invalid bytes inside strings (found by fuzzing
/// Debian's toml11 3.7.1 under AddressSanitizer), so such input is refused before parsing:
/// the line of the first offending byte, and what it is, or 0.
int firstInvalidByte(const std::string& text, std::string& what) {
  int line = 1;
  for (size_t k = 0; k < text.size();) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c == '\n') ++line;
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
        what = "a control character (byte " + std::to_string(c) + ")";
        return line;
      }
      ++k;
      continue;
    }
    // A multi-byte UTF-8 sequence: its length from the lead byte, then continuation bytes,
    // no overlong forms, no surrogates, nothing beyond U+10FFFF.
    const int length = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    bool valid = length > 0 && k + length <= text.size();
    for (int b = 1; valid && b < length; ++b) valid = (static_cast<unsigned char>(text[k + b]) & 0xc0) == 0x80;
    if (valid && length >= 3) {
      const auto second = static_cast<unsigned char>(text[k + 1]);
      valid = !(c == 0xe0 && second < 0xa0) && !(c == 0xed && second >= 0xa0) && !(c == 0xf0 && second < 0x90) &&
              !(c == 0xf4 && second >= 0x90);
    }
    if (!valid) {
      what = "a byte that is not UTF-8 text (" + std::to_string(c) + ")";
      return line;
    }
    k += length;
  }
  return 0;
}

TomlTable parseTomlStream(std::istream& in, const std::string& path) {
  std::ostringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  std::string invalid;
  if (const int line = firstInvalidByte(text, invalid))
    throw InputError(path, line, "", "holds " + invalid + "; a TOML file is UTF-8 text");
  if (const int line = tooDeeplyNested(text))
    throw InputError(path, line, "",
                     "nested more than " + std::to_string(kMaxTomlNesting) +
                         " levels deep (arrays, inline tables or dotted keys); a case needs a few");
  try {
    std::istringstream parsed(text);
    auto root = std::make_shared<const toml::value>(toml::parse(parsed, path));
    return TomlTable(root.get(), root, path, "");
  } catch (const toml::syntax_error& e) {
    // toml11's message already shows the offending line with a caret.
    throw InputError(path, static_cast<int>(e.location().line()), "", std::string("TOML syntax error\n") + e.what());
  } catch (const std::exception& e) {
    throw InputError(path, 0, "", std::string("cannot be parsed: ") + e.what());
  }
}

}  // namespace

TomlTable parseTomlFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, 0, "", "no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot be read");
  return parseTomlStream(in, path);
}

TomlTable parseTomlText(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return parseTomlStream(in, name);
}

}  // namespace rdem
