#pragma once
// CPU clocks in seconds: the time a thread or a process has spent on a CPU. Unlike the wall
// clock, it does not count the time the scheduler gives to other threads and processes.
#include <time.h>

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

}  // namespace dsim
