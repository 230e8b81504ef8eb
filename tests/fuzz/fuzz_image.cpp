// Fuzz target: the map decoding path (hair::readImage through OpenImageIO).
//
// The first byte picks the file extension (PNG, OpenEXR, TIFF: the tested map formats), the rest
// is the file. OpenImageIO falls back to sniffing when the extension lies, so every decoder it
// has can be reached. Oracles beyond "no crash, no sanitizer report": every failure is a
// hair::Error; an image that is read respects the documented limits and holds exactly
// width × height × channels values.
#include "FuzzSupport.h"

#include "hair/core/Error.h"
#include "hair/io/ImageIO.h"

#include <array>
#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  static const std::array<const char*, 3> extensions{ ".png", ".exr", ".tif" };
  const std::filesystem::path file = follicle::fuzz::scratchFolder() /
    (std::string("map") + extensions[data[0] % extensions.size()]);
  follicle::fuzz::writeBytes(file, data + 1, size - 1);
  hair::Image image;
  try
  {
    image = hair::readImage(file);
  }
  catch (const hair::Error&)
  {
    return 0;
  }
  if (image.width() < 1 || image.height() < 1 || image.width() > hair::kMaxImageDimension ||
    image.height() > hair::kMaxImageDimension ||
    std::int64_t{ image.width() } * image.height() > hair::kMaxImagePixels ||
    image.channels() < 1 || image.channels() > hair::kMaxImageChannels)
  {
    follicle::fuzz::violated("readImage returned an image outside the documented limits");
  }
  if (image.pixels().size() !=
    static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.height()) *
      static_cast<std::size_t>(image.channels()))
  {
    follicle::fuzz::violated("readImage returned a pixel buffer not matching its size");
  }
  return 0;
}
