#pragma once
// The bounded hand-off of messages from the DDS receive threads to the bridge's event loop.
//
// Receive threads Push what they took; the event loop Takes everything waiting in one go when
// it gets to it. Push tells its caller when to wake the loop: once per batch, when the queue
// was empty and no wake-up is outstanding, so a loop that is behind is woken once, not once
// per sample. The heap cost (bytes plus SendQueue's per-frame overhead) of its droppable
// messages stays under its limit: when the loop falls behind, the oldest of them are dropped
// (counted). Messages that are not droppable (an object's model, which arrives once per object)
// are always kept and do not count against the limit: at most one per object waits, as many
// as the hub caches anyway.
// Thread-safe.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "bridge/send_queue.h"

namespace dsim::bridge {

// One message for the hub, made on a DDS thread and handed to the event loop.
struct Outgoing {
  uint32_t channel = 0;
  uint64_t timestamp_ns = 0;
  std::string payload;
  std::string instance;        // non-empty: the instance's cached message
  bool remember_only = false;  // cache it, send it to nobody now
  bool droppable = true;       // may be dropped when the event loop falls behind
};

class HandoffQueue {
 public:
  // limit_bytes >= 1: the heap cost the queue may hold.
  explicit HandoffQueue(size_t limit_bytes, size_t frame_overhead_bytes = kFrameOverheadBytes);

  // Queues the messages (moved from); returns true when the caller must wake the loop (which
  // then calls Take).
  bool Push(std::vector<Outgoing>* messages);
  // Everything waiting, oldest first; the next Push wakes the loop again.
  std::vector<Outgoing> Take();

  size_t limit() const { return limit_; }
  size_t cost() const;  // of the droppable messages waiting
  size_t peak_cost() const;
  uint64_t dropped() const;

 private:
  size_t Cost(const Outgoing& m) const { return m.payload.size() + m.instance.size() + overhead_; }

  const size_t limit_;
  const size_t overhead_;
  mutable std::mutex mu_;
  std::deque<Outgoing> waiting_;
  size_t cost_ = 0;
  size_t peak_cost_ = 0;
  uint64_t dropped_ = 0;
  bool wake_pending_ = false;
};

}  // namespace dsim::bridge
