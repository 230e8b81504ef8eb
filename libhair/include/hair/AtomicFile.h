#pragma once
/**
 * @file AtomicFile.h
 * @brief Replace a file in one step, so a crash or a failed write never leaves half a file.
 *
 * Every writer in libhair writes a temporary sibling of the target and renames it over the
 * target: a rename within one folder is atomic on POSIX file systems, so readers see either the
 * old file or the new one.
 */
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
 * @brief Renames the finished @p temporary over @p target; removes @p temporary on failure.
 *
 * Throws hair::Error "<target>: <problem>" if the rename fails.
 */
void replaceWithTemporary(const std::filesystem::path& temporary,
  const std::filesystem::path& target);

/**
 * @brief Writes @p contents to @p path atomically (temporary sibling, then rename).
 *
 * Throws hair::Error "<path>: <problem>" on failure; @p path is then left as it was.
 */
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);
} // namespace hair
