#pragma once
/**
 * @file Parallel.h
 * @brief A parallel loop over independent work items (oneTBB underneath).
 */
#include <cstddef>
#include <functional>

namespace hair
{
/// Number of threads to use when the user asks for 0 ("all cores").
int defaultThreadCount();

/**
 * Calls @p body(i) for every i in [0, count) on up to @p threads threads (0 = all cores; more
 * than the cores is honoured too), in a TBB arena of that many slots. Each item is one task, so
 * the partition is fixed; which thread runs an item is not, and results must not depend on it.
 * The first exception thrown by a body is rethrown once the running bodies have finished; items
 * not yet started are skipped.
 */
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body);
} // namespace hair
