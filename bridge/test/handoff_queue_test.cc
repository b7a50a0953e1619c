#include "bridge/handoff_queue.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace dsim::bridge {
namespace {

Outgoing Message(uint64_t t, size_t n, bool droppable = true) {
  Outgoing m;
  m.channel = 1;
  m.timestamp_ns = t;
  m.payload.assign(n, 'p');
  m.droppable = droppable;
  return m;
}

TEST(HandoffQueue, WakesTheLoopOncePerBatchThatWaits) {
  HandoffQueue q(1 << 20, 0);
  std::vector<Outgoing> b{Message(1, 10)};
  EXPECT_TRUE(q.Push(&b));  // the first message: wake the loop
  EXPECT_TRUE(b.empty());
  b = {Message(2, 10)};
  EXPECT_FALSE(q.Push(&b));  // a wake-up is outstanding
  const std::vector<Outgoing> got = q.Take();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].timestamp_ns, 1u);
  EXPECT_EQ(got[1].timestamp_ns, 2u);
  b = {Message(3, 10)};
  EXPECT_TRUE(q.Push(&b));  // taken: the next message wakes it again
  std::vector<Outgoing> none;
  q.Take();
  EXPECT_FALSE(q.Push(&none));  // nothing to hand over: no wake-up
}

TEST(HandoffQueue, ALoopThatIsBehindLosesTheOldestDataNotItsBound) {
  // 10 messages of 100 bytes at 100 bytes of overhead fit in 2000; 1000 arrive.
  HandoffQueue q(2000, 100);
  for (uint64_t t = 0; t < 1000; ++t) {
    std::vector<Outgoing> b{Message(t, 100)};
    q.Push(&b);
    EXPECT_LE(q.cost(), q.limit());
  }
  EXPECT_EQ(q.dropped(), 990u);
  EXPECT_EQ(q.peak_cost(), 2000u);
  const std::vector<Outgoing> got = q.Take();
  ASSERT_EQ(got.size(), 10u);
  EXPECT_EQ(got.front().timestamp_ns, 990u);  // the newest ten
}

TEST(HandoffQueue, KeepsWhatMayNotBeDropped) {
  HandoffQueue q(1000, 0);
  std::vector<Outgoing> b{Message(0, 600, false)};
  q.Push(&b);
  for (uint64_t t = 1; t <= 10; ++t) {
    b = {Message(t, 300)};
    q.Push(&b);
  }
  // The model is kept and counts against nothing: the newest three states fit the limit.
  EXPECT_EQ(q.cost(), 900u);
  const std::vector<Outgoing> got = q.Take();
  ASSERT_EQ(got.size(), 4u);
  EXPECT_FALSE(got[0].droppable);
  EXPECT_EQ(got[1].timestamp_ns, 8u);
  EXPECT_EQ(got[3].timestamp_ns, 10u);
}

TEST(HandoffQueue, ManyWritersOneReaderLoseNothingWithinTheBound) {
  HandoffQueue q(size_t{1} << 30, 0);
  std::vector<std::thread> writers;
  for (int w = 0; w < 4; ++w) {
    writers.emplace_back([&q, w] {
      for (uint64_t i = 0; i < 10000; ++i) {
        std::vector<Outgoing> b{Message(static_cast<uint64_t>(w) * 100000 + i, 8)};
        q.Push(&b);
      }
    });
  }
  size_t taken = 0;
  while (taken < 40000) taken += q.Take().size();
  for (auto& t : writers) t.join();
  EXPECT_EQ(taken + q.Take().size(), 40000u);
  EXPECT_EQ(q.dropped(), 0u);
}

TEST(HandoffQueue, RefusesAZeroLimit) { EXPECT_THROW(HandoffQueue(0), std::invalid_argument); }

}  // namespace
}  // namespace dsim::bridge
