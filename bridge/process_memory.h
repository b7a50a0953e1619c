#pragma once
// This process's memory as the kernel and the allocator (glibc malloc) see it, for the
// bridge's memory lines (docs/bridge_memory.md).
#include <cstddef>

namespace dsim::bridge {

struct ProcessMemory {
  size_t rss_bytes = 0;          // resident set (/proc/self/statm)
  size_t heap_in_use_bytes = 0;  // allocated and not freed, every arena and mmapped block
  size_t heap_free_bytes = 0;    // freed but kept by the allocator, every arena
  size_t heap_system_bytes = 0;  // what the allocator took from the system
};

ProcessMemory ReadProcessMemory();

// Returns the allocator's free pages to the system (malloc_trim): after a burst (a client's
// queue filled, then dropped), freed memory would otherwise stay resident in its arena.
void TrimFreeHeap();

}  // namespace dsim::bridge
