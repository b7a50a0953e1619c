#pragma once
// The per-body cost of a step (World's Body::cost_s, the load balancer's cost model) as the
// CPU time of its computation, at the price of the wall clock.
//
// Each body's and pair's part is timed with the wall clock (steady_clock: tens of ns a
// reading). Wall time counts what the thread did not compute: a preemption, a CPU quota's
// throttle (several ms against a few tenths of a ms of a body), which lands in whichever body
// is computing, and where the step is phase-locked to the quota's period in the same bodies
// step after step (on a 0.6-core quota, 5 like bodies weighed as much as 8). The thread's CPU
// clock does not count it, but it is a system call (1.5 us a reading on a virtual machine,
// where the wall clock is 28 ns): read per pair it more than doubled bench_25's step.
//
// So the CPU clock is read once per group of items, a group closing once kGroupS of wall time
// has passed: at most one reading per kGroupS (0.5 % of the time at 1.5 us). A group whose
// wall time exceeds its CPU time by more than kMinOffCpuS was off the CPU for that long;
// the off-CPU time is taken from its largest items first (OffCpuFrom): a preemption or a
// throttle falls in one item and makes it the largest by far. A body that takes kGroupS or
// more is a group of its own, and its cost is then its CPU time exactly.
#include <chrono>
#include <cstddef>
#include <vector>

namespace dsim {

// Takes off_cpu_s from the largest of `dt` first (each down to 0 at most), in place.
void OffCpuFrom(std::vector<double>* dt, double off_cpu_s);

class CostTimer {
 public:
  static constexpr double kGroupS = 300e-6;
  static constexpr double kMinOffCpuS = 20e-6;

  // Zeroes the costs of `bodies` bodies (a step begins).
  void Reset(size_t bodies);
  // Starts a section (a loop of items, between which the thread neither waits nor blocks):
  // the clocks now.
  void Start();
  // The item that ended now: its time since the previous item (or Start) goes to body a with
  // weight share_a and to body b (-1: none) with share_b. Returns that time (s, wall clock).
  double Item(int a, double share_a, int b = -1, double share_b = 0);
  // Ends the section: the last group's costs.
  void Finish();
  // A body's cost since Reset (s); 0 for a body it never saw.
  double cost_s(int body) const {
    return body >= 0 && static_cast<size_t>(body) < costs_.size()
               ? costs_[static_cast<size_t>(body)]
               : 0.0;
  }

 private:
  using Clock = std::chrono::steady_clock;
  struct Entry {
    int a, b;
    double share_a, share_b;
  };
  void CloseGroup(Clock::time_point now);

  std::vector<double> costs_;
  std::vector<Entry> entries_;
  std::vector<double> dt_;
  Clock::time_point group_wall0_, last_;
  double group_cpu0_ = 0;
};

}  // namespace dsim
