// Triggers (run/trigger.hpp): which steps a period, a step and their union fire at, and a
// wall-time trigger that fires once its interval has passed since it last fired.
#include <gtest/gtest.h>

#include <vector>

#include "run/trigger.hpp"

namespace rdem {
namespace {

std::vector<long> firingSteps(Trigger t, long from, long to) {
  std::vector<long> steps;
  for (long s = from; s <= to; ++s)
    if (t.fires(s, 0.0)) steps.push_back(s);
  return steps;
}

TEST(Trigger, PeriodCountsFromItsOriginAndNotAtIt) {
  EXPECT_EQ(firingSteps(Trigger::everySteps(3), 0, 10), (std::vector<long>{3, 6, 9}));
  EXPECT_EQ(firingSteps(Trigger::everySteps(4, 2), 0, 11), (std::vector<long>{6, 10}));
}

TEST(Trigger, OrElseFiresAtEitherAndOnceAtACommonStep) {
  EXPECT_EQ(firingSteps(Trigger::everySteps(5).orElse(Trigger::atStep(7)), 1, 12), (std::vector<long>{5, 7, 10}));
  EXPECT_EQ(firingSteps(Trigger::everySteps(5).orElse(Trigger::atStep(10)), 1, 12), (std::vector<long>{5, 10}));
}

TEST(Trigger, DefaultNeverFires) { EXPECT_TRUE(firingSteps(Trigger(), 0, 100).empty()); }

TEST(Trigger, SecondsFireAfterTheIntervalSinceTheLastFiring) {
  Trigger t = Trigger::everySeconds(1.0);
  EXPECT_FALSE(t.fires(1, 0.5));
  EXPECT_TRUE(t.fires(2, 1.0));
  EXPECT_FALSE(t.fires(3, 1.9));
  EXPECT_TRUE(t.fires(4, 2.0));
}

TEST(Trigger, ANonPositivePeriodIsRefused) {
  EXPECT_THROW(Trigger::everySteps(0), std::invalid_argument);
  EXPECT_THROW(Trigger::everySteps(-2), std::invalid_argument);
}

}  // namespace
}  // namespace rdem
