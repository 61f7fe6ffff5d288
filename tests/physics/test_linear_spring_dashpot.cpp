// The law's damping ratio (eq. 2) is kept per thread for the last restitution seen; two
// laws used in turn on one thread must each still get their own xi_n.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/math.hpp"
#include "physics/linear_spring_dashpot.hpp"

using namespace rdem;

TEST(LinearSpringDashpot, DampingRatioFollowsTheRestitutionOfEachLaw) {
  LinearSpringDashpot soft, hard;
  soft.restitution = 0.3;
  hard.restitution = 0.9;
  auto xi = [](double e) { return -std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi); };
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(soft.dampingRatio(), xi(0.3));
    EXPECT_DOUBLE_EQ(hard.dampingRatio(), xi(0.9));
  }
  soft.restitution = 1.0;  // a parameter changed after use
  EXPECT_EQ(soft.dampingRatio(), 0.0);
  EXPECT_DOUBLE_EQ(soft.normalDamping(2.0), 0.0);
  EXPECT_DOUBLE_EQ(hard.normalDamping(2.0), 2.0 * xi(0.9) * std::sqrt(hard.normalStiffness * 2.0));
}

TEST(LinearSpringDashpot, OnlyAFrictionalLawWithATangentialSpringKeepsHistory) {
  LinearSpringDashpot law;
  law.friction = 0.0;
  law.tangentialStiffness = 100.0;
  EXPECT_FALSE(law.keepsHistory());
  law.friction = 0.5;
  EXPECT_TRUE(law.keepsHistory());
  law.tangentialStiffness = 0.0;
  EXPECT_FALSE(law.keepsHistory());
}
