// The paper's contact law (eqs. 1-3): a linear normal spring-dashpot whose damping comes
// from the restitution coefficient, clamped so that the normal force never pulls, and
// Coulomb friction with a tangential spring.
//   f_n = max(0, -k_n delta_n - 2 xi_n sqrt(k_n m_eff) d(delta_n)/dt)            (eq. 1)
//   xi_n = -ln(e_n) / sqrt(ln^2(e_n) + pi^2)                                     (eq. 2)
//   f_t = -k_t delta_t while |k_t delta_t| < mu f_n; else |f_t| = mu f_n, against the sliding
//   velocity (eq. 3, friction_rule = "paper") or along the spring (Cundall & Strack,
//   friction_rule = "spring"), and delta_t is reset to the threshold (physics/coulomb_friction).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "physics/contact_kinematics.hpp"
#include "physics/coulomb_friction.hpp"

namespace rdem {

struct LinearSpringDashpot {
  static constexpr const char* name = "linear_spring_dashpot";
  static constexpr bool usesCurvature = false;
  double normalStiffness = 1e4;      ///< k_n
  double restitution = 0.5;          ///< e_n in (0, 1]
  double tangentialStiffness = 0.0;  ///< k_t
  double friction = 0.0;             ///< mu >= 0
  FrictionRule frictionRule = FrictionRule::spring;

  static const std::vector<LawParameter<LinearSpringDashpot>>& parameters();
  static const std::vector<LawChoice<LinearSpringDashpot>>& choices();
  /// Defaults that depend on other parameters: k_t = 2/7 k_n when not given (the ratio
  /// that makes the tangential and normal oscillations of a sphere equally fast; Silbert
  /// et al., Phys. Rev. E 64, 051302 (2001)).
  template <class Has>
  void completeDefaults(Has has) {
    if (!has("kt")) tangentialStiffness = 2.0 / 7.0 * normalStiffness;
  }

  /// mu > 0 with k_t = 0: the tangential spring carries the friction force, so there would
  /// be none.
  std::optional<LawProblem> inconsistency() const;
  /// Between a grain of material a and one of material b: the stiffnesses in series
  /// (2 k_a k_b / (k_a + k_b), k for equal ones), e_n = sqrt(e_a e_b), mu = min(mu_a, mu_b),
  /// a's friction rule.
  static LinearSpringDashpot mixed(const LinearSpringDashpot& a, const LinearSpringDashpot& b);
  /// Damped, frictional, with its default k_t: every term of the law active.
  static LinearSpringDashpot example();

  /// xi_n of eq. 2. Asked for every contact of every step: the logarithm is kept per thread
  /// for the last restitution seen (one law per run: computed once per thread).
  double dampingRatio() const {
    thread_local double lastRestitution = std::numeric_limits<double>::quiet_NaN(), lastRatio = 0.0;
    if (restitution != lastRestitution) {
      lastRatio = ratioOfRestitution(restitution);
      lastRestitution = restitution;
    }
    return lastRatio;
  }
  /// Whether contacts carry a tangential spring from step to step: without friction or
  /// without k_t, delta_t stays zero and the contact store need not carry it over.
  bool keepsHistory() const { return friction > 0.0 && tangentialStiffness > 0.0; }
  /// The dashpot's coefficient 2 xi_n sqrt(k_n m_eff) (eq. 1): -df_n / d(normal velocity)
  /// while the force is not clamped.
  double normalDamping(double effectiveMass) const {
    return 2.0 * dampingRatio() * std::sqrt(normalStiffness * effectiveMass);
  }
  double normalDamping(double effectiveMass, double, double) const { return normalDamping(effectiveMass); }
  /// k_n: -df_n/d(delta_n) of the spring at any overlap.
  double normalStiffnessAt(double, double) const { return normalStiffness; }
  /// Duration of a binary collision of effective mass m (unclamped spring-dashpot).
  double collisionTime(double effectiveMass) const;
  double collisionTime(double effectiveMass, double) const { return collisionTime(effectiveMass); }

  /// Inline, as the contact loop's body: the frictional part is out of line.
  ContactForce evaluate(const ContactKinematics& k, Vec3& tangentialSpring) const {
    ContactForce f;
    f.normal =
        std::max(0.0, -normalStiffness * k.overlap - normalDamping(k.effectiveMass) * k.normalVelocity);  // eqs. 1-2
    if (friction <= 0.0 || tangentialStiffness <= 0.0 || f.normal <= 0.0) {
      tangentialSpring.setZero();
      return f;
    }
    f.tangential = frictionalForce(k, f.normal, tangentialSpring);
    return f;
  }
  /// Energy stored in the springs of one contact: k_n delta_n^2/2 + k_t |delta_t|^2/2.
  double elasticEnergy(double overlap, const Vec3& tangentialSpring) const;
  double elasticEnergy(double overlap, double, const Vec3& tangentialSpring) const {
    return elasticEnergy(overlap, tangentialSpring);
  }

 private:
  /// xi_n of eq. 2 for restitution e_n.
  static double ratioOfRestitution(double restitution);
  /// f_t of eq. 3 for a contact whose normal force is f_n > 0; advances delta_t.
  Vec3 frictionalForce(const ContactKinematics& k, double normalForce, Vec3& tangentialSpring) const;
};

}  // namespace rdem
