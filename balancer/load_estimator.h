#pragma once
// The balancer's T for this node, in two parts measured apart:
//
//   T = work_s x speed_factor
//
// work_s: the work of one iteration, the CPU time of the step's computation, as the median of
// the last kWorkWindow iterations (restarted when the owned set changed: the old samples no
// longer describe it). CPU time counts only what the stepping thread computed; a preemption
// in the middle of an iteration does not enter it, and the median drops the rare iteration
// that a cache-cold start or a page fault makes slow.
//
// speed_factor: how much of a CPU the stepping thread gets while it is runnable, as
// (time on a CPU + time waiting runnable) / time on a CPU, the two from the kernel's
// scheduler statistics of the thread (/proc/thread-self/schedstat; time a CPU quota throttles
// the thread counts as waiting runnable). 1 on a core of its own, 1 / q under a CPU quota of
// q of a core, 2 sharing a core with one busy process. Time the thread is blocked (waiting
// at the step gate, in a DDS call, sleeping to --rate) is in neither, so it does not count as
// slowness: the old share, wall time / CPU time of the compute, counted it and made T 4x the
// CPU time on an idle machine.
//
// The speed factor is a ratio over blocks of at least kSpeedBlockS of runnable time, not per
// iteration: a CPU quota lets the thread run for its quota and then throttles it for the rest
// of each period (cpu.cfs_period_us, 100 ms by default, 5-10 ms in the balance experiment), so
// single iterations see 1 or period / quota and nothing between. A block that spans P periods
// is off by at most one period's worth, 1 / P. Then the median of the last kSpeedBlocks
// blocks, not one ratio of sums over them, so that a single block inflated by a one-off
// preemption (tens of ms on a loaded machine) does not move it: it moves when two of the three
// blocks see a new speed, 2 x kSpeedBlockS of runnable time after an outside load starts.
//
// Where the node's CPU cgroup has a quota, its capacity is known without waiting for the
// thread to be busy: the quota's share of a core times the part of the group's CPU time that
// the stepping thread used while it computed (the rest: its own DDS threads, an outside load
// in the same group, which take their part while the node competes with them). The run delay
// sees the quota only while the thread wants the CPU all the time: a node that waits at the
// step gate for a slower peer runs its compute on quota left over within a period and looks
// up to 2x faster than it is (10 objects each on three equal 0.5-core quotas: speed factors
// 1.66-2.33 for a capacity of 2.1, T's 14-16 % apart with nothing moving). The factor
// is the quota's, and the run delay's only where it is well above it (kRunDelayOverQuota): a
// CPU the group does not get, load outside the group.
//
// Plain numbers in, no clock and no file: the caller measures (sim_node reads schedstat and
// the cgroup's files).
#include <cstddef>
#include <deque>

namespace dsim::balancer {

// What a CPU cgroup quota allows over one iteration (QuotaSample{} : no quota known).
struct QuotaSample {
  double share = 0;  // cores the group's quota gives it (quota / period); 0: no quota
  // CPU time the rest of the group (the node's other threads, other processes in the group)
  // and the stepping thread used while the thread computed: the quota splits between them in
  // that ratio while the node competes for it.
  double others_compute_s = 0, thread_compute_s = 0;
  // What the rest of the group used over the whole iteration, waits included, and its wall
  // time: for a node that computes too little to tell (no objects), which can have what its
  // DDS threads and the rest of the group leave.
  double others_loop_s = 0, loop_s = 0;
};

class LoadEstimator {
 public:
  static constexpr size_t kWorkWindow = 9;
  static constexpr double kSpeedBlockS = 0.05;
  static constexpr size_t kSpeedBlocks = 3;
  // The quota's blocks are of wall time: its factor is known whether or not the thread runs,
  // and a co-tenant in the group shows in its usage at once. A block whose computation took
  // under kQuotaComputeS takes the whole loop's ratio.
  //
  // The factor is the median of the last kQuotaBlocks blocks of 20 ms, restarted from the
  // newest kQuotaChangeBlocks where each of them is off the median before them, the same way,
  // by a factor of kQuotaChangeMin or kQuotaChangeMads median absolute deviations of those
  // blocks, whichever is more: a new speed, an outside load that starts or stops, shows 40 ms
  // after it, about 8 iterations of the experiment. Shared with a busy process, the thread's
  // part of the quota swings from block to block (CFS favours the thread that wakes from a
  // wait): node 1's factor read 2.6 to 4.3 in turn under the load, for 4-6 steps each, with a
  // median of three blocks, which took its T in and out of 25 % of the others with nothing
  // moving; the median of nine spans 180 ms of them. The threshold follows the scatter: a
  // swing of +-30 % (deviations of 12 %) does not restart the window, and from a steady
  // factor (deviations of 2 %) a load's first blocks do even when they swing low (2.3 from
  // 1.8: a fixed 1.4x once waited 20 steps for two blocks past it).
  static constexpr double kQuotaBlockS = 0.02;
  static constexpr size_t kQuotaBlocks = 9;
  static constexpr size_t kQuotaChangeBlocks = 2;
  static constexpr double kQuotaChangeMin = 1.15;
  static constexpr double kQuotaChangeMads = 3;
  static constexpr double kQuotaComputeS = 0.002;
  // Where there is a quota, the run delay's factor counts only above this many times the
  // quota's: it swings by +-20 % from block to block with the quota's periods against the
  // thread's own waits and jumps for a block after a migration (3.9 for a capacity of 2.6),
  // which made T's on equal machines 15 % apart; well above the quota's it shows a CPU the
  // group does not get at all (the machine's cores busy beyond the quotas).
  static constexpr double kRunDelayOverQuota = 1.5;

  // One iteration. work_s: the CPU time of its computation. on_cpu_s, runnable_wait_s: the
  // stepping thread's time on a CPU and waiting runnable since the previous call (the whole
  // loop, waits included: they only add blocked time, which neither counts). restart: the
  // owned set changed (or this is the first iteration): the work times start over, the speed
  // blocks do not (the machine did not change). Negative or non-finite inputs count as 0.
  // quota: the cgroup's quota over the same interval, where there is one. Returns the new T.
  double Add(double work_s, double on_cpu_s, double runnable_wait_s, bool restart,
             const QuotaSample& quota = {});

  // The median CPU time of the last iterations (0 before the first).
  double work_s() const { return work_s_; }
  // The median over the last blocks (>= 1); before the first block is complete, the ratio of
  // the part seen so far; 1 before any time on a CPU.
  double speed_factor() const { return speed_factor_; }
  // T = work_s x speed_factor.
  double iteration_s() const { return work_s_ * speed_factor_; }
  // Whether the speed factor comes from a CPU quota: known then whether or not the node
  // computes anything (a node without objects), where the run delay of a few us of work per
  // step says nothing.
  bool speed_from_quota() const { return !quota_blocks_.empty(); }
  // Whether T has left its start-up: since the start, kWorkWindow iterations and as many speed
  // blocks as a full median takes (kQuotaBlocks of the quota's where there is one, else
  // kSpeedBlocks of the run delay's). Restarts (a new owned set, a new speed) do not count
  // against it: after a migration the balancer's cool-down decides when a node offers again.
  // Before, T is a start-up figure: a node's first iterations are slow (cold caches, the first
  // deliveries) and its first part-block speed factor read 7 under a quota of 0.25 core; a
  // balancer that acted on it shed 29 of 100 objects at step 5.
  bool settled() const {
    return iterations_seen_ >= kWorkWindow &&
           (speed_from_quota() ? quota_blocks_seen_ >= kQuotaBlocks
                               : speed_blocks_seen_ >= kSpeedBlocks);
  }

 private:
  std::deque<double> recent_work_s_;
  std::deque<double> blocks_;  // speed factor per completed block
  double block_on_cpu_s_ = 0, block_wait_s_ = 0;
  std::deque<double> quota_blocks_;  // the quota's factor per completed block
  size_t iterations_seen_ = 0, quota_blocks_seen_ = 0, speed_blocks_seen_ = 0;  // since the start
  QuotaSample quota_block_;      // the quota block so far: its samples summed
  double run_delay_factor_ = 1;  // the median of blocks_
  double work_s_ = 0;
  double speed_factor_ = 1;
};

}  // namespace dsim::balancer
