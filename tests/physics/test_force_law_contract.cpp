// The contract of every force law of the ForceLaw variant (physics/force_laws.hpp), tested
// once for all of them on each law's example() (every term active), so that a new law gets
// these tests by its registration alone:
//  - energy bookkeeping: at rest (no relative velocity) the elastic force is minus the
//    gradient of elasticEnergy, f_n = -dE/d(delta_n) and f_t = -dE/d(delta_t) while the
//    contact sticks. Central differences of step h = 1e-4 |x| have a truncation error of
//    (h/x)^2 E'''/E'' x ~ 1e-8 relative for a power law of x, and a rounding error of
//    eps E / h: the tolerance is 1e-7 of the force plus that rounding (which matters for the
//    tangential force of a stiff law, small beside the normal part of E).
//  - symmetry i <-> j: the same contact seen from j (normal, tangential velocity and spring
//    reversed; overlap and normal velocity unchanged) gives the same f_n and the opposite
//    f_t and spring, exactly (sign changes are exact in IEEE arithmetic);
//  - history: a contact that slides under a law without history keeps a zero spring;
//  - restart: a frictional pour run with the law, checkpointed and restored, goes on bit for
//    bit on another thread count (tests/support/resume_check.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <variant>

#include "physics/force_laws.hpp"
#include "support/frictional_pour.hpp"
#include "support/resume_check.hpp"
#include "support/variant_types.hpp"

namespace rdem {
namespace {

template <class Law>
class ForceLawContract : public ::testing::Test {};
TYPED_TEST_SUITE(ForceLawContract, support::VariantTypes<ForceLaw>);

constexpr double kCurvatureRadius = 0.05;  ///< R* of the test contacts

/// A contact of overlap `overlap` along z, at rest, between grains of effective mass 0.5.
ContactKinematics restingContact(double overlap) {
  ContactKinematics k;
  k.overlap = overlap;
  k.normal = Vec3::UnitZ();
  k.effectiveMass = 0.5;
  k.timeStep = 1e-4;
  k.curvatureRadius = kCurvatureRadius;
  return k;
}

TYPED_TEST(ForceLawContract, NormalForceAtRestIsMinusTheGradientOfTheElasticEnergy) {
  const TypeParam law = TypeParam::example();
  for (double overlap : {-1e-4, -1e-3, -1e-2}) {
    Vec3 spring = Vec3::Zero();
    const double force = law.evaluate(restingContact(overlap), spring).normal;
    const double h = 1e-4 * std::abs(overlap);
    const double gradient = (law.elasticEnergy(overlap + h, kCurvatureRadius, Vec3::Zero()) -
                             law.elasticEnergy(overlap - h, kCurvatureRadius, Vec3::Zero())) /
                            (2 * h);
    EXPECT_GT(force, 0.0) << "an overlapping contact at rest must push";
    EXPECT_NEAR(force, -gradient, 1e-7 * std::abs(force)) << "overlap " << overlap;
  }
  Vec3 spring = Vec3::Zero();
  EXPECT_EQ(law.evaluate(restingContact(1e-3), spring).normal, 0.0) << "apart, no force";
  EXPECT_EQ(law.elasticEnergy(1e-3, kCurvatureRadius, Vec3::Zero()), 0.0);
}

TYPED_TEST(ForceLawContract, StickingTangentialForceIsMinusTheGradientOfTheElasticEnergy) {
  const TypeParam law = TypeParam::example();
  if (!law.keepsHistory()) GTEST_SKIP() << "no tangential spring";
  const double overlap = -1e-2;
  // A spring small enough to stick: a thousandth of the normal force's worth of tangential
  // force at any stiffness the law might have, found by halving.
  Vec3 spring(1e-3, -2e-3, 0.0);
  ContactForce f;
  for (int k = 0; k < 60; ++k, spring *= 0.5) {
    Vec3 s = spring;
    f = law.evaluate(restingContact(overlap), s);
    if (f.tangential.norm() < 1e-3 * f.normal) break;
  }
  Vec3 s = spring;
  f = law.evaluate(restingContact(overlap), s);
  ASSERT_GT(f.tangential.norm(), 0.0);
  for (int axis = 0; axis < 2; ++axis) {
    const double h = 1e-4 * spring.norm();
    const Vec3 step = h * Vec3::Unit(axis);
    const double gradient = (law.elasticEnergy(overlap, kCurvatureRadius, spring + step) -
                             law.elasticEnergy(overlap, kCurvatureRadius, spring - step)) /
                            (2 * h);
    // The normal part of E cancels in the difference but sets its rounding: eps E / h.
    const double rounding =
        4.0 * std::numeric_limits<double>::epsilon() * law.elasticEnergy(overlap, kCurvatureRadius, spring) / h;
    EXPECT_NEAR(f.tangential[axis], -gradient, 1e-7 * f.tangential.norm() + rounding) << "axis " << axis;
  }
}

TYPED_TEST(ForceLawContract, SeenFromTheOtherGrainTheForceIsOpposite) {
  const TypeParam law = TypeParam::example();
  ContactKinematics k = restingContact(-2e-3);
  k.normal = Vec3(1, 2, 2) / 3.0;
  k.normalVelocity = -0.3;
  k.tangentialVelocity = Vec3(2, -1, 0) / std::sqrt(5.0) * 0.7;                              // orthogonal to the normal
  for (const Vec3& start : {Vec3(0, 0, 0), Vec3(1e-4, 0, -0.5e-4), Vec3(0.2, -0.1, 0.0)}) {  // sticking, sliding
    ContactKinematics mirrored = k;
    mirrored.normal = -k.normal;
    mirrored.tangentialVelocity = -k.tangentialVelocity;
    Vec3 spring = start, mirroredSpring = -start;
    const ContactForce f = law.evaluate(k, spring);
    const ContactForce g = law.evaluate(mirrored, mirroredSpring);
    EXPECT_EQ(g.normal, f.normal);
    EXPECT_EQ(g.tangential, Vec3(-f.tangential));
    EXPECT_EQ(mirroredSpring, Vec3(-spring));
  }
}

TYPED_TEST(ForceLawContract, AContactKeepsASpringOnlyUnderALawWithHistory) {
  const TypeParam law = TypeParam::example();
  ContactKinematics k = restingContact(-1e-3);
  k.tangentialVelocity = Vec3(0.1, 0, 0);
  Vec3 spring = Vec3::Zero();
  for (int n = 0; n < 10; ++n) law.evaluate(k, spring);
  EXPECT_EQ(spring.norm() > 0.0, law.keepsHistory());
  EXPECT_GT(law.collisionTime(0.5, kCurvatureRadius), 0.0);
  EXPECT_GE(law.normalDamping(0.5, -1e-3, kCurvatureRadius), 0.0);
  EXPECT_FALSE(law.inconsistency().has_value()) << "the example must be a valid law";
}

TYPED_TEST(ForceLawContract, APourRestartsBitForBit) {
  CaseDescription c = support::frictionalPentagonPour(5);
  const TypeParam law = TypeParam::example();
  c.law = law;
  support::expectResumeIsExact(c, 3000, 2000, 2, law.keepsHistory());
}

}  // namespace
}  // namespace rdem
