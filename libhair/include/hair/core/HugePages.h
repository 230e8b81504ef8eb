#pragma once
/**
 * @file HugePages.h
 * @brief Asks the kernel for transparent huge pages over a fresh, large allocation, so that its
 * first touch faults once per 2 MiB instead of once per 4 KiB (a 5-million-strand groom is about
 * 1 GB of nodes, a quarter of a million small page faults).
 */
#include <cstddef>

namespace hair
{
/**
 * Advises huge pages for the whole 2 MiB pages inside [@p data, @p data + @p bytes), before it is
 * first written. Does nothing for less than 2 MiB, where the system has no such advice, or where
 * the kernel declines: it is a hint, never a change of contents.
 */
void adviseHugePages(void* data, std::size_t bytes);
} // namespace hair
