#include "hair/core/Parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hair
{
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
  std::atomic<std::size_t> next{ 0 };
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto work = [&]
  {
    for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1))
    {
      try
      {
        body(i);
      }
      catch (...)
      {
        const std::lock_guard lock(failureMutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
        next.store(count);
      }
    }
  };
  std::vector<std::jthread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t)
  {
    pool.emplace_back(work);
  }
  work();
  pool.clear(); // joins
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}
} // namespace hair
