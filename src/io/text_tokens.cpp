#include "io/text_tokens.hpp"

#include <charconv>
#include <cmath>
#include <istream>
#include <sstream>

namespace rdem {
namespace {

// from_chars takes no '+'; streams (and so Rockable) do. "+-1" and "++1" stay errors.
const char* skipPlus(const std::string& s) {
  const char* first = s.data();
  if (!s.empty() && s[0] == '+') ++first;
  return first;
}

bool signIsMalformed(const std::string& s, const char* first, const char* last) {
  return first == last || (s[0] == '+' && (*first == '+' || *first == '-'));
}

}  // namespace

std::vector<TextToken> tokenizeLines(std::istream& in) {
  std::vector<TextToken> tokens;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream words(text);
    std::string word;
    while (words >> word) tokens.push_back({word, line});
  }
  return tokens;
}

std::optional<double> parseFiniteNumber(const std::string& s) {
  const char* first = skipPlus(s);
  const char* last = s.data() + s.size();
  if (signIsMalformed(s, first, last)) return std::nullopt;
  double x = 0.0;
  const auto [end, ec] = std::from_chars(first, last, x);
  if (ec != std::errc() || end != last || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<long long> parseInteger(const std::string& s) {
  const char* first = skipPlus(s);
  const char* last = s.data() + s.size();
  if (signIsMalformed(s, first, last)) return std::nullopt;
  long long x = 0;
  const auto [end, ec] = std::from_chars(first, last, x);
  if (ec != std::errc() || end != last) return std::nullopt;
  return x;
}

std::string shortestNumber(double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, end);
}

std::string shortestNumbers(const Vec3& v) {
  return shortestNumber(v.x()) + " " + shortestNumber(v.y()) + " " + shortestNumber(v.z());
}

bool isRockableComment(const std::string& token) {
  return !token.empty() && (token[0] == '#' || token[0] == '/' || token[0] == '!');
}

}  // namespace rdem
