#include "hair/core/Parallel.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace hair
{
namespace
{
/// The arena of @p threads slots (the caller's included), made once per count and kept: making
/// one per call costs more than a small regrow. Concurrent callers of one count share it.
tbb::task_arena& arenaOf(int threads)
{
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<tbb::task_arena>> arenas;
  const std::lock_guard lock(mutex);
  std::unique_ptr<tbb::task_arena>& arena = arenas[threads];
  if (!arena)
  {
    arena = std::make_unique<tbb::task_arena>(threads);
  }
  return *arena;
}

/// How many parallelFor bodies the calling thread is inside (RAII: one more while it lives).
class BodyDepth
{
public:
  BodyDepth() { ++depth_; }
  ~BodyDepth() { --depth_; }
  BodyDepth(const BodyDepth&) = delete;
  BodyDepth& operator=(const BodyDepth&) = delete;
  static int current() { return depth_; }

private:
  static thread_local int depth_;
};

thread_local int BodyDepth::depth_ = 0;
} // namespace

int defaultThreadCount()
{
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body)
{
  const std::size_t workers = std::min<std::size_t>(
    count, static_cast<std::size_t>(threads > 0 ? threads : defaultThreadCount()));
  if (workers <= 1)
  {
    for (std::size_t i = 0; i < count; ++i)
    {
      body(i);
    }
    return;
  }
  // TBB's pool has one thread per core; a caller asking for more (to show that results do not
  // depend on the thread count, say) gets them for the call.
  std::optional<tbb::global_control> wider;
  if (workers > tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism))
  {
    wider.emplace(tbb::global_control::max_allowed_parallelism, workers);
  }
  // One task per item (grain 1, simple partitioner): the split never depends on timing, and a
  // body computes the same whichever thread runs it. A body's exception cancels the items not
  // yet started and is rethrown here once the running ones have finished.
  const auto run = [&]
  {
    tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, count, 1),
      [&](const tbb::blocked_range<std::size_t>& range)
      {
        for (std::size_t i = range.begin(); i != range.end(); ++i)
        {
          const BodyDepth inBody;
          body(i);
        }
      },
      tbb::simple_partitioner());
  };
  arenaOf(static_cast<int>(workers))
    .execute(
      [&]
      {
        if (BodyDepth::current() > 0)
        {
          // Called from a body: while it waits, this thread runs only this call's items, never
          // another item of the outer call (which would reuse the thread's scratch under it).
          tbb::this_task_arena::isolate(run);
        }
        else
        {
          run();
        }
      });
}
} // namespace hair
