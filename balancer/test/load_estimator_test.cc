#include "balancer/load_estimator.h"

#include <gtest/gtest.h>

namespace dsim::balancer {
namespace {

TEST(LoadEstimator, IsTheMedianCpuTimeOnACoreOfItsOwn) {
  LoadEstimator e;
  EXPECT_EQ(e.iteration_s(), 0.0);
  // Wall = CPU: share 1. A preempted iteration (an outlier CPU time) does not move the median.
  const double cpu[] = {0.010, 0.011, 0.009, 0.050, 0.010};
  for (int i = 0; i < 5; ++i) e.Add(cpu[i], cpu[i], i == 0);
  EXPECT_DOUBLE_EQ(e.share(), 1.0);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.010);
}

TEST(LoadEstimator, SharingACoreDoublesTheEstimate) {
  LoadEstimator e;
  // Every iteration takes twice its CPU time in wall time: another busy process on the core.
  for (int i = 0; i < 20; ++i) e.Add(0.020, 0.010, i == 0);
  EXPECT_DOUBLE_EQ(e.share(), 2.0);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.020);
}

TEST(LoadEstimator, AShareBelowOneCountsAsOne) {
  LoadEstimator e;
  // CPU time above wall time (several threads of the process): the share is never below 1.
  e.Add(0.010, 0.015, true);
  EXPECT_DOUBLE_EQ(e.share(), 1.0);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.015);
}

TEST(LoadEstimator, ARestartForgetsTheOldCpuTimesButNotTheShare) {
  LoadEstimator e;
  for (int i = 0; i < 9; ++i) e.Add(0.020, 0.010, i == 0);  // share 2
  // The owned set changed: half the work. The median is of the new iterations only, the share
  // still of the last kShareWindow iterations.
  e.Add(0.010, 0.005, true);
  EXPECT_DOUBLE_EQ(e.share(), (9 * 0.020 + 0.010) / (9 * 0.010 + 0.005));
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.005 * e.share());
}

TEST(LoadEstimator, WindowsAreBounded) {
  LoadEstimator e;
  for (int i = 0; i < 100; ++i) e.Add(0.030, 0.030, i == 0);
  // Only the last kTimingWindow CPU times count: nine fast ones replace the slow history.
  for (size_t i = 0; i < LoadEstimator::kTimingWindow; ++i) e.Add(0.010, 0.010, false);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.010);
  // The share window: 16 iterations at share 1.5 after a history at share 1.
  for (size_t i = 0; i < LoadEstimator::kShareWindow; ++i) e.Add(0.015, 0.010, false);
  EXPECT_DOUBLE_EQ(e.share(), 1.5);
}

TEST(LoadEstimator, NoCpuTimeMeansShareOne) {
  LoadEstimator e;
  e.Add(0.010, 0.0, true);
  EXPECT_DOUBLE_EQ(e.share(), 1.0);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.0);
}

}  // namespace
}  // namespace dsim::balancer
