// The two friction rules of physics/coulomb_friction.hpp against closed forms.
//
// Oblique impact of a sphere (mass m, radius R, I = 2/5 m R^2) on a wall, e_n = 1, with the
// default k_t = 2/7 k_n. Normal: delta_n(t) = (v0/w) sin(w t), w = sqrt(k_n/m), for
// t_c = pi/w. Tangential: the contact point's slip velocity u (u0 at impact, the sphere not
// spinning) obeys m_t du/dt = f_t with m_t = m / (1 + m R^2 / I) = 2/7 m, so that
// w_t = sqrt(k_t / m_t) = w: spring and Coulomb cap rise and fall in phase.
//  - Stick, u0 <= 7/2 mu v0: the spring delta_t = (u0/w) sin(w t) stays below the cap
//    mu k_n delta_n / k_t = 7/2 mu (v0/w) sin(w t) throughout, and u(t_c) = -u0.
//  - Gross slip, u0 > 7/2 mu v0: the spring rule keeps delta_t at the cap, f_t = -mu f_n,
//    so u(t) = u0 - 7/2 mu v0 (1 - cos w t); the spring would grow beyond the cap while
//    u > d(cap)/dt = 7/2 mu v0 cos(w t), i.e. while u0 > 7/2 mu v0, for the whole contact:
//    u(t_c) = u0 - 7 mu v0. Continuous with the stick branch at u0 = 7/2 mu v0.
// The rebound: tangential impulse J = m_t (u(t_c) - u0), v_x = v_x0 + J/m,
// omega_y = -R J / I. In the second half of a gross slip with u0 < 7 mu v0 the slip
// velocity turns negative while the shrinking cap still holds the spring: the paper's
// rule (eq. 3) then turns the force along the new velocity, the spring rule does not.
//
// Error budget (budget() below): velocity Verlet's phase error over the contact's pi
// radians, pi (w dt)^2 / 24 (the normal force vanishes at contact, so entry and exit
// between steps add no O(dt) term), plus the lever arm, R - |delta_n|/2 instead of R
// (relative deficit up to delta_max / (2 R)); k_n is high (delta_max / R = 1.4e-4) so that
// the lever arm does not dominate. At the default 25 steps per contact the measured
// deviations (below 1e-4) sit well inside it; the budget holds at 50 steps too.
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"

using namespace rdem;

namespace {

struct Rebound {
  double tangentialVelocity, spin, normalVelocity;
};

Rebound impact(double slipRatio, double mu, FrictionRule rule, int stepsPerContact) {
  const double radius = 0.5, kn = 1e8, v0 = 1.0;
  Simulation sim;
  LinearSpringDashpot law;
  law.normalStiffness = kn;
  law.tangentialStiffness = 2.0 / 7.0 * kn;
  law.restitution = 1.0;
  law.friction = mu;
  law.frictionRule = rule;
  sim.setForceLaw(law);
  sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  const int s = sim.addShape(support::analyticSphere(radius));
  const double mass = support::analyticSphere(radius).volume;
  const double contactTime = kPi / std::sqrt(kn / mass);
  sim.setTimeStep(contactTime / stepsPerContact);
  // Starts a tenth of a contact time's flight above the wall, so that the contact begins
  // between two steps.
  const double gap = 0.1 * v0 * contactTime;
  sim.addGrain(s, Vec3(0, 0, radius + gap), Quat::Identity(), Vec3(slipRatio * mu * v0, 0, -v0));
  sim.initialize();
  while (sim.time() < 3.0 * contactTime) sim.step();
  return {sim.grains().velocity[0].x(), sim.grains().angularVelocity[0].y(), sim.grains().velocity[0].z()};
}

Rebound springModel(double slipRatio, double mu) {
  const double radius = 0.5, v0 = 1.0, u0 = slipRatio * mu * v0;
  const double uEnd = slipRatio <= 3.5 ? -u0 : u0 - 7.0 * mu * v0;
  const double impulsePerMass = 2.0 / 7.0 * (uEnd - u0);  // J / m
  return {u0 + impulsePerMass, -radius * impulsePerMass / (0.4 * radius * radius), v0};
}

/// The error budget of the header: Verlet's phase error over the contact's pi radians,
/// pi (w dt)^2 / 24, plus the lever arm, which is R - |delta_n|/2 rather than R (relative
/// deficit up to delta_max / (2 R), delta_max = v0 / w).
double budget(int stepsPerContact) {
  const double radius = 0.5, kn = 1e8, v0 = 1.0, mass = support::analyticSphere(radius).volume;
  const double wdt = kPi / stepsPerContact;
  return kPi * wdt * wdt / 24.0 + v0 / std::sqrt(kn / mass) / (2.0 * radius);
}

/// Largest deviation from the spring model, relative to v0, over the rebound's tangential
/// velocity, its spin (times R) and its normal velocity.
double deviation(const Rebound& r, const Rebound& model) {
  const double radius = 0.5, v0 = 1.0;
  return std::max({std::abs(r.tangentialVelocity - model.tangentialVelocity) / v0,
                   std::abs(r.spin - model.spin) * radius / v0, std::abs(r.normalVelocity - v0) / v0});
}

}  // namespace

TEST(FrictionRules, SpringRuleObliqueImpactFollowsTheClosedFormFromStickToGrossSlip) {
  const double mu = 0.3;
  for (double ratio : {0.5, 1.0, 2.0, 3.0, 3.4, 3.6, 4.0, 5.0, 6.5, 8.0, 12.0})
    for (int steps : {25, 50})
      EXPECT_LT(deviation(impact(ratio, mu, FrictionRule::spring, steps), springModel(ratio, mu)), budget(steps))
          << "u0/(mu v0) = " << ratio << ", " << steps << " steps per contact";
}

TEST(FrictionRules, PaperRuleAgreesOutsideTheReversalRangeAndJumpsInIt) {
  // Where the slip keeps its sign at the cap (stick, or gross slip with u0 > 7 mu v0) the
  // two rules give the same force; for 7/2 < u0/(mu v0) < 7 eq. 3 turns the force along
  // the reversed slip while the spring still pushes: the spin drops by a finite amount
  // just past 7/2 instead of following the continuous closed form.
  const double mu = 0.3;
  for (double ratio : {1.0, 3.0, 7.5, 12.0})
    EXPECT_LT(deviation(impact(ratio, mu, FrictionRule::paper, 25), springModel(ratio, mu)), budget(25)) << ratio;
  const Rebound justAbove = impact(3.6, mu, FrictionRule::paper, 25);
  EXPECT_LT(justAbove.spin, 0.75 * springModel(3.6, mu).spin);
}
