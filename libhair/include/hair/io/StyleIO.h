#pragma once
/**
 * @file StyleIO.h
 * @brief Style files: the versioned JSON of doc/STYLE_FORMAT.md and the maps it names.
 */
#include "hair/style/Style.h"

#include <filesystem>

namespace hair
{
/**
 * Reads a style JSON file and the maps it names (relative to its folder).
 * Throws hair::Error naming the file and the problem: invalid JSON, wrong types, a version newer
 * than kStyleVersion, a missing map, a map path escaping the style's folder, absurd values.
 */
Style loadStyle(const std::filesystem::path& path);

/// Writes the JSON and its maps atomically (temporary file, then rename), next to @p path.
void saveStyle(const Style& style, const std::filesystem::path& path);

/**
 * Checks @p style's parameters (not its maps) by the rules loadStyle reads a file's with: throws
 * hair::Error naming @p source and the field ("growth.stiffness: 0 must be positive") for a
 * value the format refuses. What an editor checks a change with before growing it.
 */
void checkStyleParameters(const Style& style, const std::string& source);
} // namespace hair
