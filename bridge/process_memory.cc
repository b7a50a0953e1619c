#include "bridge/process_memory.h"

#include <malloc.h>
#include <unistd.h>

#include <fstream>

namespace dsim::bridge {

ProcessMemory ReadProcessMemory() {
  ProcessMemory m;
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0, resident = 0;
  if (statm >> pages >> resident)
    m.rss_bytes = resident * static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const struct mallinfo2 mi = mallinfo2();
  m.heap_in_use_bytes = mi.uordblks + mi.hblkhd;
  m.heap_free_bytes = mi.fordblks;
  m.heap_system_bytes = mi.arena + mi.hblkhd;
  return m;
}

void TrimFreeHeap() { malloc_trim(0); }

}  // namespace dsim::bridge
