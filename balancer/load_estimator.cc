#include "balancer/load_estimator.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dsim::balancer {
namespace {

double NonNegative(double x) { return std::isfinite(x) && x > 0 ? x : 0.0; }

double Median(const std::deque<double>& d) {
  std::vector<double> v(d.begin(), d.end());
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2) return *mid;
  // Even count: the mean of the two middle values.
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

}  // namespace

double LoadEstimator::Add(double work_s, double on_cpu_s, double runnable_wait_s, bool restart) {
  if (restart) recent_work_s_.clear();
  recent_work_s_.push_back(NonNegative(work_s));
  if (recent_work_s_.size() > kWorkWindow) recent_work_s_.pop_front();
  work_s_ = Median(recent_work_s_);

  block_on_cpu_s_ += NonNegative(on_cpu_s);
  block_wait_s_ += NonNegative(runnable_wait_s);
  if (block_on_cpu_s_ > 0 && block_on_cpu_s_ + block_wait_s_ >= kSpeedBlockS) {
    blocks_.push_back((block_on_cpu_s_ + block_wait_s_) / block_on_cpu_s_);
    if (blocks_.size() > kSpeedBlocks) blocks_.pop_front();
    block_on_cpu_s_ = block_wait_s_ = 0;
  }
  if (!blocks_.empty())
    speed_factor_ = Median(blocks_);
  else if (block_on_cpu_s_ > 0)
    speed_factor_ = (block_on_cpu_s_ + block_wait_s_) / block_on_cpu_s_;
  return iteration_s();
}

}  // namespace dsim::balancer
