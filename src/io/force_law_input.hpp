// Read a force law and its parameters from the [material] table, generically from the
// laws registered in physics/force_laws.hpp (each lists its parameters with defaults,
// units and admissible ranges). Also the inverse, for writing states back.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/toml_input.hpp"
#include "physics/force_laws.hpp"

namespace rdem {

/// `law` key (default linear_spring_dashpot) plus that law's parameters. `extraKeys` are
/// the other keys allowed in the table (e.g. density).
ForceLaw readForceLaw(const TomlTable& material, const std::vector<std::string>& extraKeys);

/// A law as the case file spells it: its name, its numbers and its named choices as
/// (key, value), in declaration order.
struct ForceLawDescription {
  std::string name;
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, std::string>> words;
};
ForceLawDescription describeForceLaw(const ForceLaw& law);

/// Names of the registered laws (for messages and --help).
std::vector<std::string> forceLawNames();

}  // namespace rdem
