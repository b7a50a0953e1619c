#include "bridge/send_queue.h"

#include <algorithm>
#include <stdexcept>

namespace dsim::bridge {

SendQueue::SendQueue(size_t limit_bytes, size_t frame_overhead_bytes)
    : limit_(limit_bytes),
      handoff_(std::max<size_t>(1, limit_bytes / 4)),
      overhead_(frame_overhead_bytes) {
  if (limit_bytes < 1) throw std::invalid_argument("send buffer limit must be at least 1 byte");
}

bool SendQueue::Push(Frame frame, size_t socket_held) {
  const size_t cost = Cost(frame.bytes.size());
  auto total = [&] { return socket_held + waiting_cost() + cost; };
  // Drop the oldest waiting data frames until the new one fits.
  for (auto it = frames_.begin(); total() > limit_ && it != frames_.end();) {
    if (!it->droppable) {
      ++it;
      continue;
    }
    waiting_bytes_ -= it->bytes.size();
    dropped_bytes_ += it->bytes.size();
    ++dropped_frames_;
    it = frames_.erase(it);
  }
  if (total() > limit_) {
    if (frame.droppable) {
      dropped_bytes_ += frame.bytes.size();
      ++dropped_frames_;
      return true;
    }
    if (control_cost_ + cost > limit_) return false;
  }
  waiting_bytes_ += frame.bytes.size();
  if (!frame.droppable) control_cost_ += cost;
  frames_.push_back(std::move(frame));
  return true;
}

void SendQueue::Pump(const std::function<size_t()>& buffered,
                     const std::function<void(const Frame&)>& send) {
  while (!frames_.empty() && buffered() < handoff_) {
    Frame f = std::move(frames_.front());
    frames_.pop_front();
    waiting_bytes_ -= f.bytes.size();
    if (!f.droppable) control_cost_ -= Cost(f.bytes.size());
    send(f);
  }
}

}  // namespace dsim::bridge
