#include "balancer/load_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace dsim::balancer {
namespace {

struct Row {
  double work_s, on_cpu_s, wait_s;
};

// balancer/test/data/quota045_load.csv: a thread under a CPU quota of 0.45 of a core (period
// 5 ms), an outside busy process in its group from row 200 (the file's header says how).
std::vector<Row> Recorded() {
  std::ifstream in(std::string(DSIM_SOURCE_DIR) + "/balancer/test/data/quota045_load.csv");
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    Row r{};
    char comma = 0;
    std::istringstream ss(line);
    ss >> r.work_s >> comma >> r.on_cpu_s >> comma >> r.wait_s;
    rows.push_back(r);
  }
  return rows;
}

// The speed over rows [from, to) as one ratio of sums: over hundreds of quota periods, what
// the thread got while runnable.
double SpeedOver(const std::vector<Row>& rows, size_t from, size_t to) {
  double on = 0, wait = 0;
  for (size_t k = from; k < to; ++k) {
    on += rows[k].on_cpu_s;
    wait += rows[k].wait_s;
  }
  return (on + wait) / on;
}

TEST(LoadEstimator, SeparatesTheWorkFromTheSpeedOfARecordedQuotaAndOutsideLoad) {
  const std::vector<Row> rows = Recorded();
  ASSERT_EQ(rows.size(), 400u);
  LoadEstimator e;
  // A block of kSpeedBlockS of runnable time spans 10 periods of 5 ms: off by at most one
  // period's quota, a tenth.
  const double block_error = 5e-3 / LoadEstimator::kSpeedBlockS;
  for (size_t k = 0; k < 200; ++k) e.Add(rows[k].work_s, rows[k].on_cpu_s, rows[k].wait_s, k == 0);
  const double quota_only = SpeedOver(rows, 100, 200);
  // The quota's bound: a thread that also sleeps may get more than 0.45 while runnable, never
  // less than the quota allows its group.
  EXPECT_GT(quota_only, 1.5);
  EXPECT_NEAR(e.speed_factor(), quota_only, block_error * quota_only);
  std::vector<double> last;
  for (size_t k = 200 - LoadEstimator::kWorkWindow; k < 200; ++k) last.push_back(rows[k].work_s);
  std::nth_element(last.begin(), last.begin() + 4, last.end());
  EXPECT_DOUBLE_EQ(e.work_s(), last[4]);
  EXPECT_DOUBLE_EQ(e.iteration_s(), e.work_s() * e.speed_factor());

  // The outside load halves (about) what the thread gets of the quota. The estimate moves
  // within two blocks and a part of the block that straddles the start.
  double runnable_since_load = 0;
  const double threshold = 0.5 * (quota_only + SpeedOver(rows, 300, 400));
  bool moved = false;
  for (size_t k = 200; k < 400; ++k) {
    e.Add(rows[k].work_s, rows[k].on_cpu_s, rows[k].wait_s, false);
    if (!moved) runnable_since_load += rows[k].on_cpu_s + rows[k].wait_s;
    if (!moved && e.speed_factor() > threshold) moved = true;
  }
  EXPECT_TRUE(moved);
  // Two blocks, the straddling one and the last row's overshoot past a block's end.
  EXPECT_LE(runnable_since_load, 3 * LoadEstimator::kSpeedBlockS + 0.03);
  const double loaded = SpeedOver(rows, 300, 400);
  EXPECT_GT(loaded, 1.5 * quota_only);
  // Now also the split of each period with the busy process varies from block to block
  // (4.1-6.2 in this recording): off by up to a period for the quota and one for the split.
  EXPECT_NEAR(e.speed_factor(), loaded, 2 * block_error * loaded);
}

TEST(LoadEstimator, OnACoreOfItsOwnTIsTheMedianCpuTime) {
  // The 4x of the old share: 0.24 ms of CPU in a compute section of ~1 ms wall, the rest
  // blocked in DDS calls and at the gate. No time waiting runnable: speed factor 1, T the CPU
  // time. A slow iteration (a page fault) does not move the median.
  LoadEstimator e;
  EXPECT_EQ(e.iteration_s(), 0.0);
  EXPECT_EQ(e.speed_factor(), 1.0);
  const double work[] = {0.24e-3, 0.25e-3, 0.23e-3, 1.9e-3, 0.24e-3};
  for (int i = 0; i < 5; ++i) e.Add(work[i], work[i] + 0.05e-3, 0, i == 0);
  EXPECT_DOUBLE_EQ(e.speed_factor(), 1.0);
  EXPECT_DOUBLE_EQ(e.work_s(), 0.24e-3);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.24e-3);
}

TEST(LoadEstimator, ASinglePreemptedBlockDoesNotMoveTheSpeed) {
  LoadEstimator e;
  // 10 ms iterations on a core shared with one busy process: 10 ms on a CPU, 10 ms waiting.
  for (int i = 0; i < 30; ++i) e.Add(0.010, 0.010, 0.010, i == 0);
  EXPECT_DOUBLE_EQ(e.speed_factor(), 2.0);
  // One iteration preempted for 200 ms: its block's ratio is large, the median is not.
  e.Add(0.010, 0.010, 0.200, false);
  for (int i = 0; i < 3; ++i) e.Add(0.010, 0.010, 0.010, false);
  EXPECT_DOUBLE_EQ(e.speed_factor(), 2.0);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.020);
}

TEST(LoadEstimator, ARestartForgetsTheWorkButNotTheSpeed) {
  LoadEstimator e;
  for (int i = 0; i < 20; ++i) e.Add(0.010, 0.010, 0.015, i == 0);  // speed 2.5
  // The owned set changed: half the work. The median is of the new iterations only.
  e.Add(0.005, 0.005, 0.0075, true);
  EXPECT_DOUBLE_EQ(e.work_s(), 0.005);
  EXPECT_DOUBLE_EQ(e.speed_factor(), 2.5);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.0125);
}

TEST(LoadEstimator, WindowsAreBounded) {
  LoadEstimator e;
  for (int i = 0; i < 100; ++i) e.Add(0.030, 0.030, 0.030, i == 0);  // speed 2
  for (size_t i = 0; i < LoadEstimator::kWorkWindow; ++i) e.Add(0.010, 0.010, 0.0, false);
  EXPECT_DOUBLE_EQ(e.work_s(), 0.010);
  // kSpeedBlocks blocks at speed 1 replace the history at 2 (50 ms of runnable time each).
  for (int i = 0; i < 5 * static_cast<int>(LoadEstimator::kSpeedBlocks); ++i)
    e.Add(0.010, 0.010, 0.0, false);
  EXPECT_DOUBLE_EQ(e.speed_factor(), 1.0);
}

TEST(LoadEstimator, BeforeTheFirstBlockThePartSeenSoFarCounts) {
  LoadEstimator e;
  e.Add(0.002, 0.002, 0.006, true);  // 8 ms of a 50 ms block: speed 4 so far
  EXPECT_DOUBLE_EQ(e.speed_factor(), 4.0);
  EXPECT_DOUBLE_EQ(e.iteration_s(), 0.008);
}

// One iteration of 4 ms: 1 ms of computation at full speed on a 0.5-core quota, the rest at the
// gate. The quota's sample: the stepping thread computed 1 ms while the rest of the group
// used `others_ms` of CPU; over the whole 4 ms loop the rest used `others_loop_ms`.
QuotaSample Quota(double share, double thread_ms, double others_ms, double others_loop_ms) {
  return {share, 1e-3 * others_ms, 1e-3 * thread_ms, 1e-3 * others_loop_ms, 4e-3};
}

TEST(LoadEstimator, ANodeThatWaitsAtTheGateIsAsSlowAsItsQuota) {
  // The thread computes on quota left within a period and is never throttled (the run delay
  // says 1), but its machine is half a core, of which its DDS threads take a tenth of what it
  // takes: 0.5 x 1 / 1.1 of a core while it computes, a speed factor of 2.2.
  LoadEstimator e;
  for (int i = 0; i < 40; ++i) e.Add(1e-3, 1e-3, 0, i == 0, Quota(0.5, 1, 0.1, 0.2));
  EXPECT_NEAR(e.speed_factor(), 2.2, 1e-9);
  EXPECT_NEAR(e.iteration_s(), 2.2e-3, 1e-12);
}

TEST(LoadEstimator, ACoTenantInTheGroupShowsWithinTwoQuotaBlocks) {
  // From iteration 20 a busy process in the group uses as much CPU as the thread while it
  // computes: it gets half the quota, 0.25 of a core (speed factor 4).
  LoadEstimator e;
  for (int i = 0; i < 20; ++i) e.Add(1e-3, 1e-3, 0, i == 0, Quota(0.5, 1, 0, 0));
  EXPECT_NEAR(e.speed_factor(), 2.0, 1e-9);
  int moved_after = -1;
  for (int i = 0; i < 40; ++i) {
    e.Add(1e-3, 1e-3, 1e-3, false, Quota(0.5, 1, 1, 3));
    if (moved_after < 0 && e.speed_factor() > 3) moved_after = i + 1;
  }
  EXPECT_NEAR(e.speed_factor(), 4.0, 1e-9);
  // Two of the three blocks of kQuotaBlockS of loop time (4 ms an iteration), the first of
  // which may straddle the start.
  ASSERT_GT(moved_after, 0);
  EXPECT_LE(moved_after * 4e-3, 3 * LoadEstimator::kQuotaBlockS + 1e-9);
}

TEST(LoadEstimator, ACoTenantWhoseShareSwingsDoesNotSwingTheSpeed) {
  // A 0.6-core group; from iteration 40 a busy process whose part of the quota swings from
  // block to block (block factors 2.6 to 4.3 around 3.3, as node 1's under the experiment's
  // load). The other's CPU time per 1 ms of the thread's for a factor F: 0.6 F - 1.
  const std::vector<double> swing = {2.6, 4.3, 3.3, 4.0, 2.8, 3.6, 3.0, 3.9, 2.7, 3.4};
  LoadEstimator e;
  for (int i = 0; i < 40; ++i) e.Add(1e-3, 1e-3, 0, i == 0, Quota(0.6, 1, 0, 0));
  EXPECT_NEAR(e.speed_factor(), 1 / 0.6, 1e-9);
  // Five iterations of 4 ms make a block of kQuotaBlockS.
  const int per_block = static_cast<int>(std::lround(LoadEstimator::kQuotaBlockS / 4e-3));
  int first_seen = -1;
  double lo = 1e9, hi = 0;
  for (int k = 0; k < 60 * per_block; ++k) {
    const double f = swing[static_cast<size_t>(k / per_block) % swing.size()];
    e.Add(1e-3, 1e-3, 1e-3, false, Quota(0.6, 1, 0.6 * f - 1, 0));
    if (first_seen < 0 && e.speed_factor() > 2.5) first_seen = k / per_block + 1;
    if (k >= static_cast<int>(LoadEstimator::kQuotaBlocks) * per_block) {
      lo = std::min(lo, e.speed_factor());
      hi = std::max(hi, e.speed_factor());
    }
  }
  // The load's start restarts the window: seen after kQuotaChangeBlocks blocks (a block may
  // straddle the start). The swing's own scatter does not restart it.
  ASSERT_GT(first_seen, 0);
  EXPECT_LE(first_seen, static_cast<int>(LoadEstimator::kQuotaChangeBlocks) + 1);
  // Then the median of the window, not of the last three blocks: within the middle of the
  // swing (2.8-3.9 of 2.6-4.3), never at its ends.
  EXPECT_GE(lo, 2.8);
  EXPECT_LE(hi, 3.9);
  // And the load's end shows as fast as its start.
  int gone_after = -1;
  for (int k = 0; k < 10 * per_block; ++k) {
    e.Add(1e-3, 1e-3, 0, false, Quota(0.6, 1, 0, 0));
    if (gone_after < 0 && e.speed_factor() < 2) gone_after = k / per_block + 1;
  }
  ASSERT_GT(gone_after, 0);
  EXPECT_LE(gone_after, static_cast<int>(LoadEstimator::kQuotaChangeBlocks) + 1);
  EXPECT_NEAR(e.speed_factor(), 1 / 0.6, 1e-9);
}

TEST(LoadEstimator, ALoadWhoseFirstBlocksReadLowStillShowsWithinTwoBlocks) {
  // From a steady 1.8 (a 0.6-core group with its DDS threads), a load whose first blocks read
  // 2.3 and 3.5, then swing: 2.3 is 1.28x the steady factor, below any fixed threshold that a
  // swing of +-30 % would not also cross, and far past the steady blocks' own scatter.
  const std::vector<double> load = {2.3, 3.5, 2.4, 3.8, 3.0, 3.4, 2.8, 3.6, 3.2};
  LoadEstimator e;
  const int per_block = static_cast<int>(std::lround(LoadEstimator::kQuotaBlockS / 4e-3));
  const std::vector<double> steady = {1.78, 1.80, 1.83, 1.79, 1.81, 1.77, 1.82, 1.80, 1.79, 1.81};
  for (int k = 0; k < static_cast<int>(steady.size()) * per_block; ++k) {
    const double f = steady[static_cast<size_t>(k / per_block)];
    e.Add(1e-3, 1e-3, 0, k == 0, Quota(0.6, 1, 0.6 * f - 1, 0));
  }
  EXPECT_NEAR(e.speed_factor(), 1.80, 0.011);
  int blocks_seen = -1;
  for (int k = 0; k < static_cast<int>(load.size()) * per_block; ++k) {
    const double f = load[static_cast<size_t>(k / per_block)];
    e.Add(1e-3, 1e-3, 1e-3, false, Quota(0.6, 1, 0.6 * f - 1, 0));
    if (blocks_seen < 0 && e.speed_factor() > 2.2) blocks_seen = k / per_block + 1;
  }
  EXPECT_EQ(blocks_seen, static_cast<int>(LoadEstimator::kQuotaChangeBlocks));
  EXPECT_NEAR(e.speed_factor(), 3.2, 0.25);  // the median of the load's blocks
}

TEST(LoadEstimator, TheRunDelayCountsOnlyWellAboveTheQuota) {
  // Throttled within the quota's periods (run delay 2.5 against the quota's 2): the quota's.
  LoadEstimator e;
  for (int i = 0; i < 60; ++i) e.Add(1e-3, 1e-3, 1.5e-3, i == 0, Quota(0.5, 1, 0, 0));
  EXPECT_NEAR(e.speed_factor(), 2.0, 1e-9);
  // A machine whose cores the group does not get (run delay 4, over kRunDelayOverQuota x 2).
  for (int i = 0; i < 60; ++i) e.Add(1e-3, 1e-3, 3e-3, false, Quota(0.5, 1, 0, 0));
  EXPECT_NEAR(e.speed_factor(), 4.0, 1e-9);
  // Without a quota (any more): the run delay alone.
  for (int i = 0; i < 60; ++i) e.Add(1e-3, 1e-3, 1.5e-3, false);
  EXPECT_NEAR(e.speed_factor(), 2.5, 1e-9);
}

TEST(LoadEstimator, ANodeThatHardlyComputesHasWhatTheRestOfItsGroupLeaves) {
  // 10 us of computation per 4 ms iteration (no objects): too little to split the quota by.
  // Its DDS threads use 0.05 of a core over the loop: it can have 0.45 of the 0.5.
  LoadEstimator e;
  for (int i = 0; i < 40; ++i) e.Add(1e-5, 1e-5, 0, i == 0, Quota(0.5, 0.01, 0.05, 0.2));
  EXPECT_NEAR(e.speed_factor(), 1 / 0.45, 1e-9);
  // Its speed is the quota's, known without objects (sim_node publishes it).
  EXPECT_TRUE(e.speed_from_quota());
}

TEST(LoadEstimator, TheSpeedComesFromAQuotaOnlyOnceABlockOfItIsComplete) {
  LoadEstimator e;
  e.Add(1e-5, 1e-5, 0, true);
  EXPECT_FALSE(e.speed_from_quota());  // no quota: the run delay of a few us says nothing
  e.Add(1e-5, 1e-5, 0, false, Quota(0.5, 0.01, 0.05, 0.2));
  EXPECT_FALSE(e.speed_from_quota());  // 4 ms of loop time, not yet a block
  for (int i = 0; i < 10; ++i) e.Add(1e-5, 1e-5, 0, false, Quota(0.5, 0.01, 0.05, 0.2));
  EXPECT_TRUE(e.speed_from_quota());
  e.Add(1e-5, 1e-5, 0, false);  // the quota is gone
  EXPECT_FALSE(e.speed_from_quota());
}

TEST(LoadEstimator, SettlesOnFullWindowsOnceAndStaysSettledThroughRestarts) {
  // On a core: kWorkWindow iterations and kSpeedBlocks blocks of 50 ms of runnable time (10 ms
  // iterations at speed 2.5: 25 ms each, two to a block).
  LoadEstimator e;
  int settled_at = -1;
  for (int i = 0; i < 20 && settled_at < 0; ++i) {
    e.Add(0.010, 0.010, 0.015, i == 0);
    if (e.settled()) settled_at = i + 1;
  }
  EXPECT_EQ(settled_at, static_cast<int>(std::max<size_t>(LoadEstimator::kWorkWindow,
                                                          2 * LoadEstimator::kSpeedBlocks)));
  // A new owned set restarts the work's window, not the start-up: the balancer's cool-down
  // says when a node offers after a migration.
  e.Add(0.005, 0.005, 0.0075, true);
  EXPECT_TRUE(e.settled());
  // Under a quota: kQuotaBlocks blocks of 20 ms of loop time (4 ms an iteration: 5 to a
  // block), counted from the start; a co-tenant's new speed, which restarts the quota's
  // median, leaves it settled.
  LoadEstimator q;
  int quota_settled_at = -1;
  for (int i = 0; i < 60; ++i) {
    q.Add(1e-3, 1e-3, 0, i == 0, Quota(0.5, 1, 0, 0));
    if (quota_settled_at < 0 && q.settled()) quota_settled_at = i + 1;
  }
  // (A block's 20 ms may take a sixth iteration of 4 ms in floating point.)
  EXPECT_GE(quota_settled_at, static_cast<int>(5 * LoadEstimator::kQuotaBlocks));
  EXPECT_LE(quota_settled_at, static_cast<int>(6 * LoadEstimator::kQuotaBlocks));
  for (int i = 0; i < 20; ++i) {
    q.Add(1e-3, 1e-3, 1e-3, false, Quota(0.5, 1, 1, 3));
    EXPECT_TRUE(q.settled()) << i;
  }
  EXPECT_NEAR(q.speed_factor(), 4.0, 1e-9);
}

TEST(LoadEstimator, BadInputCountsAsZero) {
  LoadEstimator e;
  e.Add(-1, std::numeric_limits<double>::quiet_NaN(), -5, true);
  EXPECT_EQ(e.work_s(), 0.0);
  EXPECT_EQ(e.speed_factor(), 1.0);
  EXPECT_EQ(e.iteration_s(), 0.0);
}

}  // namespace
}  // namespace dsim::balancer
