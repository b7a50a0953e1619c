#include "balancer/load_meter.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/cpu_clock.h"

namespace dsim::balancer {
namespace {

using Clock = LoadMeter::Clock;
using std::chrono::milliseconds;

// Sources a test sets by hand; the meter reads them through LoadMeterSources.
struct FakeSources {
  std::optional<Schedstat> schedstat = Schedstat{};
  double thread_cpu_s = 0, share = 0, group_cpu_s = 0;
  Clock::time_point now{};
  int share_reads = 0, group_reads = 0;
  std::vector<std::string> warnings;

  LoadMeterSources Sources() {
    LoadMeterSources s;
    s.schedstat = [this] { return schedstat; };
    s.thread_cpu_s = [this] { return thread_cpu_s; };
    s.quota_share = [this] {
      ++share_reads;
      return share;
    };
    s.group_cpu_s = [this] {
      ++group_reads;
      return group_cpu_s;
    };
    s.now = [this] { return now; };
    s.warn = [this](const std::string& text) { warnings.push_back(text); };
    return s;
  }
};

TEST(LoadMeter, TheFirstIterationCountsItsCpuTimeAsOnCpuAndNoWait) {
  FakeSources f;
  // The thread's totals since it started: not the first iteration's.
  f.schedstat = Schedstat{5.0, 7.0};
  LoadMeter m("sim_node 3", f.Sources());
  m.BeginComputation(0);
  m.EndIteration(true, 0.001);
  EXPECT_DOUBLE_EQ(m.load().work_s(), 0.001);
  // 0.001 s on a CPU and no wait: a factor of 1 (5 + 7 over 5 would be 2.4).
  EXPECT_DOUBLE_EQ(m.load().speed_factor(), 1.0);
  EXPECT_TRUE(f.warnings.empty());
}

TEST(LoadMeter, TheSpeedFactorComesFromTheSchedstatDeltas) {
  FakeSources f;
  f.schedstat = Schedstat{5.0, 7.0};
  LoadMeter m("sim_node 3", f.Sources());
  m.BeginComputation(0);
  m.EndIteration(true, 0.001);
  f.schedstat = Schedstat{5.02, 7.03};
  m.BeginComputation(0);
  m.EndIteration(false, 0.003);
  const double d_on = 5.02 - 5.0, d_wait = 7.03 - 7.0;
  // One block of the two iterations' runnable time (0.051 s >= kSpeedBlockS).
  ASSERT_GE(0.001 + d_on + d_wait, LoadEstimator::kSpeedBlockS);
  const double on = 0.001 + d_on;
  EXPECT_DOUBLE_EQ(m.load().speed_factor(), (on + d_wait) / on);
  EXPECT_DOUBLE_EQ(m.load().work_s(), 0.5 * (0.001 + 0.003));
  EXPECT_DOUBLE_EQ(m.load().iteration_s(), m.load().work_s() * m.load().speed_factor());

  // The next iteration's deltas are from the last reading: a block of 0.03 on, 0.03 waiting.
  f.schedstat = Schedstat{5.05, 7.06};
  m.BeginComputation(0);
  m.EndIteration(false, 0.003);
  LoadEstimator reference;
  reference.Add(0.001, 0.001, 0, true);
  reference.Add(0.003, d_on, d_wait, false);
  reference.Add(0.003, 5.05 - 5.02, 7.06 - 7.03, false);
  EXPECT_EQ(m.load().speed_factor(), reference.speed_factor());
  EXPECT_EQ(m.load().work_s(), reference.work_s());
}

TEST(LoadMeter, WithoutSchedstatTheFactorIsOneAndTheWarningComesOnce) {
  FakeSources f;
  f.schedstat = std::nullopt;
  LoadMeter m("sim_node 3", f.Sources());
  for (int k = 0; k < 40; ++k) {
    m.BeginComputation(0);
    m.EndIteration(k == 0, 0.002);
  }
  // 80 ms of CPU time, blocks of it with no wait: 1.
  EXPECT_DOUBLE_EQ(m.load().speed_factor(), 1.0);
  EXPECT_DOUBLE_EQ(m.load().work_s(), 0.002);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_EQ(f.warnings[0], "sim_node 3: no /proc/thread-self/schedstat; the speed factor stays 1");
}

TEST(LoadMeter, WithoutAQuotaTheGroupIsNotRead) {
  FakeSources f;
  LoadMeter m("sim_node 3", f.Sources());
  for (int k = 0; k < 3; ++k) {
    f.now += milliseconds(50);
    m.BeginComputation(0);
    m.EndIteration(k == 0, 0.001);
  }
  EXPECT_EQ(f.group_reads, 0);
  EXPECT_FALSE(m.load().speed_from_quota());
}

TEST(LoadMeter, AQuotaSplitsByWhatTheThreadAndTheRestOfTheGroupUsedWhileItComputed) {
  FakeSources f;
  f.share = 0.5;
  f.thread_cpu_s = 1.0;
  f.group_cpu_s = 10.0;
  LoadMeter m("sim_node 3", f.Sources());
  EXPECT_EQ(m.QuotaShare(), 0.5);
  // Iteration 1 at t = 0: the thread computes 4 ms, the rest of the group 2 ms meanwhile.
  m.BeginComputation(f.thread_cpu_s);
  f.thread_cpu_s = 1.004;
  f.group_cpu_s = 10.006;
  m.EndIteration(true, 0.004);
  // No loop before the first: nothing of 20 ms yet.
  EXPECT_FALSE(m.load().speed_from_quota());

  // Iteration 2: the rest of the group uses 2 ms while the thread waits, 2 ms while it computes
  // 4 ms, and the loop since the last iteration's end takes 30 ms.
  f.now += milliseconds(25);
  f.thread_cpu_s = 1.010;
  f.group_cpu_s = 10.012;
  m.BeginComputation(f.thread_cpu_s);
  f.thread_cpu_s = 1.014;
  f.group_cpu_s = 10.018;
  f.now += milliseconds(5);
  m.EndIteration(false, 0.004);

  QuotaSample q1;
  q1.share = 0.5;
  q1.others_compute_s = (10.006 - 10.0) - (1.004 - 1.0);
  q1.thread_compute_s = 1.004 - 1.0;
  QuotaSample q2;
  q2.share = 0.5;
  q2.others_compute_s = (10.018 - 10.012) - (1.014 - 1.010);
  q2.thread_compute_s = 1.014 - 1.010;
  q2.others_loop_s = (10.018 - 10.006) - (1.014 - 1.004);
  q2.loop_s = 0.030;
  LoadEstimator reference;
  reference.Add(0.004, 0.004, 0, true, q1);
  reference.Add(0.004, 0, 0, false, q2);
  ASSERT_TRUE(m.load().speed_from_quota());
  EXPECT_DOUBLE_EQ(m.load().speed_factor(), reference.speed_factor());
  // The thread used 8 of the 12 ms computed: two thirds of the half core, a factor of 3.
  EXPECT_NEAR(m.load().speed_factor(), 3.0, 1e-9);
  EXPECT_NEAR(m.load().iteration_s(), 0.012, 1e-12);
}

TEST(LoadMeter, TheShareIsReadAgainOnlyAfter100Ms) {
  FakeSources f;
  f.share = 0.5;
  LoadMeter m("sim_node 3", f.Sources());
  m.BeginComputation(0);
  EXPECT_EQ(f.share_reads, 1);
  EXPECT_EQ(f.group_reads, 1);
  // The quota goes; within 100 ms the meter still counts it and reads the group.
  f.share = 0;
  f.now += milliseconds(50);
  m.BeginComputation(0);
  f.now += LoadMeter::kQuotaRecheck - milliseconds(50);
  m.BeginComputation(0);
  EXPECT_EQ(f.share_reads, 1);
  EXPECT_EQ(f.group_reads, 3);
  // Past 100 ms it reads the share again: no quota, the group is left alone.
  f.now += milliseconds(1);
  m.BeginComputation(0);
  EXPECT_EQ(f.share_reads, 2);
  EXPECT_EQ(f.group_reads, 3);
  m.EndIteration(true, 0.001);
  EXPECT_EQ(f.group_reads, 3);
}

TEST(LoadMeter, RestartSmoothingRestartsTheWorkTimesOnce) {
  FakeSources f;
  LoadMeter restarted("sim_node 1", f.Sources()), steady("sim_node 2", f.Sources());
  for (LoadMeter* m : {&restarted, &steady}) {
    for (int k = 0; k < 3; ++k) m->EndIteration(k == 0, 0.001);
  }
  restarted.RestartSmoothing();
  restarted.EndIteration(false, 0.005);
  steady.EndIteration(false, 0.005);
  EXPECT_DOUBLE_EQ(restarted.load().work_s(), 0.005);
  EXPECT_DOUBLE_EQ(steady.load().work_s(), 0.001);
  // Once: the next iteration adds to the new window.
  restarted.EndIteration(false, 0.003);
  EXPECT_DOUBLE_EQ(restarted.load().work_s(), 0.5 * (0.005 + 0.003));
}

TEST(LoadMeter, ObjectCostWindowsGrowAndReport) {
  FakeSources f;
  LoadMeter m("sim_node 3", f.Sources());
  m.ResizeObjects(2);
  m.AddObject();
  ASSERT_EQ(m.object_count(), 3u);
  m.AddObjectCost(2, 0.003);
  m.AddObjectCost(2, 0.001);
  m.AddObjectCost(2, 0.002);
  m.AddObjectCost(0, 0.004);
  EXPECT_DOUBLE_EQ(m.cost(2).cost_s(), 0.002);
  EXPECT_DOUBLE_EQ(m.cost(0).cost_s(), 0.004);
  EXPECT_DOUBLE_EQ(m.cost(1).cost_s(), 0.0);
  m.ClearObjectCost(2);
  EXPECT_DOUBLE_EQ(m.cost(2).cost_s(), 0.0);
  EXPECT_DOUBLE_EQ(m.cost(0).cost_s(), 0.004);
  // Resizing starts every window afresh.
  m.ResizeObjects(4);
  ASSERT_EQ(m.object_count(), 4u);
  EXPECT_DOUBLE_EQ(m.cost(0).cost_s(), 0.0);
}

TEST(LoadMeter, TheRealSourcesOnThisThreadGiveAFiniteT) {
  LoadMeter m("load_meter_test");
  for (int k = 0; k < 5; ++k) {
    const double cpu0 = ThreadCpuS();
    m.BeginComputation(cpu0);
    volatile double x = 0;
    while (ThreadCpuS() < cpu0 + 0.003) x = x + 1;
    m.EndIteration(k == 0, ThreadCpuS() - cpu0);
  }
  EXPECT_GT(m.load().work_s(), 0.0);
  EXPECT_GE(m.load().speed_factor(), 1.0);
  EXPECT_GT(m.load().iteration_s(), 0.0);
  EXPECT_TRUE(std::isfinite(m.load().iteration_s()));
  EXPECT_GE(m.QuotaShare(), 0.0);
}

}  // namespace
}  // namespace dsim::balancer
