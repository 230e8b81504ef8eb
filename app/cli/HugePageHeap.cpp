#include "HugePageHeap.h"

#include "hair/core/HugePages.h"

#include <cstdlib>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <unistd.h>
#endif

namespace follicle::cli
{
void reserveHugePageHeap(std::size_t bytes)
{
#if defined(__GLIBC__) && defined(__linux__)
  constexpr int kMaxHeapBlock = 64 << 20;
  constexpr int kDefaultTopPad = 128 << 10; // glibc's DEFAULT_TOP_PAD
  if (bytes == 0 || bytes > (std::size_t{ 1 } << 30))
  {
    return;
  }
  // Blocks up to 64 MiB (the distance field's grid, the strands' nodes) come from the heap, not
  // from an mmap of their own, and freed memory stays in the heap: the next block reuses pages
  // that are already backed.
  // Every thread allocates from this heap too: a thread's own arena (glibc makes one per thread
  // that allocates) would be on ordinary pages again, and the collision surface's exact-distance
  // tables are built on a thread of their own.
  if (mallopt(M_ARENA_MAX, 1) == 0 || mallopt(M_MMAP_THRESHOLD, kMaxHeapBlock) == 0 ||
    mallopt(M_TRIM_THRESHOLD, static_cast<int>(2 * bytes)) == 0 ||
    mallopt(M_TOP_PAD, static_cast<int>(bytes)) == 0)
  {
    return;
  }
  // One allocation the current top cannot hold makes glibc extend the heap by it plus the pad.
  void* probe = std::malloc(std::size_t{ 1 } << 20);
  mallopt(M_TOP_PAD, kDefaultTopPad);
  if (probe == nullptr)
  {
    return;
  }
  // The huge pages wholly inside [probe, the heap's end).
  auto* const start = static_cast<char*>(probe);
  auto* const heapEnd = static_cast<char*>(sbrk(0));
  if (heapEnd > start)
  {
    hair::adviseHugePages(start, static_cast<std::size_t>(heapEnd - start));
  }
  std::free(probe);
#else
  (void)bytes;
#endif
}
} // namespace follicle::cli
