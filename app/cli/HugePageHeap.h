#pragma once
/**
 * @file HugePageHeap.h
 * @brief Puts the start of the process heap on transparent huge pages.
 */
#include <cstddef>

namespace follicle::cli
{
/**
 * Grows the main heap by @p bytes now and asks the kernel to back that range with transparent
 * huge pages (madvise MADV_HUGEPAGE; Debian's default THP mode, "madvise", honours only such
 * requests), keeps blocks up to 64 MiB on the heap and freed memory for reuse, and has every
 * thread allocate from it (one arena).
 *
 * Preparing and growing a groom touches some 100 MiB once (the prepared mesh, its face tables,
 * the distance field, the strands): with 4 KiB pages that was 28,000 page faults, a quarter of
 * a second of `follicle-cli grow` on the bunny on a virtual machine. Memory that is never touched
 * is never backed; a kernel without THP ignores the request and nothing changes. Call once, at
 * the start of main, before threads start. glibc only (elsewhere a no-op).
 */
void reserveHugePageHeap(std::size_t bytes);
} // namespace follicle::cli
