// Whitespace-separated text formats (Rockable's shape library and configuration files): a
// file cut into tokens that remember their line, strict number parsing (the whole token
// must be the number: "1.5x" is refused, not read as 1.5; non-finite values are refused),
// and numbers written in the shortest form that reads back to the same double.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "geometry/math.hpp"

namespace rdem {

struct TextToken {
  std::string text;
  int line;  ///< 1-based
};

/// Split on any whitespace (so CRLF files are fine); lines are counted from 1.
std::vector<TextToken> tokenizeLines(std::istream& in);

/// A finite double, as C++ streams read it (a leading '+' is accepted), or nothing.
std::optional<double> parseFiniteNumber(const std::string& text);
/// An integer (a leading '+' is accepted), or nothing.
std::optional<long long> parseInteger(const std::string& text);

/// Shortest decimal form that parses back to exactly x.
std::string shortestNumber(double x);
/// The three coordinates so, separated by spaces.
std::string shortestNumbers(const Vec3& v);

/// A token that starts a comment running to the end of its line in Rockable's files ('#',
/// '/' or '!' first).
bool isRockableComment(const std::string& token);

}  // namespace rdem
