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
// Plain numbers in, no clock and no file: the caller measures (sim_node reads schedstat).
#include <cstddef>
#include <deque>

namespace dsim::balancer {

class LoadEstimator {
 public:
  static constexpr size_t kWorkWindow = 9;
  static constexpr double kSpeedBlockS = 0.05;
  static constexpr size_t kSpeedBlocks = 3;

  // One iteration. work_s: the CPU time of its computation. on_cpu_s, runnable_wait_s: the
  // stepping thread's time on a CPU and waiting runnable since the previous call (the whole
  // loop, waits included: they only add blocked time, which neither counts). restart: the
  // owned set changed (or this is the first iteration): the work times start over, the speed
  // blocks do not (the machine did not change). Negative or non-finite inputs count as 0.
  // Returns the new T.
  double Add(double work_s, double on_cpu_s, double runnable_wait_s, bool restart);

  // The median CPU time of the last iterations (0 before the first).
  double work_s() const { return work_s_; }
  // The median over the last blocks (>= 1); before the first block is complete, the ratio of
  // the part seen so far; 1 before any time on a CPU.
  double speed_factor() const { return speed_factor_; }
  // T = work_s x speed_factor.
  double iteration_s() const { return work_s_ * speed_factor_; }

 private:
  std::deque<double> recent_work_s_;
  std::deque<double> blocks_;  // speed factor per completed block
  double block_on_cpu_s_ = 0, block_wait_s_ = 0;
  double work_s_ = 0;
  double speed_factor_ = 1;
};

}  // namespace dsim::balancer
