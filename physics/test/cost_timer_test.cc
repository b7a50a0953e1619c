#include "physics/cost_timer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "common/cpu_clock.h"

namespace dsim {
namespace {

TEST(OffCpuFrom, TakesTheOffCpuTimeFromTheLargestItemsFirst) {
  // A throttle of 2 ms inside the second of three items of 0.2 ms: that item read 2.2 ms.
  std::vector<double> dt = {0.2e-3, 2.2e-3, 0.2e-3};
  OffCpuFrom(&dt, 2e-3);
  EXPECT_NEAR(dt[0], 0.2e-3, 1e-15);
  EXPECT_NEAR(dt[1], 0.2e-3, 1e-15);
  EXPECT_NEAR(dt[2], 0.2e-3, 1e-15);
  // More off-CPU time than the largest item held: the next largest gives the rest; no item
  // goes below 0.
  dt = {1e-3, 3e-3, 2e-3};
  OffCpuFrom(&dt, 4e-3);
  EXPECT_NEAR(dt[1], 0, 1e-15);
  EXPECT_NEAR(dt[2], 1e-3, 1e-15);
  EXPECT_NEAR(dt[0], 1e-3, 1e-15);
  dt = {1e-3};
  OffCpuFrom(&dt, 5e-3);
  EXPECT_EQ(dt[0], 0.0);
  OffCpuFrom(&dt, -1);  // nothing to take
  EXPECT_EQ(dt[0], 0.0);
}

// Busy for `s` of the thread's CPU time.
void Compute(double s) {
  const double until = ThreadCpuS() + s;
  volatile double x = 1;
  while (ThreadCpuS() < until) x = x * 1.0000001 + 1e-9;
}

TEST(CostTimer, AnItemThatSleepsCostsItsCpuTimeNotItsWallTime) {
  // Three bodies of 1 ms of CPU each; the middle one also sleeps 20 ms (off the CPU, as under a
  // preemption or a quota's throttle). Its cost is its CPU time, within what the clocks and
  // the scheduler's accounting allow; the others keep theirs.
  CostTimer t;
  t.Reset(3);
  t.Start();
  Compute(1e-3);
  t.Item(0, 1.0);
  Compute(0.5e-3);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  Compute(0.5e-3);
  t.Item(1, 1.0);
  Compute(1e-3);
  t.Item(2, 1.0);
  t.Finish();
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(t.cost_s(i), 0.8e-3) << "body " << i;
    EXPECT_LT(t.cost_s(i), 2.5e-3) << "body " << i;  // not the 21 ms of wall time
  }
  EXPECT_EQ(t.cost_s(3), 0.0);
}

TEST(CostTimer, APairSplitsItsTimeAndCostsAccumulateUntilReset) {
  CostTimer t;
  t.Reset(2);
  t.Start();
  Compute(1e-3);
  t.Item(0, 0.5, 1, 0.5);
  Compute(1e-3);
  t.Item(1, 1.0);
  t.Finish();
  // Body 0: half the pair; body 1: the other half and its own item.
  EXPECT_NEAR(t.cost_s(1) - t.cost_s(0), 1e-3, 0.5e-3);
  EXPECT_NEAR(t.cost_s(0), 0.5e-3, 0.4e-3);
  const double before = t.cost_s(1);
  t.Start();
  Compute(0.5e-3);
  t.Item(1, 1.0);
  t.Finish();
  EXPECT_GT(t.cost_s(1), before + 0.3e-3);
  t.Reset(2);
  EXPECT_EQ(t.cost_s(0), 0.0);
  EXPECT_EQ(t.cost_s(1), 0.0);
}

}  // namespace
}  // namespace dsim
