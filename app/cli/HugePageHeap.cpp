#include "HugePageHeap.h"

#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace follicle::cli
{
void reserveHugePageHeap(std::size_t bytes)
{
#if defined(__GLIBC__) && defined(__linux__)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{ 2 } << 20;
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
  // The huge pages wholly inside [probe, the heap's end): pointer arithmetic on the heap.
  auto* const start = static_cast<char*>(probe);
  auto* const heapEnd = static_cast<char*>(sbrk(0));
  const std::uintptr_t skip =
    (kHugePage - reinterpret_cast<std::uintptr_t>(start) % kHugePage) % kHugePage;
  if (heapEnd > start + skip)
  {
    const auto length = static_cast<std::uintptr_t>(heapEnd - (start + skip));
    // Advice only: if the kernel refuses (no THP), the pages are ordinary ones.
    (void)madvise(start + skip, length - length % kHugePage, MADV_HUGEPAGE);
  }
  std::free(probe);
#else
  (void)bytes;
#endif
}
} // namespace follicle::cli
