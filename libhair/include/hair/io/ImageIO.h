#pragma once
/**
 * @file ImageIO.h
 * @brief Reading and writing style-map images (PNG, TIFF, OpenEXR, ... via OpenImageIO).
 *
 * Images are held bottom row first (row 0 at texture v = 0) while files store the top row first,
 * so both functions flip. Integer files are normalised to [0, 1]; float files keep raw values
 * (negative comb components included).
 */
#include "hair/style/Image.h"

#include <cstdint>
#include <filesystem>

namespace hair
{
/// Largest width or height readImage accepts: a header claiming more is refused before any
/// pixel memory is allocated (a 64-byte file can claim terabytes).
inline constexpr int kMaxImageDimension = 16384;
/// Largest width × height readImage accepts (64 Mi pixels: 1 GiB of RGBA floats).
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{ 64 } * 1024 * 1024;
/// Largest channel count readImage accepts.
inline constexpr int kMaxImageChannels = 16;
/// Most uncompressed pixel bytes readImage believes one byte of file can hold (deflate's limit
/// is about 1032); a header claiming more than this times the file size (+ 64 KiB) is refused as
/// truncated or corrupt before the pixels are allocated.
inline constexpr double kMaxImageCompression = 2048.0;

/**
 * @brief Reads every channel of the first subimage of @p path as floats.
 *
 * The result's encoding() records the file's storage: UInt8 for 8-bit files, UInt16 for other
 * integer files, Float for half/float/double files. The decoder is the one the extension names
 * (.png, .tif, .exr, ...): a file that is not what its name says is refused, not handed to every
 * decoder OpenImageIO has. Throws hair::Error "<path>: <problem>" for a missing, unreadable,
 * truncated or corrupt file (PNG chunk structure and checksums are checked before decoding), a
 * zero-size image, or a header exceeding kMaxImageDimension, kMaxImagePixels,
 * kMaxImageChannels or kMaxImageCompression times the file size.
 */
Image readImage(const std::filesystem::path& path);

/**
 * @brief Writes @p image to @p path atomically, stored as @p encoding.
 *
 * The format follows the extension (.png, .tif, .exr, ...). Integer encodings clamp to [0, 1]
 * and round to the nearest code. Throws hair::Error "<path>: <problem>" for an empty or
 * inconsistent image, an unknown extension, or a format that cannot store @p encoding (PNG
 * cannot hold floats; OpenEXR cannot hold 8/16-bit integers) rather than silently converting.
 */
void writeImage(const Image& image, const std::filesystem::path& path, PixelEncoding encoding);
} // namespace hair
