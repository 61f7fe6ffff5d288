// The registry of contact force laws. A law is a parameter struct with `name`,
// `parameters()`, `evaluate()`, `collisionTime()`, `normalDamping()`, `keepsHistory()` and `elasticEnergy()` (see
// linear_spring_dashpot.hpp). To add one: write its file, then add it to this variant;
// the case-file reader and the contact loop pick it up from here.
#pragma once

#include <variant>

#include "physics/linear_spring_dashpot.hpp"

namespace rdem {

using ForceLaw = std::variant<LinearSpringDashpot>;

}  // namespace rdem
