#include "io/force_law_input.hpp"

#include <cmath>

namespace rdem {
namespace {

template <size_t I = 0>
bool readLawByName(const std::string& name, const TomlTable& t, const std::vector<std::string>& extraKeys,
                   ForceLaw& out) {
  if constexpr (I < std::variant_size_v<ForceLaw>) {
    using Law = std::variant_alternative_t<I, ForceLaw>;
    if (name != Law::name) return readLawByName<I + 1>(name, t, extraKeys, out);
    std::vector<std::string> allowed = extraKeys;
    allowed.push_back("law");
    for (const auto& p : Law::parameters()) allowed.push_back(p.key);
    for (const auto& c : Law::choices()) allowed.push_back(c.key);
    t.allowOnly(allowed);
    Law law;
    for (const auto& p : Law::parameters())
      law.*(p.field) = t.number(p.key, p.defaultValue, p.minimum, p.maximum, p.minimumIncluded, p.maximumIncluded);
    for (const auto& c : Law::choices()) c.set(law, t.choice(c.key, c.options, c.defaultOption));
    law.completeDefaults([&](const char* key) { return t.has(key); });
    if (const std::optional<LawProblem> problem = law.inconsistency()) t.fail(problem->key, problem->why);
    out = law;
    return true;
  }
  return false;
}

template <size_t I = 0>
void collectNames(std::vector<std::string>& names) {
  if constexpr (I < std::variant_size_v<ForceLaw>) {
    names.push_back(std::variant_alternative_t<I, ForceLaw>::name);
    collectNames<I + 1>(names);
  }
}

}  // namespace

std::vector<std::string> forceLawNames() {
  std::vector<std::string> names;
  collectNames(names);
  return names;
}

ForceLaw readForceLaw(const TomlTable& material, const std::vector<std::string>& extraKeys) {
  const std::string name = material.string("law", LinearSpringDashpot::name);
  ForceLaw law{LinearSpringDashpot{}};
  if (!readLawByName(name, material, extraKeys, law)) {
    std::string known;
    for (const auto& n : forceLawNames()) known += (known.empty() ? "" : ", ") + n;
    material.fail("law", "unknown force law '" + name + "' (known: " + known + ")");
  }
  return law;
}

ForceLawDescription describeForceLaw(const ForceLaw& law) {
  return std::visit(
      [](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        ForceLawDescription d;
        d.name = Law::name;
        for (const auto& p : Law::parameters()) d.numbers.emplace_back(p.key, l.*(p.field));
        for (const auto& c : Law::choices()) d.words.emplace_back(c.key, c.options[c.get(l)]);
        return d;
      },
      law);
}

}  // namespace rdem
