#pragma once
// An object's measured cost per step, as the offload rule weighs it: the median of its last
// kWindow samples (wall time of its part of the step's computation).
//
// The median, not a running mean: on a machine with a CPU quota the node is throttled for the
// rest of a period once the quota is spent (several ms against a few tenths of a ms of an
// object's step), and the throttle lands in whichever object happens to be computing. One such
// sample in an exponential mean with weight 0.2 made a like object look 1.5-4x as costly for
// ten steps, so that offers of the same count of like objects differed by 30 % in cost and a
// split meant to be 9 / 9 came out 8 / 10 (launch_scripts/balance_experiment.sh). The median
// of five drops up to two throttled steps in five and follows a real change of cost (a contact
// begins) within three steps.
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
