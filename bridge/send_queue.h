#pragma once
// The send-limit policy of one client connection: what a client has not yet read is bounded,
// so that a slow (or stalled) client cannot grow the bridge's memory.
//
// The budget is counted as heap cost: a frame's bytes plus a fixed overhead per frame for the
// allocations that hold it (kFrameOverheadBytes: the queue's slot and the string's heap block
// here; websocketpp's message object, its shared_ptr and its queue slot in the socket). The
// budget covers the frames waiting here and the frames the socket holds (websocketpp's queue
// and the write in flight: Transport::Held): together they stay under the limit; when a new
// frame would pass it, the oldest waiting data frames are dropped (counted). A control frame
// is queued even where the data frames dropped do not make room for it: the total passes the
// limit by the control frames waiting (the hub queues a drop warning only once the client has
// read since the last one).
//
// Frames wait here until the socket takes them. The socket is handed a frame only while its
// queue (websocketpp's get_buffered_amount, bytes not yet in a write) holds less than a
// quarter of the limit, so the socket holds at most two quarters and two frames: its queue and
// the one write in flight, which was its queue when it began. Control frames (serverInfo,
// advertise, status) are never dropped; a client whose control frames alone pass the limit (a
// flood of refused requests it never reads the answers to) is to be closed.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>

namespace dsim::bridge {

// Heap bytes a queued frame holds beyond its own bytes, an upper bound: measured in
// bridge/test/send_queue_test.cc (FrameOverheadBoundsTheAllocatorsView) for the frames here
// and docs/bridge_memory.md for websocketpp's.
inline constexpr size_t kFrameOverheadBytes = 256;

struct Frame {
  bool binary = false;     // MessageData (binary) or a JSON text message
  bool droppable = false;  // data: may be dropped for a slow client
  std::string bytes;
};

class SendQueue {
 public:
  // limit_bytes >= 1: the heap cost allowed for this connection; the socket is fed while its
  // queue holds < limit / 4 bytes. frame_overhead_bytes: the cost of a frame beyond its bytes.
  explicit SendQueue(size_t limit_bytes, size_t frame_overhead_bytes = kFrameOverheadBytes);

  // The cost a frame of n bytes is counted at.
  size_t Cost(size_t n) const { return n + overhead_; }

  // Queues a frame; socket_held is the cost of what the socket holds (Transport::Held). A data
  // frame that cannot fit even with every older data frame dropped is itself dropped.
  // Returns false when the control frames alone exceed the limit.
  bool Push(Frame frame, size_t socket_held);

  // Hands waiting frames to `send` while the socket's queue, as `buffered` reports it after
  // each send, stays under the hand-off bound.
  void Pump(const std::function<size_t()>& buffered, const std::function<void(const Frame&)>& send);

  size_t limit() const { return limit_; }
  size_t handoff() const { return handoff_; }
  size_t waiting_bytes() const { return waiting_bytes_; }
  size_t waiting_cost() const { return waiting_bytes_ + frames_.size() * overhead_; }
  size_t waiting_frames() const { return frames_.size(); }
  uint64_t dropped_frames() const { return dropped_frames_; }
  uint64_t dropped_bytes() const { return dropped_bytes_; }

 private:
  size_t limit_;
  size_t handoff_;
  size_t overhead_;
  std::deque<Frame> frames_;
  size_t waiting_bytes_ = 0;
  size_t control_cost_ = 0;  // of the waiting cost
  uint64_t dropped_frames_ = 0;
  uint64_t dropped_bytes_ = 0;
};

}  // namespace dsim::bridge
