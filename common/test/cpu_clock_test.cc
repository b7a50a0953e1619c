#include "common/cpu_clock.h"

#include <gtest/gtest.h>

#include <optional>
#include <thread>

namespace dsim {
namespace {

// Spins until the calling thread has spent `seconds` more on a CPU.
void Burn(double seconds) {
  const double until = ThreadCpuS() + seconds;
  volatile double x = 0;
  while (ThreadCpuS() < until) x = x + 1;
}

TEST(CpuClock, ThreadSchedstatCountsThisThreadsTimeOnACpu) {
  const std::optional<Schedstat> before = ThreadSchedstat();
  if (!before) GTEST_SKIP() << "no /proc/thread-self/schedstat";
  const double cpu0 = ThreadCpuS();
  Burn(0.02);
  const double burned = ThreadCpuS() - cpu0;
  const std::optional<Schedstat> after = ThreadSchedstat();
  ASSERT_TRUE(after);
  // Both count the thread's runtime: the file's lags the clock by at most the current slice.
  EXPECT_GE(after->on_cpu_s - before->on_cpu_s, 0.5 * burned);
  EXPECT_LE(after->on_cpu_s, ThreadCpuS() + 1e-3);
  EXPECT_GE(after->runnable_wait_s, before->runnable_wait_s);
}

TEST(CpuClock, ThreadSchedstatIsTheCallingThreads) {
  if (!ThreadSchedstat()) GTEST_SKIP() << "no /proc/thread-self/schedstat";
  Burn(0.03);
  const double mine = ThreadSchedstat()->on_cpu_s;
  // A new thread reads its own file: it has hardly run yet.
  std::optional<Schedstat> other;
  std::thread([&] { other = ThreadSchedstat(); }).join();
  ASSERT_TRUE(other);
  EXPECT_LT(other->on_cpu_s, mine);
  // And this thread's file is still its own.
  EXPECT_GE(ThreadSchedstat()->on_cpu_s, mine);
}

}  // namespace
}  // namespace dsim
