#pragma once
/**
 * @file OiioPlugin.h
 * @brief The C interface between libhair's ImageIO and follicle_oiio, the module that holds
 * every OpenImageIO call (libhair internal).
 *
 * OpenImageIO pulls in some 260 shared libraries, whose loading took half a second of every
 * start of follicle-cli; PNG (every shipped map) is read and written with libpng directly, and
 * the module is dlopen()ed only when a file of another format (EXR, TIFF, ...) is first read or
 * written. Plain C types only, so the module and libhair share no C++ ABI beyond the compiler.
 */
#include <cstddef>

extern "C"
{
  /// What the module reports of an opened image, before any pixel is read.
  struct FollicleOiioHeader
  {
    int width;
    int height;
    int depth;
    int channels;
    int encoding;       ///< a hair::PixelEncoding value
    int bytesPerSample; ///< of the file's storage (for the size-versus-file check)
    const char* format; ///< the format's name ("tiff", "openexr", ...), owned by the module
  };

  /// The module's functions. Each returns 0 (or null) on failure, with a problem statement
  /// (not naming the file: the caller does) written to @p error, at most @p errorSize bytes.
  struct FollicleOiioApi
  {
    int version; ///< kFollicleOiioApiVersion of the module's build
    /// Opens @p path with the reader that @p extension (with its dot) names, only that one.
    void* (*open)(const char* path,
      const char* extension,
      FollicleOiioHeader* header,
      char* error,
      std::size_t errorSize);
    /// Reads every pixel of an open image, top row first, as floats: integer codes divided by
    /// 255 or 65535, float files as they are.
    int (*read)(void* reader, float* pixels, char* error, std::size_t errorSize);
    void (*close)(void* reader);
    /// Writes a new file @p path (its extension picks the format) of @p pixels, top row first,
    /// stored as @p encoding (a hair::PixelEncoding value).
    int (*write)(const char* path,
      int width,
      int height,
      int channels,
      int encoding,
      const float* pixels,
      char* error,
      std::size_t errorSize);
  };

  /// The module's one exported symbol.
  using FollicleOiioEntry = const FollicleOiioApi* (*)();
}

/// Bumped whenever FollicleOiioApi changes, so a stale module is refused, not misused.
inline constexpr int kFollicleOiioApiVersion = 1;
/// The name of the module's entry point (FollicleOiioEntry).
inline constexpr const char* kFollicleOiioEntryName = "follicle_oiio_api";
