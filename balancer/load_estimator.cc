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

// Where each of the newest kQuotaChangeBlocks factors is off the median m of the ones before
// them by a factor of tau or more, the same way, the ones before them go: a new speed. tau
// scales with how much those blocks themselves scatter (their median absolute deviation):
// kQuotaChangeMads of it, at least kQuotaChangeMin.
void RestartOnChange(std::deque<double>* blocks) {
  const auto n = static_cast<std::ptrdiff_t>(LoadEstimator::kQuotaChangeBlocks);
  if (blocks->size() <= LoadEstimator::kQuotaChangeBlocks) return;
  const std::deque<double> before(blocks->begin(), blocks->end() - n);
  const double m = Median(before);
  std::deque<double> deviation;
  for (double x : before) deviation.push_back(std::abs(x - m));
  const double tau = std::max(LoadEstimator::kQuotaChangeMin,
                              1 + LoadEstimator::kQuotaChangeMads * Median(deviation) / m);
  bool up = true, down = true;
  for (auto it = blocks->end() - n; it != blocks->end(); ++it) {
    up = up && *it >= tau * m;
    down = down && *it * tau <= m;
  }
  if (up || down) blocks->erase(blocks->begin(), blocks->end() - n);
}

}  // namespace

double LoadEstimator::Add(double work_s, double on_cpu_s, double runnable_wait_s, bool restart,
                          const QuotaSample& quota) {
  if (restart) recent_work_s_.clear();
  ++iterations_seen_;
  recent_work_s_.push_back(NonNegative(work_s));
  if (recent_work_s_.size() > kWorkWindow) recent_work_s_.pop_front();
  work_s_ = Median(recent_work_s_);

  block_on_cpu_s_ += NonNegative(on_cpu_s);
  block_wait_s_ += NonNegative(runnable_wait_s);
  if (block_on_cpu_s_ > 0 && block_on_cpu_s_ + block_wait_s_ >= kSpeedBlockS) {
    blocks_.push_back((block_on_cpu_s_ + block_wait_s_) / block_on_cpu_s_);
    ++speed_blocks_seen_;
    if (blocks_.size() > kSpeedBlocks) blocks_.pop_front();
    block_on_cpu_s_ = block_wait_s_ = 0;
  }
  if (!blocks_.empty())
    run_delay_factor_ = Median(blocks_);
  else if (block_on_cpu_s_ > 0)
    run_delay_factor_ = (block_on_cpu_s_ + block_wait_s_) / block_on_cpu_s_;

  // The quota counts only while known over the whole block (the last share seen is the one).
  if (quota.share > 0 && std::isfinite(quota.share)) {
    QuotaSample& b = quota_block_;
    b.share = quota.share;
    b.others_compute_s += NonNegative(quota.others_compute_s);
    b.thread_compute_s += NonNegative(quota.thread_compute_s);
    b.others_loop_s += NonNegative(quota.others_loop_s);
    b.loop_s += NonNegative(quota.loop_s);
    if (b.loop_s >= kQuotaBlockS) {
      // The stepping thread runs on one core at most. While it computes, it gets the part of
      // the quota that it, not the rest of the group, uses; a node that hardly computes gets
      // what the rest leaves. A floor of a twentieth of the quota keeps a group that others
      // fill from dividing by 0.
      const double share = std::min(1.0, b.share);
      const double mine =
          b.thread_compute_s >= kQuotaComputeS
              ? share * b.thread_compute_s / (b.thread_compute_s + b.others_compute_s)
              : share - b.others_loop_s / b.loop_s;
      quota_blocks_.push_back(1 / std::max(0.05 * share, mine));
      ++quota_blocks_seen_;
      if (quota_blocks_.size() > kQuotaBlocks) quota_blocks_.pop_front();
      RestartOnChange(&quota_blocks_);
      b = {};
    }
  } else {
    quota_blocks_.clear();  // no quota (any more): the run delay alone
    quota_block_ = {};
  }
  speed_factor_ = run_delay_factor_;
  if (!quota_blocks_.empty()) {
    const double q = Median(quota_blocks_);
    speed_factor_ = run_delay_factor_ > kRunDelayOverQuota * q ? run_delay_factor_ : q;
  }
  return iteration_s();
}

}  // namespace dsim::balancer
