#pragma once
// CPU clocks in seconds: the time a thread or a process has spent on a CPU. Unlike the wall
// clock, it does not count the time the scheduler gives to other threads and processes.
#include <time.h>

#include <optional>

namespace dsim {

inline double CpuClockS(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The calling thread's CPU time (s).
inline double ThreadCpuS() { return CpuClockS(CLOCK_THREAD_CPUTIME_ID); }
// The whole process's CPU time (s), all its threads.
inline double ProcessCpuS() { return CpuClockS(CLOCK_PROCESS_CPUTIME_ID); }

// A thread's time on a CPU and waiting runnable (s) since it started.
struct Schedstat {
  double on_cpu_s = 0, runnable_wait_s = 0;
};

// The calling thread's Schedstat, from the scheduler's statistics (/proc/thread-self/schedstat:
// ns on a CPU, ns waiting runnable, timeslices); none where the kernel does not keep them.
// The file is opened once per thread and read again from its start each call (a read renews
// its contents): an open per step cost about 2 % of a node's step on bench_400.
std::optional<Schedstat> ThreadSchedstat();

}  // namespace dsim
