#include "bridge/send_queue.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <deque>
#include <iostream>
#include <memory>
#include <vector>

namespace dsim::bridge {
namespace {

Frame Data(char c, size_t n) { return Frame{true, true, std::string(n, c)}; }
Frame Control(char c, size_t n) { return Frame{false, false, std::string(n, c)}; }

TEST(SendQueue, FeedsTheSocketWhileItsBufferIsUnderAQuarterOfTheLimit) {
  SendQueue q(400, 0);
  size_t socket = 0;
  std::string sent;
  for (char c : {'a', 'b', 'c'}) ASSERT_TRUE(q.Push(Data(c, 60), socket));
  q.Pump([&] { return socket; },
         [&](const Frame& f) {
           socket += f.bytes.size();
           sent += f.bytes[0];
         });
  // 0 < 100, 60 < 100: two frames handed over; at 120 the socket is full enough.
  EXPECT_EQ(sent, "ab");
  EXPECT_EQ(q.waiting_frames(), 1u);
  socket = 0;  // the socket wrote its buffer
  q.Pump([&] { return socket; },
         [&](const Frame& f) {
           socket += f.bytes.size();
           sent += f.bytes[0];
         });
  EXPECT_EQ(sent, "abc");
  EXPECT_EQ(q.dropped_frames(), 0u);
}

TEST(SendQueue, PastTheLimitDropsTheOldestDataAndCountsIt) {
  SendQueue q(300, 0);
  const size_t socket = 100;  // a stalled client: the socket keeps 100 bytes
  ASSERT_TRUE(q.Push(Control('s', 10), socket));
  for (char c : {'a', 'b', 'c', 'd'}) ASSERT_TRUE(q.Push(Data(c, 60), socket));
  // 100 + 10 + 4 * 60 = 350 > 300: 'a' went, the control frame stays.
  EXPECT_EQ(q.dropped_frames(), 1u);
  EXPECT_EQ(q.dropped_bytes(), 60u);
  EXPECT_LE(socket + q.waiting_bytes(), q.limit());
  std::string order;
  q.Pump([] { return size_t{0}; }, [&](const Frame& f) { order += f.bytes[0]; });
  EXPECT_EQ(order, "sbcd");
}

TEST(SendQueue, MemoryStaysBoundedForAClientThatNeverReads) {
  SendQueue q(10000, 0);
  const size_t socket = 2500;  // what the socket took before it stalled (limit / 4)
  for (int i = 0; i < 100000; ++i) ASSERT_TRUE(q.Push(Data('x', 137), socket));
  EXPECT_LE(socket + q.waiting_bytes(), q.limit());
  EXPECT_EQ(q.dropped_frames() + q.waiting_frames(), 100000u);
  EXPECT_GT(q.dropped_frames(), 99000u);
}

TEST(SendQueue, AFrameLargerThanTheLimitIsDroppedWhole) {
  SendQueue q(100, 0);
  ASSERT_TRUE(q.Push(Data('a', 40), 0));
  ASSERT_TRUE(q.Push(Data('b', 500), 0));
  EXPECT_EQ(q.dropped_frames(), 2u);  // 'a' to make room, then 'b' itself
  EXPECT_EQ(q.waiting_frames(), 0u);
}

TEST(SendQueue, ControlFramesPastTheLimitAskForAClose) {
  SendQueue q(100, 0);
  ASSERT_TRUE(q.Push(Control('s', 60), 0));
  EXPECT_FALSE(q.Push(Control('t', 60), 0));
}

TEST(SendQueue, CountsEachFrameWithItsOverhead) {
  // 1000 bytes of budget at 100 bytes of overhead a frame: 5 frames of 100 bytes (200 each),
  // not the 10 their bytes alone would allow.
  SendQueue q(1000, 100);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(q.Push(Data('x', 100), 0));
  EXPECT_EQ(q.waiting_frames(), 5u);
  EXPECT_EQ(q.waiting_cost(), 1000u);
  EXPECT_EQ(q.dropped_frames(), 15u);
  // What the socket holds counts against the same budget.
  ASSERT_TRUE(q.Push(Data('y', 100), 400));
  EXPECT_LE(q.waiting_cost() + 400, q.limit());
}

// The overhead bound holds for the queue's own frames: the allocator's view of the heap
// (mallinfo2, every arena) grows by at most bytes + kFrameOverheadBytes per waiting frame,
// for the sizes the bridge sends (a small MessageData of a state up to a model's JSON).
TEST(SendQueue, FrameOverheadBoundsTheAllocatorsView) {
  if (mallinfo2().uordblks == 0) GTEST_SKIP() << "the allocator is not glibc's (a sanitizer's?)";
  for (size_t n : {size_t{13}, size_t{137}, size_t{200}, size_t{1000}, size_t{40000}}) {
    const size_t frames = 2000;
    malloc_trim(0);
    const struct mallinfo2 before = mallinfo2();
    auto q = std::make_unique<SendQueue>(size_t{1} << 30);
    for (size_t i = 0; i < frames; ++i) ASSERT_TRUE(q->Push(Data('z', n), 0));
    const struct mallinfo2 after = mallinfo2();
    const double per_frame = (static_cast<double>(after.uordblks + after.hblkhd) -
                              static_cast<double>(before.uordblks + before.hblkhd)) /
                             frames;
    EXPECT_LE(per_frame, static_cast<double>(n + kFrameOverheadBytes)) << n << " bytes";
    EXPECT_GE(per_frame, static_cast<double>(n)) << n << " bytes";
    std::cout << "queued frame of " << n << " bytes: " << per_frame - n << " bytes of overhead\n";
  }
}

TEST(SendQueue, RefusesAZeroLimit) { EXPECT_THROW(SendQueue(0, 0), std::invalid_argument); }

}  // namespace
}  // namespace dsim::bridge
