#pragma once
// The balancer's T for this node: the median CPU time of its last kTimingWindow iterations
// times the node's share of its core (wall time over CPU time of the last kShareWindow
// iterations' compute; 1 on a core of its own, 2 sharing it with one busy process).
//
// A process sharing a core is preempted now and then, in the middle of an iteration or not,
// so single wall times scatter (by tens of ms on 2 cores); the CPU time measures the work
// alone, and restarts when the owned set changed (the old samples no longer describe it);
// the share, averaged over more iterations, shows a slower machine or an outside load that
// lasts. Plain numbers in, no clock: the caller measures.
#include <cstddef>
#include <deque>
#include <utility>

namespace dsim::balancer {

class LoadEstimator {
 public:
  static constexpr size_t kTimingWindow = 9;
  static constexpr size_t kShareWindow = 16;

  // One iteration's compute: its wall time and the CPU time the process spent in it.
  // restart: the owned set changed (or this is the first iteration): the CPU times start over.
  // Returns the new estimate.
  double Add(double wall_s, double cpu_s, bool restart);

  // The current estimate (0 before the first iteration).
  double iteration_s() const { return estimate_s_; }
  // wall / CPU time over the share window (>= 1; 1 before any CPU time was measured).
  double share() const { return share_; }

 private:
  std::deque<double> recent_cpu_s_;
  std::deque<std::pair<double, double>> recent_share_;  // (wall, cpu) per iteration
  double estimate_s_ = 0;
  double share_ = 1;
};

}  // namespace dsim::balancer
