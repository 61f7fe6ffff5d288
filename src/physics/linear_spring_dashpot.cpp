#include "physics/linear_spring_dashpot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "geometry/math.hpp"

namespace rdem {

const std::vector<LawParameter<LinearSpringDashpot>>& LinearSpringDashpot::parameters() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const std::vector<LawParameter<LinearSpringDashpot>> list = {
      {"kn", "force/length", "normal stiffness k_n", 1e4, 0.0, inf, false, false,
       &LinearSpringDashpot::normalStiffness},
      {"en", "-", "normal restitution coefficient e_n (eq. 2)", 0.5, 0.0, 1.0, false, true,
       &LinearSpringDashpot::restitution},
      {"kt", "force/length", "tangential stiffness k_t (default 2/7 k_n)", 0.0, 0.0, inf, true, false,
       &LinearSpringDashpot::tangentialStiffness},
      {"mu", "-", "Coulomb friction coefficient", 0.0, 0.0, inf, true, false, &LinearSpringDashpot::friction},
  };
  return list;
}

const std::vector<LawChoice<LinearSpringDashpot>>& LinearSpringDashpot::choices() {
  static const std::vector<LawChoice<LinearSpringDashpot>> list = {frictionRuleChoice<LinearSpringDashpot>()};
  return list;
}

std::optional<LawProblem> LinearSpringDashpot::inconsistency() const {
  if (friction > 0.0 && tangentialStiffness <= 0.0)
    return LawProblem{"kt",
                      "is 0 while mu > 0: the tangential spring carries the friction force (eq. 3), so there "
                      "would be no friction; give kt > 0 (its default is 2/7 kn) or mu = 0"};
  return std::nullopt;
}

LinearSpringDashpot LinearSpringDashpot::mixed(const LinearSpringDashpot& a, const LinearSpringDashpot& b) {
  auto series = [](double x, double y) { return x + y > 0.0 ? 2.0 * x * y / (x + y) : 0.0; };
  LinearSpringDashpot law = a;
  law.normalStiffness = series(a.normalStiffness, b.normalStiffness);
  law.tangentialStiffness = series(a.tangentialStiffness, b.tangentialStiffness);
  law.restitution = std::sqrt(a.restitution * b.restitution);
  law.friction = std::min(a.friction, b.friction);
  return law;
}

LinearSpringDashpot LinearSpringDashpot::example() {
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.5;
  law.friction = 0.4;
  law.completeDefaults([](const char* key) { return std::string_view(key) != "kt"; });
  return law;
}

double LinearSpringDashpot::ratioOfRestitution(double restitution) {
  const double l = std::log(restitution);
  return -l / std::sqrt(l * l + kPi * kPi);
}

double LinearSpringDashpot::collisionTime(double effectiveMass) const {
  const double xi = dampingRatio();
  return kPi / (std::sqrt(normalStiffness / effectiveMass) * std::sqrt(1.0 - xi * xi));
}

Vec3 LinearSpringDashpot::frictionalForce(const ContactKinematics& k, double normalForce,
                                          Vec3& tangentialSpring) const {
  advanceTangentialSpring(tangentialSpring, k.normal, k.tangentialVelocity, k.timeStep);
  return coulombLimitedForce(frictionRule, tangentialStiffness, friction * normalForce, k.tangentialVelocity,
                             tangentialSpring);  // eq. 3
}

double LinearSpringDashpot::elasticEnergy(double overlap, const Vec3& tangentialSpring) const {
  const double normal = overlap < 0.0 ? 0.5 * normalStiffness * overlap * overlap : 0.0;
  return normal + 0.5 * tangentialStiffness * tangentialSpring.squaredNorm();
}

}  // namespace rdem
