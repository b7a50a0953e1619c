#include "balancer/object_cost.h"

#include <algorithm>
#include <cmath>

namespace dsim::balancer {

void ObjectCostWindow::Add(double cost_s) {
  if (!std::isfinite(cost_s) || cost_s < 0) return;
  samples_[next_] = cost_s;
  next_ = (next_ + 1) % kWindow;
  count_ = std::min(count_ + 1, kWindow);
  std::array<double, kWindow> sorted = samples_;
  std::sort(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(count_));
  median_ = count_ % 2 ? sorted[count_ / 2] : 0.5 * (sorted[count_ / 2 - 1] + sorted[count_ / 2]);
}

void ObjectCostWindow::Clear() { *this = ObjectCostWindow{}; }

}  // namespace dsim::balancer
