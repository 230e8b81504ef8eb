// adviseHugePages is a hint: whatever the kernel makes of it, memory keeps its contents, and odd
// sizes and places (unaligned, small, null) are harmless.
#include "hair/core/HugePages.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

TEST(HugePages, AdviceNeverChangesContentsAndTakesAnyRange)
{
  std::vector<std::uint32_t> values(3u << 20); // 12 MiB: several whole huge pages inside
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    values[i] = static_cast<std::uint32_t>(i * 2654435761u);
  }
  hair::adviseHugePages(values.data(), values.size() * sizeof(std::uint32_t));
  hair::adviseHugePages(values.data() + 3, 4096); // unaligned, under a huge page: nothing
  hair::adviseHugePages(nullptr, 1u << 30);
  hair::adviseHugePages(values.data(), 0);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    wrong += values[i] != static_cast<std::uint32_t>(i * 2654435761u) ? 1 : 0;
  }
  EXPECT_EQ(wrong, 0u);
  // Fresh memory advised before its first write reads back what is then written.
  std::vector<std::uint64_t> fresh;
  fresh.reserve(1u << 20);
  hair::adviseHugePages(fresh.data(), fresh.capacity() * sizeof(std::uint64_t));
  fresh.assign(1u << 20, 7u);
  std::uint64_t sum = 0;
  for (const std::uint64_t v : fresh)
  {
    sum += v;
  }
  EXPECT_EQ(sum, 7u << 20);
}
