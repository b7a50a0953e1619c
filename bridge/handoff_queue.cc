#include "bridge/handoff_queue.h"

#include <algorithm>
#include <stdexcept>

namespace dsim::bridge {

HandoffQueue::HandoffQueue(size_t limit_bytes, size_t frame_overhead_bytes)
    : limit_(limit_bytes), overhead_(frame_overhead_bytes) {
  if (limit_bytes < 1) throw std::invalid_argument("hand-off limit must be at least 1 byte");
}

bool HandoffQueue::Push(std::vector<Outgoing>* messages) {
  std::lock_guard<std::mutex> lock(mu_);
  for (Outgoing& m : *messages) {
    if (!m.droppable) {
      waiting_.push_back(std::move(m));
      continue;
    }
    const size_t c = Cost(m);
    for (auto it = waiting_.begin(); cost_ + c > limit_ && it != waiting_.end();) {
      if (!it->droppable) {
        ++it;
        continue;
      }
      cost_ -= Cost(*it);
      ++dropped_;
      it = waiting_.erase(it);
    }
    if (cost_ + c > limit_) {
      ++dropped_;
      continue;
    }
    cost_ += c;
    waiting_.push_back(std::move(m));
  }
  messages->clear();
  peak_cost_ = std::max(peak_cost_, cost_);
  if (wake_pending_ || waiting_.empty()) return false;
  wake_pending_ = true;
  return true;
}

std::vector<Outgoing> HandoffQueue::Take() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<Outgoing> out(std::make_move_iterator(waiting_.begin()),
                            std::make_move_iterator(waiting_.end()));
  waiting_.clear();
  cost_ = 0;
  wake_pending_ = false;
  return out;
}

size_t HandoffQueue::cost() const {
  std::lock_guard<std::mutex> lock(mu_);
  return cost_;
}

size_t HandoffQueue::peak_cost() const {
  std::lock_guard<std::mutex> lock(mu_);
  return peak_cost_;
}

uint64_t HandoffQueue::dropped() const {
  std::lock_guard<std::mutex> lock(mu_);
  return dropped_;
}

}  // namespace dsim::bridge
