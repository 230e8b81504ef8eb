#pragma once
/**
 * @file AtomicFile.h
 * @brief Replace a file in one step, so a crash or a failed write never leaves half a file.
 *
 * Every writer in libhair writes a temporary sibling of the target, flushes it to disk (fsync),
 * renames it over the target and flushes the folder: a rename within one folder is atomic on
 * POSIX file systems, so readers, a crash or a kill mid-save see either the old file or the new
 * one, never half of one; after a power cut the new name never points at unwritten data.
 */
#include <cstddef>
#include <filesystem>
#include <string_view>

namespace hair
{
/**
 * @brief A path next to @p target that does not exist yet, keeping its extension.
 *
 * `folder/name.png` gives `folder/name.tmp<unique>.png`: the extension is kept because image
 * libraries choose the file format from it.
 */
std::filesystem::path temporarySiblingPath(const std::filesystem::path& target);

/**
 * @brief Flushes the finished @p temporary to disk, renames it over @p target and flushes the
 * folder; removes @p temporary on failure.
 *
 * Throws hair::Error "<target>: <problem>" if the flush or the rename fails.
 */
void replaceWithTemporary(const std::filesystem::path& temporary,
  const std::filesystem::path& target);

/**
 * @brief Writes @p contents to @p path atomically: temporary sibling, fsync, rename, fsync of
 * the folder.
 *
 * Throws hair::Error "<path>: <problem>" on failure; @p path is then left as it was.
 */
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

/**
 * @brief Writes @p contents to the new file @p temporary (it must not exist) and flushes it to
 * disk, without renaming it: for callers that write several files before replacing any (a style
 * and its maps), then call replaceWithTemporary for each.
 *
 * Throws hair::Error "<target>: <problem>"; @p temporary is then removed.
 */
void writeTemporaryFile(const std::filesystem::path& temporary,
  std::string_view contents,
  const std::filesystem::path& target);

/// Called by writeFileAtomically and writeTemporaryFile after each write(2) of at most 1 MiB to @p
/// temporary.
using AtomicWriteObserver = void (*)(const std::filesystem::path& temporary,
  std::size_t bytesWritten,
  std::size_t bytesTotal);

/**
 * @brief Installs (or, with nullptr, removes) a process-wide observer of atomic writes.
 *
 * For tests and progress: a test stops a writer mid-file here and kills it, to check the target
 * survives. Not for production control flow.
 */
void setAtomicWriteObserver(AtomicWriteObserver observer);
} // namespace hair
