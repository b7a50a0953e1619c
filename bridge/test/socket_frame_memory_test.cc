// What websocketpp holds per frame, as the allocator counts it: the server's send path makes
// a message of the payload, prepares an outgoing message of header and payload from it (the
// first is freed then) and keeps the outgoing one in the connection's queue until it is
// written. The cost SendQueue and the server count for a held frame (bytes +
// kFrameOverheadBytes) must cover that.
#include <gtest/gtest.h>
#include <malloc.h>

#include <iostream>
#include <queue>
#include <string>
#include <websocketpp/common/memory.hpp>
#include <websocketpp/frame.hpp>
#include <websocketpp/message_buffer/alloc.hpp>
#include <websocketpp/message_buffer/message.hpp>

#include "bridge/send_queue.h"

namespace dsim::bridge {
namespace {

using Message =
    websocketpp::message_buffer::message<websocketpp::message_buffer::alloc::con_msg_manager>;
using Manager = websocketpp::message_buffer::alloc::con_msg_manager<Message>;

size_t HeapInUse() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

TEST(SocketFrameMemory, AHeldFrameCostsAtMostItsBytesAndTheOverhead) {
  if (mallinfo2().uordblks == 0) GTEST_SKIP() << "the allocator is not glibc's (a sanitizer's?)";
  auto manager = websocketpp::lib::make_shared<Manager>();
  for (size_t n : {size_t{13}, size_t{137}, size_t{200}, size_t{1000}, size_t{40000}}) {
    const std::string payload(n, 'p');
    const size_t frames = 2000;
    malloc_trim(0);
    const size_t before = HeapInUse();
    {
      std::queue<Message::ptr> held;  // the connection's send queue
      for (size_t i = 0; i < frames; ++i) {
        Message::ptr msg = manager->get_message(websocketpp::frame::opcode::binary, n);
        msg->append_payload(payload);
        Message::ptr out = manager->get_message();
        out->set_header(std::string(n < 126 ? 2 : n < 65536 ? 4 : 10, 'h'));
        out->set_payload(msg->get_payload());
        held.push(out);
      }
      const double per_frame = (static_cast<double>(HeapInUse()) - before) / frames;
      EXPECT_LE(per_frame, static_cast<double>(n + kFrameOverheadBytes)) << n << " bytes";
      EXPECT_GE(per_frame, static_cast<double>(n)) << n << " bytes";
      std::cout << "websocketpp frame of " << n << " bytes: " << per_frame - n
                << " bytes of overhead\n";
    }
  }
}

}  // namespace
}  // namespace dsim::bridge
