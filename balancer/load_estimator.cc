#include "balancer/load_estimator.h"

#include <algorithm>
#include <vector>

namespace dsim::balancer {

double LoadEstimator::Add(double wall_s, double cpu_s, bool restart) {
  if (restart) recent_cpu_s_.clear();
  recent_cpu_s_.push_back(cpu_s);
  if (recent_cpu_s_.size() > kTimingWindow) recent_cpu_s_.pop_front();
  recent_share_.emplace_back(wall_s, cpu_s);
  if (recent_share_.size() > kShareWindow) recent_share_.pop_front();
  double wall_sum = 0, cpu_sum = 0;
  for (const auto& [w, c] : recent_share_) {
    wall_sum += w;
    cpu_sum += c;
  }
  share_ = cpu_sum > 1e-6 ? std::max(1.0, wall_sum / cpu_sum) : 1.0;
  std::vector<double> sorted(recent_cpu_s_.begin(), recent_cpu_s_.end());
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  estimate_s_ = sorted[sorted.size() / 2] * share_;
  return estimate_s_;
}

}  // namespace dsim::balancer
