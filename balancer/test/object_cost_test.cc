#include "balancer/object_cost.h"

#include <gtest/gtest.h>

#include <limits>

namespace dsim::balancer {
namespace {

TEST(ObjectCostWindow, ZeroBeforeTheFirstSampleAndAfterClear) {
  ObjectCostWindow w;
  EXPECT_EQ(w.cost_s(), 0.0);
  w.Add(0.3e-3);
  EXPECT_DOUBLE_EQ(w.cost_s(), 0.3e-3);
  w.Clear();
  EXPECT_EQ(w.cost_s(), 0.0);
  w.Add(0.5e-3);  // a fresh window: the old samples are gone
  EXPECT_DOUBLE_EQ(w.cost_s(), 0.5e-3);
}

// A CPU quota throttles whichever object is computing when the quota runs out: a 0.2 ms object
// then measures the rest of a 5 ms period. Two such steps in five leave the median the object's
// cost; a running mean of weight 0.2 would read 1.5-4x it.
TEST(ObjectCostWindow, TwoThrottledStepsInFiveDoNotMoveIt) {
  ObjectCostWindow w;
  const double cost = 0.2e-3, throttled = 3.5e-3;
  for (double s : {cost, throttled, cost, throttled, cost}) w.Add(s);
  EXPECT_DOUBLE_EQ(w.cost_s(), cost);
}

// A contact makes the object 5x as costly from one step on: the median shows it from the third
// step, as soon as the new cost is a majority of the window.
TEST(ObjectCostWindow, FollowsARealChangeWithinThreeSteps) {
  ObjectCostWindow w;
  for (int k = 0; k < 5; ++k) w.Add(0.2e-3);
  w.Add(1e-3);
  w.Add(1e-3);
  EXPECT_DOUBLE_EQ(w.cost_s(), 0.2e-3);
  w.Add(1e-3);
  EXPECT_DOUBLE_EQ(w.cost_s(), 1e-3);
}

TEST(ObjectCostWindow, EvenCountIsTheMeanOfTheMiddleTwo) {
  ObjectCostWindow w;
  w.Add(1.0);
  w.Add(3.0);
  EXPECT_DOUBLE_EQ(w.cost_s(), 2.0);
}

TEST(ObjectCostWindow, IgnoresNegativeAndNonFiniteSamples) {
  ObjectCostWindow w;
  w.Add(0.4e-3);
  w.Add(-1.0);
  w.Add(std::numeric_limits<double>::quiet_NaN());
  w.Add(std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(w.cost_s(), 0.4e-3);
}

}  // namespace
}  // namespace dsim::balancer
