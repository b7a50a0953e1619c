#pragma once
// An object's measured cost per step, as the offload rule weighs it: the median of its last
// kWindow samples (the stepping thread's CPU time of its part of the step's computation).
//
// The median, not a running mean: a single step's sample can be far off (a cache-cold step
// after the object arrived, a page fault). When the samples were wall times, a CPU quota's
// throttle landed in whichever object happened to be computing, and one such sample in an
// exponential mean with weight 0.2 made a like object look 1.5-4x as costly for ten steps, so
// that offers of the same count of like objects differed by 30 % in cost and a split meant to
// be 9 / 9 came out 8 / 10 (launch_scripts/balance_experiment.sh). The median of five drops up
// to two such steps in five and follows a real change of cost (a contact begins) within three
// steps. Where the step is phase-locked to the quota's period, though, the throttle lands in
// the same objects step after step, which no window drops (5 like objects weighed as much as
// 8): the samples are CPU time now (physics/world.h, Body::cost_s).
#include <array>
#include <cstddef>

namespace dsim::balancer {

class ObjectCostWindow {
 public:
  static constexpr size_t kWindow = 5;

  // A step's measured cost (s); negative or non-finite samples are ignored.
  void Add(double cost_s);
  // The median of the samples held (the mean of the middle two of an even count); 0 before
  // the first.
  double cost_s() const { return median_; }
  // Forgets every sample (the object changed hands: its cost on the old owner says nothing
  // certain about the new one).
  void Clear();

 private:
  std::array<double, kWindow> samples_{};
  size_t count_ = 0, next_ = 0;
  double median_ = 0;
};

}  // namespace dsim::balancer
