#include "hair/io/ImageIO.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include "io/ImageIOInternal.h"

#include <OpenImageIO/imageio.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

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

PixelEncoding encodingOf(const OIIO::TypeDesc& format)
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

std::uint32_t bigEndian32(const unsigned char* p)
{
  return (std::uint32_t{ p[0] } << 24) | (std::uint32_t{ p[1] } << 16) |
    (std::uint32_t{ p[2] } << 8) | std::uint32_t{ p[3] };
}

/**
 * Walks the chunks of a PNG file and checks its structure (every chunk whole and matching its
 * CRC, IHDR first, image data present, IEND last) before libpng sees it. libpng prints its own
 * "libpng error: ..." line on stderr for a truncated or corrupt file, beside the one clear line
 * the caller gives; turned away here, the file produces only ours. Files that are not PNGs are
 * left to OpenImageIO.
 */
void checkPngStructure(const std::filesystem::path& path)
{
  static constexpr std::array<unsigned char, 8> kSignature{
    0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'
  };
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> signature{};
  if (!in.read(reinterpret_cast<char*>(signature.data()), signature.size()) ||
    signature != kSignature)
  {
    return; // not a PNG (or shorter than a signature): OpenImageIO decides
  }
  bool first = true;
  bool sawData = false;
  std::vector<unsigned char> chunk;
  for (;;)
  {
    std::array<unsigned char, 8> header{};
    in.read(reinterpret_cast<char*>(header.data()), header.size());
    if (in.gcount() == 0)
    {
      fail(path, "truncated PNG: the file ends before its IEND chunk");
    }
    if (in.gcount() != static_cast<std::streamsize>(header.size()))
    {
      fail(path, "truncated PNG: the file ends inside a chunk header");
    }
    const std::uint32_t length = bigEndian32(header.data());
    // Chunk types are four ASCII letters; a corrupt one is not printed as it is.
    std::string type(reinterpret_cast<const char*>(header.data() + 4), 4);
    if (!std::all_of(type.begin(),
          type.end(),
          [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }))
    {
      type = "(garbled)";
    }
    if (length > 0x7fffffffu)
    {
      fail(path, "corrupt PNG: a chunk claims " + std::to_string(length) + " bytes");
    }
    if (first && type != "IHDR")
    {
      fail(path, "corrupt PNG: the first chunk is not IHDR");
    }
    first = false;
    // The chunk's CRC-32 (ISO 3309, zlib's) covers its type and data, read in pieces so that
    // a length that lies costs no memory.
    uLong crc = ::crc32(0UL, header.data() + 4, 4);
    std::uint32_t left = length;
    chunk.resize(65536);
    while (left > 0)
    {
      const std::uint32_t piece = std::min<std::uint32_t>(left, 65536u);
      if (!in.read(reinterpret_cast<char*>(chunk.data()), piece))
      {
        fail(path, "truncated PNG: the file ends inside its " + type + " chunk");
      }
      crc = ::crc32(crc, chunk.data(), piece);
      left -= piece;
    }
    std::array<unsigned char, 4> stored{};
    if (!in.read(reinterpret_cast<char*>(stored.data()), stored.size()))
    {
      fail(path, "truncated PNG: the file ends inside its " + type + " chunk");
    }
    if (bigEndian32(stored.data()) != crc)
    {
      fail(path, "corrupt PNG: the " + type + " chunk fails its checksum");
    }
    sawData = sawData || type == "IDAT";
    if (type == "IEND")
    {
      break;
    }
  }
  if (!sawData)
  {
    fail(path, "corrupt PNG: no image data (IDAT chunk)");
  }
}

/**
 * Walks the header(s) of an OpenEXR file and checks that every attribute fits in the file
 * before OpenEXR reads it: OpenEXR 3.1 allocates (and clears) whatever size an attribute claims,
 * so a 500-byte file claiming a 2 GiB string costs 2 GiB and seconds. Files that are not
 * OpenEXR are left to OpenImageIO.
 */
void checkExrHeader(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> start{};
  if (!in.read(reinterpret_cast<char*>(start.data()), start.size()) || start[0] != 0x76 ||
    start[1] != 0x2f || start[2] != 0x31 || start[3] != 0x01)
  {
    return; // not OpenEXR: OpenImageIO decides
  }
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec)
  {
    return;
  }
  const bool multipart = (start[5] & 0x10) != 0; // version flags: bit 12 of the version field
  const auto readName = [&](std::string& name) -> bool
  {
    name.clear();
    char c = 0;
    while (in.get(c))
    {
      if (c == '\0')
      {
        return true;
      }
      if (name.size() >= 255)
      {
        fail(path, "corrupt OpenEXR header: an attribute name is too long");
      }
      name.push_back(c);
    }
    fail(path, "truncated OpenEXR: the file ends inside its header");
  };
  std::string name;
  std::string type;
  for (int header = 0;; ++header)
  {
    int attributes = 0;
    for (;; ++attributes)
    {
      readName(name);
      if (name.empty())
      {
        break; // end of this header
      }
      readName(type);
      std::array<unsigned char, 4> bytes{};
      if (!in.read(reinterpret_cast<char*>(bytes.data()), bytes.size()))
      {
        fail(path, "truncated OpenEXR: the file ends inside its header");
      }
      const std::uint32_t length = std::uint32_t{ bytes[0] } | (std::uint32_t{ bytes[1] } << 8) |
        (std::uint32_t{ bytes[2] } << 16) | (std::uint32_t{ bytes[3] } << 24);
      const std::streamoff here = in.tellg();
      if (here < 0 || length > size - static_cast<std::uintmax_t>(here))
      {
        fail(path,
          "corrupt OpenEXR header: attribute '" + name + "' claims " + std::to_string(length) +
            " bytes, more than the file holds");
      }
      in.seekg(static_cast<std::streamoff>(length), std::ios::cur);
    }
    // A single-part header ends the list; in a multi-part file an empty header does.
    if (!multipart || attributes == 0 || header > 1024)
    {
      return;
    }
  }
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
  checkPngStructure(path);
  checkExrHeader(path);

  // Alpha stays unassociated: style maps are data, and OIIO would otherwise premultiply the
  // colour channels of PNGs by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // The reader is the one the extension names, and only that one: OpenImageIO would otherwise
  // hand a file that is not what its name says to every decoder it has (video, camera raw,
  // DICOM, ...), slowly, each a parser of untrusted bytes.
  const std::string extension = path.extension().string();
  // (OpenImageIO 2.4 takes the extension without its dot, or a format name.)
  auto input = extension.size() > 1 ? OIIO::ImageInput::create(extension.substr(1)) : nullptr;
  if (!input)
  {
    fail(path, "no image reader for the extension '" + extension + "' (use .png, .tif or .exr)");
  }
  OIIO::ImageSpec opened;
  if (!input->open(path.string(), opened, config))
  {
    const std::string why = input->has_error() ? input->geterror() : OIIO::geterror();
    fail(path,
      "cannot read the image (not a valid " + std::string(input->format_name()) +
        " file?): " + firstLine(why));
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

  // A header may claim a large image the file cannot hold: compression never packs more than
  // about 1032 bytes of pixels into one byte (deflate's limit; RLE, PIZ and LZW pack less), so a
  // file claiming more than kMaxImageCompression times its size is refused before the pixel
  // buffer (up to 1 GiB) is allocated.
  const std::uintmax_t fileBytes = std::filesystem::file_size(path, ec);
  const double rawBytes = static_cast<double>(spec.width) * static_cast<double>(spec.height) *
    static_cast<double>(spec.nchannels) * static_cast<double>(spec.format.size());
  if (!ec && rawBytes > static_cast<double>(fileBytes) * kMaxImageCompression + 65536.0)
  {
    fail(path,
      "the image claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
        " pixels but the file has only " + std::to_string(fileBytes) +
        " bytes: it is truncated or corrupt");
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
  const std::filesystem::path temporary = temporarySiblingPath(path);
  writeImageFile(image, temporary, path, encoding);
  replaceWithTemporary(temporary, path);
}

void writeImageFile(const Image& image,
  const std::filesystem::path& temporary,
  const std::filesystem::path& path,
  PixelEncoding encoding)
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
}
} // namespace hair
