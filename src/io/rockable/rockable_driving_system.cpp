#include "io/rockable/rockable_driving_system.hpp"

#include <istream>

#include "io/input_error.hpp"
#include "io/text_tokens.hpp"

namespace rdem {

std::map<long long, RockableVelocityControl> parseRockableDrivingSystem(std::istream& in, const std::string& fileName) {
  const std::vector<TextToken> tokens = tokenizeLines(in);
  std::map<long long, RockableVelocityControl> controls;
  size_t pos = 0;
  auto fail = [&](int line, const std::string& key, const std::string& message) {
    throw InputError(fileName, line, key, message);
  };
  auto next = [&](const TextToken& key, const std::string& what) -> const TextToken& {
    if (pos >= tokens.size()) fail(key.line, key.text, "missing value: the file ends where " + what + " was expected");
    return tokens[pos++];
  };
  while (pos < tokens.size()) {
    const TextToken& key = tokens[pos++];
    const char c = key.text[0];
    if (c == '#' || c == '/' || c == '!') {
      while (pos < tokens.size() && tokens[pos].line == key.line) ++pos;
      continue;
    }
    if (key.text != "Control")
      fail(key.line, key.text,
           "rdem reads only 'Control _x_Vel_|_y_Vel_|_z_Vel_ <body> <velocity>' lines (moving walls); servos, "
           "periodic loadings and other controls cannot be reproduced");
    const std::string type = next(key, "the control type").text;
    int axis = -1;
    if (type == "_x_Vel_") axis = 0;
    if (type == "_y_Vel_") axis = 1;
    if (type == "_z_Vel_") axis = 2;
    if (axis < 0)
      fail(key.line, "Control",
           "control type '" + type +
               "': rdem's walls only translate at an imposed velocity (_x_Vel_, _y_Vel_, _z_Vel_)");
    const TextToken& bodyToken = next(key, "the body index");
    const auto body = parseInteger(bodyToken.text);
    if (!body || *body < 0) fail(bodyToken.line, "Control", "expected a body index >= 0, got '" + bodyToken.text + "'");
    const TextToken& valueToken = next(key, "the velocity");
    const auto v = parseFiniteNumber(valueToken.text);
    if (!v) fail(valueToken.line, "Control", "expected the velocity (a finite number), got '" + valueToken.text + "'");
    RockableVelocityControl& control = controls[*body];
    if (control.controlled[axis])
      fail(key.line, "Control", "body " + bodyToken.text + " has two " + type + " controls");
    if (control.line == 0) control.line = key.line;
    control.controlled[axis] = true;
    control.velocity[axis] = *v;
  }
  return controls;
}

std::string formatRockableDrivingSystem(const std::vector<std::pair<int, Vec3>>& bodyVelocities) {
  std::string text = "# Written by rdem: the walls that move (driven bodies translating at an imposed velocity)\n";
  if (bodyVelocities.empty()) text += "# none\n";
  static const char* types[3] = {"_x_Vel_", "_y_Vel_", "_z_Vel_"};
  for (const auto& [body, v] : bodyVelocities)
    for (int axis = 0; axis < 3; ++axis)
      text += std::string("Control ") + types[axis] + " " + std::to_string(body) + " " + shortestNumber(v[axis]) + "\n";
  return text;
}

}  // namespace rdem
