#include "hair/ImageIO.h"

#include "hair/AtomicFile.h"
#include "hair/Error.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <string>
#include <system_error>

namespace hair
{
namespace
{
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem)
{
  throw Error(path.string() + ": " + problem);
}

/// OIIO's messages can span lines and repeat the file name; keep the first line.
std::string firstLine(std::string message)
{
  const auto newline = message.find('\n');
  if (newline != std::string::npos)
  {
    message.resize(newline);
  }
  return message.empty() ? std::string("unknown error") : message;
}

OIIO::TypeDesc typeFor(PixelEncoding encoding)
{
  switch (encoding)
  {
    case PixelEncoding::UInt8:
      return OIIO::TypeDesc::UINT8;
    case PixelEncoding::UInt16:
      return OIIO::TypeDesc::UINT16;
    case PixelEncoding::Float:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UINT8;
}

const char* encodingName(PixelEncoding encoding)
{
  switch (encoding)
  {
    case PixelEncoding::UInt8:
      return "8-bit";
    case PixelEncoding::UInt16:
      return "16-bit";
    case PixelEncoding::Float:
      return "float";
  }
  return "unknown";
}

PixelEncoding encodingOf(OIIO::TypeDesc format)
{
  if (format.basetype == OIIO::TypeDesc::UINT8 || format.basetype == OIIO::TypeDesc::INT8)
  {
    return PixelEncoding::UInt8;
  }
  if (format.is_floating_point())
  {
    return PixelEncoding::Float;
  }
  return PixelEncoding::UInt16;
}

/// Swaps row y with row height-1-y: files run top-down, Image rows bottom-up.
void flipRows(std::vector<float>& pixels, std::size_t rowLength, std::size_t height)
{
  for (std::size_t y = 0; y < height / 2; ++y)
  {
    const auto top = pixels.begin() + static_cast<std::ptrdiff_t>(y * rowLength);
    const auto bottom = pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * rowLength);
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(rowLength), bottom);
  }
}
/// Reads the whole image as integer codes of type T and stores code / @p maxCode.
template<typename T, typename OnFailure>
void readCodes(OIIO::ImageInput& input,
  OIIO::TypeDesc type,
  std::vector<float>& out,
  float maxCode,
  const OnFailure& onFailure)
{
  std::vector<T> codes(out.size());
  if (!input.read_image(0, 0, 0, input.spec().nchannels, type, codes.data()))
  {
    onFailure();
  }
  std::transform(codes.begin(),
    codes.end(),
    out.begin(),
    [maxCode](T code) { return static_cast<float>(code) / maxCode; });
}
} // namespace

Image readImage(const std::filesystem::path& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    fail(path, std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
  }
  if (std::filesystem::file_size(path, ec) == 0)
  {
    fail(path, "the file is empty");
  }

  // Alpha stays unassociated: style maps are data, and OIIO would otherwise premultiply the
  // colour channels of PNGs by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input)
  {
    fail(path, "cannot read the image: " + firstLine(OIIO::geterror()));
  }
  const OIIO::ImageSpec& spec = input->spec();

  // Every check on the header happens before the pixel buffer is allocated.
  if (spec.width <= 0 || spec.height <= 0 || spec.depth <= 0 || spec.nchannels <= 0)
  {
    fail(path,
      "the image has zero size (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
        ", " + std::to_string(spec.nchannels) + " channels)");
  }
  if (spec.depth > 1)
  {
    fail(path, "volume images (depth " + std::to_string(spec.depth) + ") are not supported");
  }
  if (spec.width > kMaxImageDimension || spec.height > kMaxImageDimension ||
    std::int64_t{ spec.width } * spec.height > kMaxImagePixels)
  {
    fail(path,
      "the image claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
        " pixels; the limit is " + std::to_string(kMaxImageDimension) + " per side and " +
        std::to_string(kMaxImagePixels) + " in all");
  }
  if (spec.nchannels > kMaxImageChannels)
  {
    fail(path,
      "the image claims " + std::to_string(spec.nchannels) + " channels; the limit is " +
        std::to_string(kMaxImageChannels));
  }

  const PixelEncoding encoding = encodingOf(spec.format);
  Image image(spec.width, spec.height, spec.nchannels, 0.0f, encoding);
  const auto readFailed = [&]
  {
    fail(
      path, "cannot read the pixels (truncated or corrupt file?): " + firstLine(input->geterror()));
  };
  if (encoding == PixelEncoding::Float)
  {
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels().data()))
    {
      readFailed();
    }
  }
  else
  {
    // Integer codes are read as integers and divided here: OIIO multiplies by 1/255, which
    // is off by an ulp for some codes, and code k must read as exactly k / 255.0f so that a
    // value a caller writes as k / 255.0f comes back equal.
    const bool eight = encoding == PixelEncoding::UInt8;
    if (eight)
    {
      readCodes<std::uint8_t>(*input, OIIO::TypeDesc::UINT8, image.pixels(), 255.0f, readFailed);
    }
    else
    {
      readCodes<std::uint16_t>(
        *input, OIIO::TypeDesc::UINT16, image.pixels(), 65535.0f, readFailed);
    }
  }
  // Some readers report a failure only through the error state (libpng warnings on bad CRCs).
  if (input->has_error())
  {
    fail(path, "corrupt image: " + firstLine(input->geterror()));
  }
  input->close();
  flipRows(image.pixels(),
    static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.nchannels),
    static_cast<std::size_t>(spec.height));
  return image;
}

void writeImage(const Image& image, const std::filesystem::path& path, PixelEncoding encoding)
{
  if (image.width() <= 0 || image.height() <= 0 || image.channels() <= 0)
  {
    fail(path,
      "cannot write an image of zero size (" + std::to_string(image.width()) + "x" +
        std::to_string(image.height()) + ", " + std::to_string(image.channels()) + " channels)");
  }
  const std::size_t rowLength =
    static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.channels());
  if (image.pixels().size() != rowLength * static_cast<std::size_t>(image.height()))
  {
    fail(path, "the image's pixel buffer does not match its size");
  }

  const std::filesystem::path temporary = temporarySiblingPath(path);
  auto output = OIIO::ImageOutput::create(temporary.string());
  if (!output)
  {
    fail(path,
      "no image format for the extension '" + path.extension().string() +
        "': " + firstLine(OIIO::geterror()));
  }
  const OIIO::TypeDesc type = typeFor(encoding);
  OIIO::ImageSpec spec(image.width(), image.height(), image.channels(), type);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (encoding == PixelEncoding::Float)
  {
    // EXR keeps OIIO's default lossless zip compression; nothing to choose for PNG/TIFF.
    spec.attribute("compression", "zip");
  }

  auto discard = [&temporary]
  {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  };
  if (!output->open(temporary.string(), spec))
  {
    discard();
    fail(path, "cannot create the image: " + firstLine(output->geterror()));
  }
  // Formats adjust what they cannot store (PNG turns float into 16-bit): refuse instead, so a
  // comb map never loses its sign or precision without the caller knowing.
  if (output->spec().format != type || output->spec().nchannels != image.channels())
  {
    output->close();
    discard();
    fail(path,
      std::string("the ") + output->format_name() + " format cannot store " +
        std::to_string(image.channels()) + "-channel " + encodingName(encoding) + " pixels");
  }

  std::vector<float> flipped = image.pixels();
  flipRows(flipped, rowLength, static_cast<std::size_t>(image.height()));
  const bool written = output->write_image(OIIO::TypeDesc::FLOAT, flipped.data());
  const std::string writeError = written ? std::string() : firstLine(output->geterror());
  const bool closed = output->close();
  if (!written || !closed)
  {
    const std::string problem = written ? firstLine(output->geterror()) : writeError;
    output.reset();
    discard();
    fail(path, "cannot write the image: " + problem);
  }
  output.reset();
  replaceWithTemporary(temporary, path);
}
} // namespace hair
