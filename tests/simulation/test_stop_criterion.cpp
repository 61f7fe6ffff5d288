// The compaction's stop criterion on hand-made energy histories.
#include <gtest/gtest.h>

#include "simulation/stop_criterion.hpp"

namespace rdem {
namespace {

TEST(StopCriterion, StopsOnlyWhenKineticIsSmallAndElasticSteadyOverTheWindow) {
  StopSettings s;
  s.kineticRatio = 1e-4;
  s.elasticTolerance = 1e-3;
  s.window = 1000;
  StopCriterion stop(s);
  // Kinetic small from the start, but the elastic energy still rises by 1 % per 100 steps.
  long step = 0;
  double elastic = 1.0;
  for (; step < 5000; step += 100, elastic *= 1.01) ASSERT_FALSE(stop.update(step, 1e-6, elastic)) << step;
  // Then it settles from step 5000 on: the stop comes when the window [step - 1000, step]
  // holds steady samples only, i.e. at 5000 + 1000.
  long stoppedAt = -1;
  for (; step < 10000; step += 100)
    if (stop.update(step, 1e-6, elastic)) {
      stoppedAt = step;
      break;
    }
  EXPECT_EQ(stoppedAt, 6000);
  EXPECT_EQ(stop.reason(), "energy");
}

TEST(StopCriterion, KineticAboveTheRatioKeepsRunning) {
  StopSettings s;
  s.window = 100;
  StopCriterion stop(s);
  for (long step = 0; step < 10000; step += 100) ASSERT_FALSE(stop.update(step, 2e-4, 1.0));
}

TEST(StopCriterion, MaxStepsEndsTheRunAndSaysSo) {
  StopSettings s;
  s.maxSteps = 500;
  StopCriterion stop(s);
  EXPECT_FALSE(stop.update(400, 1.0, 0.0));
  EXPECT_TRUE(stop.update(500, 1.0, 0.0));
  EXPECT_EQ(stop.reason(), "max_steps");
}

}  // namespace
}  // namespace rdem
