#pragma once
/**
 * @file ImageIOInternal.h
 * @brief The half of writeImage that writes a file without renaming it (libhair internal), so
 * saveStyle can write every file of a style before it replaces any.
 */
#include "hair/style/Image.h"

#include <filesystem>

namespace hair
{
/**
 * Writes @p image to @p temporary (a new file whose extension picks the format), stored as
 * @p encoding, with the checks of writeImage; errors name @p target, the file @p temporary will
 * replace. On failure @p temporary is removed. The caller renames it (replaceWithTemporary).
 */
void writeImageFile(const Image& image,
  const std::filesystem::path& temporary,
  const std::filesystem::path& target,
  PixelEncoding encoding);
} // namespace hair
