#pragma once
// The send-limit policy of one client connection: what a client has not yet read is bounded,
// so that a slow (or stalled) client cannot grow the bridge's memory.
//
// Frames wait here until the socket takes them. The socket is handed a frame only while its
// own buffer (websocketpp's get_buffered_amount) holds less than a quarter of the limit; the
// frames still waiting here and the socket's buffer together stay under the limit: when a new
// frame would pass it, the oldest waiting data frames are dropped (counted). Control frames
// (serverInfo, advertise, status) are never dropped; a client whose control frames alone pass
// the limit (a flood of refused requests it never reads the answers to) is to be closed.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>

namespace dsim::bridge {

struct Frame {
  bool binary = false;     // MessageData (binary) or a JSON text message
  bool droppable = false;  // data: may be dropped for a slow client
  std::string bytes;
};

class SendQueue {
 public:
  // limit_bytes >= 1; the socket is fed while its buffer holds < limit / 4.
  explicit SendQueue(size_t limit_bytes);

  // Queues a frame. A data frame that cannot fit even with every older data frame dropped
  // is itself dropped. Returns false when the control frames alone exceed the limit.
  bool Push(Frame frame, size_t socket_buffered);

  // Hands waiting frames to `send` while the socket's buffer, as `buffered` reports it after
  // each send, stays under the hand-off bound.
  void Pump(const std::function<size_t()>& buffered, const std::function<void(const Frame&)>& send);

  size_t limit() const { return limit_; }
  size_t waiting_bytes() const { return waiting_bytes_; }
  size_t waiting_frames() const { return frames_.size(); }
  uint64_t dropped_frames() const { return dropped_frames_; }
  uint64_t dropped_bytes() const { return dropped_bytes_; }

 private:
  size_t limit_;
  size_t handoff_;
  std::deque<Frame> frames_;
  size_t waiting_bytes_ = 0;
  size_t control_bytes_ = 0;  // of waiting_bytes_
  uint64_t dropped_frames_ = 0;
  uint64_t dropped_bytes_ = 0;
};

}  // namespace dsim::bridge
