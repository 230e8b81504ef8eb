#pragma once
/**
 * @file PngCodec.h
 * @brief PNG reading and writing with libpng, the reference PNG library (libhair internal:
 * ImageIO's PNG path, which needs no OpenImageIO).
 *
 * Every PNG colour type is read (grey, grey + alpha, RGB, RGBA, palette; 1-16 bits; interlaced
 * or not), expanded as OpenImageIO's PNG reader does: a palette becomes RGB, grey below 8 bits
 * becomes 8-bit, a tRNS chunk becomes an alpha channel. No gamma or colour conversion: maps are
 * data. Problems are returned as statements that do not name the file; the caller does.
 */
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace hair::png
{
/// Where libpng's error handler leaves its message.
struct ErrorMessage
{
  std::array<char, 256> text{};
};

/// An open PNG file whose header has been read.
class Reader
{
public:
  /// Opens @p path and reads its header; ok() says whether that worked, problem() why not.
  explicit Reader(const std::filesystem::path& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  bool ok() const { return problem_.empty(); }
  const std::string& problem() const { return problem_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  /// 8 or 16: what the samples are after expansion.
  int bitDepth() const { return bitDepth_; }

  /// Reads every row (top first), each sample of 16-bit images as two big-endian bytes, into
  /// @p bytes (resized). False, with problem() set, if the file turns out truncated or corrupt.
  bool readRows(std::vector<unsigned char>& bytes);

private:
  bool readHeader();

  std::FILE* file_ = nullptr;
  void* png_ = nullptr;  // png_structp
  void* info_ = nullptr; // png_infop
  ErrorMessage error_;
  std::string problem_;
  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
  int bitDepth_ = 0;
};

/**
 * Writes a new PNG file @p path of @p bytes (rows top first; 16-bit samples as two big-endian
 * bytes) with 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA) channels at @p bitDepth 8 or 16.
 * Returns "" or the problem.
 */
std::string write(const std::filesystem::path& path,
  int width,
  int height,
  int channels,
  int bitDepth,
  const std::vector<unsigned char>& bytes);
} // namespace hair::png
