#include "common/cpu_clock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace dsim {

std::optional<Schedstat> ThreadSchedstat() {
  struct File {
    int fd = ::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
    ~File() {
      if (fd >= 0) ::close(fd);
    }
  };
  thread_local const File file;
  if (file.fd < 0) return std::nullopt;
  char buf[128];
  const ssize_t n = ::pread(file.fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return std::nullopt;
  buf[n] = '\0';
  unsigned long long on_ns = 0, wait_ns = 0;
  if (std::sscanf(buf, "%llu %llu", &on_ns, &wait_ns) != 2) return std::nullopt;
  Schedstat s;
  s.on_cpu_s = 1e-9 * static_cast<double>(on_ns);
  s.runnable_wait_s = 1e-9 * static_cast<double>(wait_ns);
  return s;
}

}  // namespace dsim
