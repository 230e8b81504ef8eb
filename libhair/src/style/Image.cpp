#include "hair/style/Image.h"

#include "hair/core/Error.h"

#include <string>

namespace hair
{
Image::Image(int width, int height, int channels, float fill, PixelEncoding encoding)
  : width_(width)
  , height_(height)
  , channels_(channels)
  , encoding_(encoding)
{
  // A negative size would wrap to a huge allocation in the size_t arithmetic below.
  if (width < 0 || height < 0 || channels < 0)
  {
    throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) + "x" +
      std::to_string(channels) + " is negative");
  }
  pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
      static_cast<std::size_t>(channels),
    fill);
}
} // namespace hair
