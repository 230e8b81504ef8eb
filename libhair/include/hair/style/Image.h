#pragma once
/**
 * @file Image.h
 * @brief A float image with any number of channels: the container under every style map.
 */
#include <cstddef>
#include <string>
#include <vector>

namespace hair
{
/// How the pixels were stored on disk; decides how signed data (comb vectors) decode.
enum class PixelEncoding
{
  UInt8,
  UInt16,
  Float
};

/**
 * @class Image
 * @brief width × height pixels of `channels` floats, row 0 at texture v = 0 (bottom row).
 *
 * Integer images hold values normalised to [0, 1]; float images hold raw values.
 * Shape of `pixels`: height × width × channels, row-major.
 */
class Image
{
public:
  Image() = default;
  Image(int width,
    int height,
    int channels,
    float fill = 0.0f,
    PixelEncoding encoding = PixelEncoding::UInt8);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  bool empty() const { return pixels_.empty(); }
  PixelEncoding encoding() const { return encoding_; }
  void setEncoding(PixelEncoding encoding) { encoding_ = encoding; }

  float& at(int x, int y, int c)
  {
    return pixels_[(static_cast<std::size_t>(y) * width_ + x) * channels_ + c];
  }
  float at(int x, int y, int c) const
  {
    return pixels_[(static_cast<std::size_t>(y) * width_ + x) * channels_ + c];
  }
  std::vector<float>& pixels() { return pixels_; }
  const std::vector<float>& pixels() const { return pixels_; }

  bool operator==(const Image& other) const = default;

private:
  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
  PixelEncoding encoding_ = PixelEncoding::UInt8;
  std::vector<float> pixels_;
};
} // namespace hair
