#include "hair/core/HugePages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hair
{
void adviseHugePages(void* data, std::size_t bytes)
{
#if defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{ 2 } << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (data == nullptr || last <= first)
  {
    return;
  }
  // A hint: where the kernel declines (THP off, no memory to spare), the pages stay small.
  static_cast<void>(
    madvise(static_cast<char*>(data) + (first - begin), last - first, MADV_HUGEPAGE));
#else
  static_cast<void>(data);
  static_cast<void>(bytes);
#endif
}
} // namespace hair
