// The progress line's estimate of the steps left to the stop criterion, against the closed
// form for an exponential decay of E_kin/E_el: steps = tau ln(ratio_now / threshold).
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/stop_estimate.hpp"

using namespace rdem;

TEST(StopEstimate, ExponentialDecayIsExtrapolatedToTheThreshold) {
  StopSettings settings;
  settings.kineticRatio = 1e-4;
  StopEstimate estimate(settings, 20);
  const double tau = 5000.0, elastic = 3.0;
  long step = 0;
  for (; step <= 30000; step += 100) estimate.add(step, elastic * 0.5 * std::exp(-step / tau), elastic);
  step -= 100;
  const double expected = tau * std::log(0.5 * std::exp(-step / tau) / settings.kineticRatio);
  // The fit is exact for exact data: only rounding of a 20-point least squares remains.
  EXPECT_NEAR(estimate.stepsLeft(0.0), expected, 1e-6 * expected);
}

TEST(StopEstimate, AnUnsettledElasticEnergyAddsItsWindow) {
  StopSettings settings;
  settings.kineticRatio = 1e-2;
  settings.window = 2000;
  StopEstimate estimate(settings);
  for (long step = 0; step < 1000; step += 100) estimate.add(step, 1e-3, 1.0);  // already below the threshold
  EXPECT_EQ(estimate.stepsLeft(0.0), 0.0);
  EXPECT_EQ(estimate.stepsLeft(2 * settings.elasticTolerance), 2000.0);
}

TEST(StopEstimate, NoTrendNoEstimate) {
  StopSettings settings;
  StopEstimate growing(settings), flat(settings), empty(settings);
  for (long step = 0; step < 1000; step += 100) {
    growing.add(step, 1e-3 * (1 + step), 1.0);
    flat.add(step, 0.5, 1.0);
  }
  EXPECT_LT(growing.stepsLeft(0.0), 0.0);
  EXPECT_LT(flat.stepsLeft(0.0), 0.0);
  EXPECT_LT(empty.stepsLeft(0.0), 0.0);
}
