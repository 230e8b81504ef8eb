#pragma once
/**
 * @file Parallel.h
 * @brief A minimal parallel loop over independent work items.
 */
#include <cstddef>
#include <functional>

namespace hair
{
/// Number of threads to use when the user asks for 0 ("all cores").
int defaultThreadCount();

/**
 * Calls @p body(i) for every i in [0, count) on up to @p threads threads (0 = all cores).
 * Items are handed out dynamically; results must not depend on which thread runs which item.
 * The first exception thrown by a body is rethrown after all threads stop.
 */
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body);
} // namespace hair
