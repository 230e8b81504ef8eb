// parallelFor (oneTBB underneath): every item exactly once, the thread count honoured (never
// more, and as many as asked even beyond the cores), exceptions rethrown after the others stop.
#include "hair/core/Error.h"
#include "hair/core/Parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace
{
TEST(Parallel, RunsEveryItemExactlyOnce)
{
  for (const int threads : { 0, 1, 2, 3, 8 })
  {
    constexpr std::size_t count = 1000;
    std::vector<std::atomic<int>> visits(count);
    hair::parallelFor(count, threads, [&](std::size_t i) { visits[i].fetch_add(1); });
    for (std::size_t i = 0; i < count; ++i)
    {
      ASSERT_EQ(visits[i].load(), 1) << "item " << i << " on " << threads << " threads";
    }
  }
  bool called = false;
  hair::parallelFor(0, 4, [&](std::size_t) { called = true; });
  EXPECT_FALSE(called);
}

TEST(Parallel, UsesAsManyThreadsAsAskedAndNoMore)
{
  // The first `threads` items wait for each other (up to a generous timeout on a loaded
  // machine): they meet only if that many threads run at once. 3 and 4 exceed this machine's
  // 2 cores on CI, so TBB's one-thread-per-core pool must be widened for them.
  for (const int threads : { 1, 2, 3, 4 })
  {
    std::mutex mutex;
    std::condition_variable met;
    int arrived = 0;
    int inside = 0;
    int peak = 0;
    std::set<std::thread::id> ids;
    hair::parallelFor(static_cast<std::size_t>(4 * threads),
      threads,
      [&](std::size_t)
      {
        std::unique_lock lock(mutex);
        ids.insert(std::this_thread::get_id());
        ++arrived;
        ++inside;
        peak = std::max(peak, inside);
        met.notify_all();
        met.wait_for(lock, std::chrono::seconds(30), [&] { return arrived >= threads; });
        --inside;
      });
    EXPECT_EQ(peak, threads) << threads << " threads asked";
    EXPECT_LE(ids.size(), static_cast<std::size_t>(threads)) << threads << " threads asked";
  }
}

TEST(Parallel, RethrowsABodysErrorAfterTheOthersStop)
{
  std::atomic<int> inside{ 0 };
  std::atomic<int> done{ 0 };
  try
  {
    hair::parallelFor(200,
      3,
      [&](std::size_t i)
      {
        ++inside;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        --inside;
        if (i == 17)
        {
          throw hair::Error("item 17 failed");
        }
        ++done;
      });
    FAIL() << "expected hair::Error";
  }
  catch (const hair::Error& e)
  {
    EXPECT_STREQ(e.what(), "item 17 failed");
    EXPECT_EQ(inside.load(), 0) << "a body still ran after parallelFor returned";
  }
  EXPECT_LT(done.load(), 200);
}
} // namespace
