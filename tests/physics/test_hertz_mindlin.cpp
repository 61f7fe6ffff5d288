// Hertz-Mindlin (physics/hertz_mindlin.hpp) against Hertz's closed forms.
//
// An elastic impact at speed v of effective mass m* and radius R* under f = K delta^{3/2},
// K = 4/3 E* sqrt(R*): energy conservation gives delta_max = (5 m* v^2 / (4 K))^{2/5} and
// t_c = 2 (delta_max / v) I, I = int_0^1 dx / sqrt(1 - x^{5/2}) = (2/5) B(2/5, 1/2), so
// t_c = 2 I (15/16)^{2/5} (m*^2 / (R* E*^2 v))^{1/5} = 2.868 (...)^{1/5}; the peak
// force is K delta_max^{3/2}.
// Tsuji's damping alpha sqrt(m* K) delta^{1/4} makes the scaled equation of motion free of v,
// so the restitution is the same at every speed; the law solves alpha(e_n) once.
// Gross slip of an oblique impact (Chung & Ooi 2011, Test 7, large incidence): the friction
// impulse is mu times the normal one, (1 + e) m v_n, at any law: v_t' = v_t - mu (1 + e) v_n,
// and the spin omega' R = 5/2 mu (1 + e) v_n.
//
// Error budget: velocity Verlet at 25 steps per contact (the automatic time step at the
// reference speed); the contact's start and end are found by linear interpolation of the gap
// between steps (exact in free flight). Errors are O((dt/t_c)^2) for smooth forces; Hertz's
// force has an unbounded second derivative at delta = 0 (delta^{3/2}, and Tsuji's delta^{1/4}
// damping), which lowers the order near contact: the tests require the error to be below
// (pi dt/t_c)^2 at the default step, and to fall as dt is halved (by 2 for the elastic
// duration; for the damped restitution, whose error changes sign at coarse steps, by 16
// over four halvings, from 25 to 400 steps per contact: order >= 1).
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/simulation.hpp"
#include "support/analytic_shapes.hpp"

using namespace rdem;

namespace {

// After Chung & Ooi's Test 1 materials (alumina-like): E = 380 GPa, nu = 0.23, density 4000,
// R = 0.1 m. Walls are of the grains' material (E* of the pair as for two spheres).
constexpr double kYoung = 3.8e11, kPoisson = 0.23, kDensity = 4000.0, kRadius = 0.1;

double hertzIntegral() { return 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9); }

HertzMindlin alumina(double restitution, double mu) {
  HertzMindlin law;
  law.youngModulus = kYoung;
  law.poissonRatio = kPoisson;
  law.restitution = restitution;
  law.friction = mu;
  return law;
}

struct Impact {
  double duration, restitution, peakForce, maxEnergyError;
  Vec3 velocity, angularVelocity;
};

/// A sphere at speed (vt, 0, -vn) onto the wall z = 0 (or onto a resting twin when `pair`),
/// with `stepsPerContact` steps in the closed-form contact time.
Impact impact(const HertzMindlin& law, double vn, double vt, bool pair, double stepsPerContact) {
  Simulation sim;
  sim.setForceLaw(law);
  sim.setDensity(kDensity);
  const Shape ball = support::analyticSphere(kRadius);
  const int s = sim.addShape(ball);
  const double mass = kDensity * ball.volume;
  const double effectiveMass = pair ? 0.5 * mass : mass, curvature = pair ? 0.5 * kRadius : kRadius;
  const double e = law.effectiveModulus();
  const double contactTime =
      2.0 * hertzIntegral() * std::pow(225.0 / 256.0 * effectiveMass * effectiveMass / (curvature * e * e * vn), 0.2);
  sim.setTimeStep(contactTime / stepsPerContact);
  const double gap = 0.3 * vn * contactTime;  // meets between steps
  if (pair) {
    sim.addGrain(s, Vec3(0, 0, 2 * kRadius + gap), Quat::Identity(), Vec3(vt, 0, -vn));
    sim.addGrain(s, Vec3::Zero(), Quat::Identity());
  } else {
    sim.addWall(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
    sim.addGrain(s, Vec3(0, 0, kRadius + gap), Quat::Identity(), Vec3(vt, 0, -vn));
  }
  sim.initialize();
  auto separation = [&] {  // gap between the surfaces along z
    const double z = sim.grains().position[0].z();
    return pair ? z - sim.grains().position[1].z() - 2 * kRadius : z - kRadius;
  };
  const double e0 = sim.kineticEnergy();
  double start = -1.0, end = -1.0, previousGap = separation(), peak = 0.0, worst = 0.0;
  while (end < 0.0) {
    const double t0 = sim.time();
    sim.step();
    const double g = separation();
    if (start < 0.0 && g < 0.0) start = t0 + (sim.time() - t0) * previousGap / (previousGap - g);
    if (start >= 0.0 && g >= 0.0) end = t0 + (sim.time() - t0) * previousGap / (previousGap - g);
    double force = 0.0;
    for (const Contact& c : sim.boundaryContacts().contacts()) force += c.normalForce;
    for (const Contact& c : sim.grainContacts().contacts()) force += c.normalForce;
    peak = std::max(peak, force);
    worst = std::max(worst, std::abs(sim.kineticEnergy() + sim.elasticEnergy() - e0) / e0);
    previousGap = g;
    if (sim.time() > 10 * contactTime) break;
  }
  const Vec3 relative = pair ? Vec3(sim.grains().velocity[0] - sim.grains().velocity[1]) : sim.grains().velocity[0];
  return {end - start, relative.z() / vn, peak, worst, sim.grains().velocity[0], sim.grains().angularVelocity[0]};
}

}  // namespace

TEST(HertzMindlin, ElasticContactDurationAndPeakForceFollowHertz) {
  const HertzMindlin law = alumina(1.0, 0.0);
  for (bool pair : {false, true})
    for (double v : {0.1, 1.0, 10.0}) {
      const double mass = kDensity * 4.0 / 3.0 * kPi * std::pow(kRadius, 3);
      const double m = pair ? 0.5 * mass : mass, r = pair ? 0.5 * kRadius : kRadius;
      const double e = law.effectiveModulus(), stiffness = 4.0 / 3.0 * e * std::sqrt(r);
      const double expected = 2.0 * hertzIntegral() * std::pow(225.0 / 256.0 * m * m / (r * e * e * v), 0.2);
      EXPECT_NEAR(2.0 * hertzIntegral() * std::pow(225.0 / 256.0, 0.2), 2.868, 1e-3);  // the constant
      const double peak = stiffness * std::pow(5.0 * m * v * v / (4.0 * stiffness), 0.6);
      double previous = 0.0;
      for (double steps : {25.0, 50.0}) {
        const Impact r1 = impact(law, v, 0.0, pair, steps);
        const double error = std::abs(r1.duration / expected - 1.0);
        const double bound = std::pow(kPi / steps, 2);
        EXPECT_LT(error, bound) << "v " << v << (pair ? " pair" : " wall") << " steps " << steps;
        EXPECT_LT(std::abs(r1.peakForce / peak - 1.0), bound) << "v " << v;
        EXPECT_LT(std::abs(r1.restitution - 1.0), bound) << "e = 1 conserves the energy";
        EXPECT_LT(r1.maxEnergyError, bound);
        if (previous > 0.0) {
          EXPECT_LT(error, 0.5 * previous + 1e-9) << "converges as dt is halved";
        }
        previous = error;
      }
    }
}

TEST(HertzMindlin, RestitutionIsTheRequestedOneAtEverySpeed) {
  for (double en : {0.3, 0.5, 0.8, 0.95}) {
    EXPECT_NEAR(tsujiRestitution(alumina(en, 0.0).tsujiDamping()), en, 1e-6) << "alpha(e_n) solves for e_n";
    for (double v : {0.1, 1.0, 10.0})
      for (bool pair : {false, true}) {
        const double coarse = std::abs(impact(alumina(en, 0.0), v, 0.0, pair, 25.0).restitution - en);
        const double fine = std::abs(impact(alumina(en, 0.0), v, 0.0, pair, 400.0).restitution - en);
        EXPECT_LT(coarse, std::pow(kPi / 25.0, 2)) << "e_n " << en << " v " << v;
        EXPECT_LT(fine, coarse / 16.0) << "e_n " << en << " v " << v << ": order >= 1 over four halvings";
      }
  }
}

TEST(HertzMindlin, EachLawKeepsItsOwnDampingWhenLawsAlternate) {
  // A table of pair laws evaluates laws of several restitutions in turn on one thread.
  const HertzMindlin soft = alumina(0.3, 0.0), hard = alumina(0.9, 0.0);
  const double a = soft.tsujiDamping(), b = hard.tsujiDamping();
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(soft.tsujiDamping(), a);
    EXPECT_EQ(hard.tsujiDamping(), b);
  }
  EXPECT_NEAR(tsujiRestitution(a), 0.3, 1e-6);
  EXPECT_NEAR(tsujiRestitution(b), 0.9, 1e-6);
}

TEST(HertzMindlin, GrossSlipOfAnObliqueImpactGivesTheCoulombImpulse) {
  // Incidence far beyond the stick limit: the contact slides throughout.
  const double mu = 0.1, en = 0.5, vn = 1.0, vt = 3.0;
  const Impact r = impact(alumina(en, mu), vn, vt, false, 25.0);
  const double e = r.restitution;
  EXPECT_NEAR(e, en, std::pow(kPi / 25.0, 2));
  EXPECT_NEAR(r.velocity.x(), vt - mu * (1.0 + e) * vn, 1e-3 * vt);
  EXPECT_NEAR(r.angularVelocity.y() * kRadius, 2.5 * mu * (1.0 + e) * vn, 1e-3 * vt);
}
