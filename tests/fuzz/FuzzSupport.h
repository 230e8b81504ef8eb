#pragma once
/**
 * @file FuzzSupport.h
 * @brief What the fuzz targets share: a private scratch folder and a way to put bytes in a file.
 *
 * libhair's readers take paths (OpenImageIO chooses a decoder from the file), so each input is
 * written to a file in a folder of this process's own, in /dev/shm when there is one.
 */
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace follicle::fuzz
{
/// A folder only this process writes to, created on first use.
inline const std::filesystem::path& scratchFolder()
{
  static const std::filesystem::path folder = []
  {
    std::error_code ec;
    std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
      ? "/dev/shm"
      : std::filesystem::temp_directory_path();
    std::filesystem::path f = base / ("follicle_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(f);
    return f;
  }();
  return folder;
}

/// Replaces @p path with exactly @p size bytes of @p data.
inline void writeBytes(const std::filesystem::path& path,
  const std::uint8_t* data,
  std::size_t size)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out)
  {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

/// A failed oracle: report and abort, which libFuzzer and the replay test both catch.
[[noreturn]] inline void violated(const char* what)
{
  std::fprintf(stderr, "fuzz: oracle violated: %s\n", what);
  std::abort();
}
} // namespace follicle::fuzz
